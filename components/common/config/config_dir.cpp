#include "components/common/config/config_dir.hpp"

#include <cstdlib>
#include <filesystem>
#include <system_error>

#ifndef LEANGUARD_CONFIG_DIR_FROM_BIN
#error \
    "LEANGUARD_CONFIG_DIR_FROM_BIN (the config folder relative to bin/) must be defined by the build"
#endif

namespace leanguard::config {

std::string config_dir() {
  if (const char* dir = std::getenv("LEANGUARD_CONFIG_DIR"); dir && *dir) return dir;
  // The executable's own path, not argv[0]: a binary started through $PATH or a symlink still
  // finds the configs installed next to it. Not canonicalised: the build tree's share/leanguard
  // link stays a build-tree path in messages and --help.
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  const std::filesystem::path bin =
      error ? std::filesystem::current_path(error) : exe.parent_path();
  return (bin / LEANGUARD_CONFIG_DIR_FROM_BIN).lexically_normal().string();
}

}  // namespace leanguard::config
