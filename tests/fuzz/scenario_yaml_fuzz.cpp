// Scenario files (sim/scenario/scenario.hpp), with the files they name. load_scenario() reads a
// path, so each input is written to scenarios/fuzz.yaml of a small tree in the working
// directory whose vehicles/, roads/ and riders/ link to the shipped config folders: the shipped
// scenarios' relative names ("../vehicles/sport_tourer.yaml") resolve, and mutated names reach
// other files, folders and devices as a user's typo would.
#include <filesystem>

#include "sim/scenario/scenario.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {

std::filesystem::path scenario_path;

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  scenario_path =
      leanguard::fuzz::config_tree_file("scenario_fuzz_tree", "scenarios",
                                        {"vehicles", "roads", "riders"}, LEANGUARD_FUZZ_CONFIG_DIR);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = leanguard::fuzz::text_of(data, size);
  leanguard::fuzz::write_file(scenario_path, text);
  leanguard::fuzz::expect_accepted_or_located(
      text, [&] { leanguard::scenario::load_scenario(scenario_path.string()); });
  return 0;
}
