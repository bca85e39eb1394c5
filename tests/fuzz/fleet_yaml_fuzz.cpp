// Fleet files (sim/scenario/fleet.hpp), with the scenarios and files they name. load_fleet()
// reads a path, so each input is written to fleets/fuzz.yaml of a small tree in the working
// directory whose scenarios/, vehicles/, roads/, riders/, maps/ and routes/ link to the shipped
// config folders: the shipped fleets' relative names resolve, and mutated names reach other
// files, folders and devices as a user's typo would.
#include <filesystem>

#include "sim/scenario/fleet.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {

std::filesystem::path fleet_path;

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  fleet_path = leanguard::fuzz::config_tree_file(
      "fleet_fuzz_tree", "fleets", {"scenarios", "vehicles", "roads", "riders", "maps", "routes"},
      LEANGUARD_FUZZ_CONFIG_DIR);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = leanguard::fuzz::text_of(data, size);
  leanguard::fuzz::write_file(fleet_path, text);
  leanguard::fuzz::expect_accepted_or_located(
      text, [&] { leanguard::scenario::load_fleet(fleet_path.string()); });
  return 0;
}
