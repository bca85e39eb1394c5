// The gate before parsing: only regular files within kMaxConfigFileBytes are read, and every
// refusal is a ConfigError naming the file, returned at once (a FIFO with no writer or
// /dev/zero must not block or grow memory). The files are made here, in a private temp dir.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "components/common/config/config_file.hpp"
#include "components/common/config/yaml_reader.hpp"
#include "tests/unit/config/error_of.hpp"

namespace fs = std::filesystem;
using leanguard::config::ConfigError;
using leanguard::config::kMaxConfigFileBytes;
using leanguard::config::read_config_file;
using leanguard::config::YamlMap;
using leanguard::config::testing::error_of;

namespace {

class ConfigFile : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "leanguard_config_XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  fs::path dir_;
};

TEST_F(ConfigFile, RegularFileIsReadWhole) {
  const std::string text = "a: 1\nb: [1, 2]\n";
  EXPECT_EQ(read_config_file(write("ok.yaml", text)), text);
}

TEST_F(ConfigFile, DirectoryIsRefused) {
  const auto e = error_of([&] { YamlMap::load_file(dir_.string()); });
  EXPECT_EQ(e.file(), dir_.string());
  EXPECT_EQ(e.reason(), "not a regular file (a directory)");
  EXPECT_EQ(std::string(e.what()), dir_.string() + ": not a regular file (a directory)");
}

TEST_F(ConfigFile, CharacterDeviceIsRefused) {
  if (!fs::exists("/dev/zero")) GTEST_SKIP() << "no /dev/zero";
  const auto e = error_of([] { YamlMap::load_file("/dev/zero"); });
  EXPECT_EQ(e.file(), "/dev/zero");
  EXPECT_EQ(e.reason(), "not a regular file (a character device)");
}

TEST_F(ConfigFile, FifoIsRefusedWithoutOpeningIt) {
  // Opening a FIFO for reading blocks until a writer comes: none ever does here.
  const std::string path = (dir_ / "pipe.yaml").string();
  ASSERT_EQ(mkfifo(path.c_str(), 0600), 0);
  const auto e = error_of([&] { YamlMap::load_file(path); });
  EXPECT_EQ(e.file(), path);
  EXPECT_EQ(e.reason(), "not a regular file (a FIFO)");
}

TEST_F(ConfigFile, SymlinksAreJudgedByTheirTarget) {
  const std::string target = write("real.yaml", "a: 1\n");
  fs::create_symlink(target, dir_ / "link.yaml");
  EXPECT_EQ(YamlMap::load_file((dir_ / "link.yaml").string()).required_int("a", 0, 9), 1);
  fs::create_symlink(dir_, dir_ / "dir_link.yaml");
  EXPECT_EQ(error_of([&] { YamlMap::load_file((dir_ / "dir_link.yaml").string()); }).reason(),
            "not a regular file (a directory)");
}

TEST_F(ConfigFile, SizeBoundIsInclusive) {
  // A valid document padded with a comment to exactly the bound loads; one byte more does not.
  const std::string head = "a: 1\n#";
  std::string text = head + std::string(kMaxConfigFileBytes - head.size() - 1, 'x') + "\n";
  ASSERT_EQ(text.size(), kMaxConfigFileBytes);
  const std::string at_bound = write("at_bound.yaml", text);
  EXPECT_EQ(YamlMap::load_file(at_bound).required_int("a", 0, 9), 1);
  text.insert(head.size(), "x");
  const std::string above = write("above.yaml", text);
  const auto e = error_of([&] { YamlMap::load_file(above); });
  EXPECT_EQ(e.file(), above);
  EXPECT_EQ(e.line(), 0);
  EXPECT_NE(e.reason().find("too large"), std::string::npos) << e.what();
  EXPECT_NE(e.reason().find(std::to_string(kMaxConfigFileBytes + 1)), std::string::npos)
      << e.what();
}

TEST_F(ConfigFile, DuplicateKeyInAFileNamesTheFile) {
  const std::string path = write("dup.yaml", "a:\n  - {b: 1}\n  - b: 2\n    b: 3\n");
  const auto e = error_of([&] { YamlMap::load_file(path); });
  EXPECT_EQ(e.file(), path);
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.column(), 5);
  EXPECT_EQ(e.key(), "a[1].b");
  EXPECT_EQ(e.reason(), "duplicate key (first given at line 3)");
}

}  // namespace
