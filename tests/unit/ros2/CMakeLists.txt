# The ROS 2 interface package against the wire (idl/ros2_package.py): fastddsgen compiles the
# package's own .idl files, as a second, independent reading of the types, and the test decodes
# LeanGuard's bytes with it.
file(GLOB ros2_msg_files ${LEANGUARD_ROS2_ROOT}/leanguard_msgs/msg/*.idl)
set(ros2_gen_root ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(ros2_gen_dir ${ros2_gen_root}/leanguard_msgs/msg)
set(ros2_gen_sources "")
foreach(file ${ros2_msg_files})
  get_filename_component(name ${file} NAME_WE)
  list(APPEND ros2_gen_sources ${ros2_gen_dir}/${name}.cxx ${ros2_gen_dir}/${name}PubSubTypes.cxx)
endforeach()
file(MAKE_DIRECTORY ${ros2_gen_dir})
add_custom_command(
  OUTPUT ${ros2_gen_sources}
  COMMAND ${FASTDDSGEN} -replace -cs -d ${ros2_gen_dir} -I ${LEANGUARD_ROS2_ROOT} ${ros2_msg_files}
  DEPENDS ${ros2_msg_files}
  WORKING_DIRECTORY ${ros2_gen_dir}
  COMMENT "fastddsgen: the ROS 2 package leanguard_msgs, for its wire test"
  VERBATIM)
add_library(leanguard_ros2_msgs_test_types STATIC ${ros2_gen_sources})
target_include_directories(leanguard_ros2_msgs_test_types SYSTEM PUBLIC ${ros2_gen_root})
target_link_libraries(leanguard_ros2_msgs_test_types PUBLIC fastcdr fastrtps)

leanguard_gtest(ros2_package_tests SOURCES ros2_package_test.cpp
  DEPS leanguard_idl leanguard_ros2_msgs_test_types)
target_compile_definitions(ros2_package_tests PRIVATE
  LEANGUARD_ROS2_PACKAGE_DIR="${LEANGUARD_ROS2_ROOT}/leanguard_msgs")
