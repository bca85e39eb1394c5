// config::config_dir(): $LEANGUARD_CONFIG_DIR first, else share/leanguard next to the running
// executable, which in a build folder is the link to the source tree's config/
// (docs/install.md). The installed case runs in tests/integration/install_consumer.sh.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include "components/common/config/config_dir.hpp"

namespace fs = std::filesystem;
using leanguard::config::config_dir;

namespace {

// Sets or unsets LEANGUARD_CONFIG_DIR for one test and puts the test environment's value back.
class ConfigDirEnvironment {
 public:
  explicit ConfigDirEnvironment(const char* value) {
    if (const char* old = std::getenv("LEANGUARD_CONFIG_DIR")) saved_ = old;
    if (value) {
      setenv("LEANGUARD_CONFIG_DIR", value, 1);
    } else {
      unsetenv("LEANGUARD_CONFIG_DIR");
    }
  }
  ~ConfigDirEnvironment() {
    if (saved_) {
      setenv("LEANGUARD_CONFIG_DIR", saved_->c_str(), 1);
    } else {
      unsetenv("LEANGUARD_CONFIG_DIR");
    }
  }
  ConfigDirEnvironment(const ConfigDirEnvironment&) = delete;
  ConfigDirEnvironment& operator=(const ConfigDirEnvironment&) = delete;

 private:
  std::optional<std::string> saved_;
};

}  // namespace

TEST(ConfigDir, TheEnvironmentVariableComesFirst) {
  ConfigDirEnvironment environment("/srv/leanguard/configs");
  EXPECT_EQ(config_dir(), "/srv/leanguard/configs");
}

TEST(ConfigDir, AnEmptyEnvironmentVariableCountsAsUnset) {
  ConfigDirEnvironment empty("");
  const std::string from_empty = config_dir();
  ConfigDirEnvironment unset(nullptr);
  EXPECT_EQ(from_empty, config_dir());
}

TEST(ConfigDir, OtherwiseShareLeanguardNextToTheExecutableWhichInABuildIsTheSourceConfig) {
  ConfigDirEnvironment unset(nullptr);
  const fs::path bin = fs::read_symlink("/proc/self/exe").parent_path();
  const fs::path dir = config_dir();
  EXPECT_EQ(dir, (bin / ".." / "share" / "leanguard").lexically_normal());
  // Not a copy: the build folder's link resolves to the very config/ of the source tree.
  EXPECT_TRUE(fs::is_symlink(dir)) << dir;
  EXPECT_TRUE(
      fs::equivalent(dir / "nodes" / "road_map.yaml",
                     fs::path(LEANGUARD_TEST_SOURCE_DIR) / "config" / "nodes" / "road_map.yaml"));
}
