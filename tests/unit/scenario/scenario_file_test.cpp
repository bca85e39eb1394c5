// Scenario files: the shipped ones load; every file of tests/data/bad_scenarios/ is rejected
// with a ConfigError naming that file, the hand-counted line (first comment line "# line N")
// and the key (second comment line "# key K").
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "components/common/config/config_error.hpp"
#include "sim/scenario/scenario.hpp"

namespace ls = leanguard::scenario;

namespace {

std::string src(const std::string& p) {
  return std::string(LEANGUARD_TEST_SOURCE_DIR) + "/" + p;
}

TEST(ScenarioFiles, ShippedScenariosLoad) {
  int count = 0;
  for (const auto& e : std::filesystem::directory_iterator(src("config/scenarios"))) {
    if (e.path().extension() != ".yaml") continue;
    ++count;
    EXPECT_NO_THROW(ls::load_scenario(e.path().string())) << e.path();
  }
  // An empty or moved folder must not pass as "every scenario loads".
  EXPECT_GT(count, 0) << "no scenario file in " << src("config/scenarios");
}

TEST(ScenarioFiles, BadFilesNameFileLineAndKey) {
  int count = 0;
  for (const auto& e : std::filesystem::directory_iterator(src("tests/data/bad_scenarios"))) {
    if (e.path().extension() != ".yaml") continue;
    std::ifstream in(e.path());
    std::string line_comment, key_comment;
    std::getline(in, line_comment);
    std::getline(in, key_comment);
    if (line_comment.rfind("# line ", 0) != 0) continue;  // a helper file (bad rider)
    ++count;
    const int line = std::stoi(line_comment.substr(7));
    const std::string key = key_comment.substr(6);
    const std::string path = std::filesystem::path(e.path()).string();
    try {
      ls::load_scenario(path);
      ADD_FAILURE() << path << " was accepted";
    } catch (const leanguard::config::ConfigError& error) {
      EXPECT_NE(error.file().find(std::string(e.path().stem())), std::string::npos)
          << path << ": " << error.what();
      EXPECT_EQ(error.line(), line) << path << ": " << error.what();
      EXPECT_EQ(error.key(), key) << path << ": " << error.what();
    }
  }
  EXPECT_GE(count, 10);
}

}  // namespace
