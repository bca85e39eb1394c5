// Fleet files (sim/scenario/fleet.hpp), with the scenarios and files they name. load_fleet()
// reads a path, so each input is written to fleets/fuzz.yaml of a small tree in the working
// directory whose scenarios/, vehicles/, roads/, riders/, maps/ and routes/ link to the shipped
// config folders: the shipped fleets' relative names resolve, and mutated names reach other
// files, folders and devices as a user's typo would.
#include <filesystem>
#include <fstream>

#include "sim/scenario/fleet.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {

std::filesystem::path fleet_path;

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  namespace fs = std::filesystem;
  const fs::path tree = fs::current_path() / "fleet_fuzz_tree";
  fs::create_directories(tree / "fleets");
  for (const char* folder : {"scenarios", "vehicles", "roads", "riders", "maps", "routes"}) {
    const fs::path link = tree / folder;
    if (!fs::exists(fs::symlink_status(link)))
      fs::create_directory_symlink(fs::path(LEANGUARD_FUZZ_CONFIG_DIR) / folder, link);
  }
  fleet_path = tree / "fleets" / "fuzz.yaml";
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = leanguard::fuzz::text_of(data, size);
  {
    std::ofstream out(fleet_path, std::ios::binary | std::ios::trunc);
    out << text;
  }
  leanguard::fuzz::expect_accepted_or_located(
      text, [&] { leanguard::scenario::load_fleet(fleet_path.string()); });
  return 0;
}
