# A project outside LeanGuard that uses an installed LeanGuard the way a customer would: only
# find_package(LeanGuard) and the exported targets, no path into the source or build tree.
# Built by tests/integration/install_consumer.sh against a fresh `cmake --install` prefix.
cmake_minimum_required(VERSION 3.22)
project(leanguard_install_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(LeanGuard 0.1 REQUIRED)

add_executable(install_consumer install_consumer.cpp)
target_compile_options(install_consumer PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_libraries(install_consumer PRIVATE LeanGuard::road LeanGuard::risk LeanGuard::arbiter
                                               LeanGuard::vehicle LeanGuard::idl)
# The package's own answer to "where are the shipped configs": the consumer reads them there.
target_compile_definitions(install_consumer PRIVATE
  LEANGUARD_INSTALLED_CONFIG_DIR="${LeanGuard_CONFIG_DIR}")
