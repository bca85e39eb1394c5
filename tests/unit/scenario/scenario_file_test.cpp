// Scenario files: the shipped ones load; every file of tests/data/bad_scenarios/ is rejected
// with a ConfigError naming that file, the hand-counted line (first comment line "# line N")
// and the key (second comment line "# key K").
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "components/common/config/config_error.hpp"
#include "sim/scenario/scenario.hpp"
#include "tests/unit/scenario/located_error_files.hpp"

namespace ls = leanguard::scenario;

namespace {

std::string src(const std::string& p) {
  return std::string(LEANGUARD_TEST_SOURCE_DIR) + "/" + p;
}

TEST(ScenarioFiles, ShippedScenariosLoad) {
  leanguard::testing::expect_all_load(src("config/scenarios"),
                                      [](const std::string& path) { ls::load_scenario(path); });
}

TEST(ScenarioFiles, BadFilesNameFileLineAndKey) {
  const int count = leanguard::testing::expect_located_errors(
      src("tests/data/bad_scenarios"), [](const std::string& path) { ls::load_scenario(path); });
  EXPECT_GE(count, 10);
}

}  // namespace
