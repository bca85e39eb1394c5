// recorded_states_check: reads the recorder's vehicle_state.csv and checks it against the
// known stream of test_vehicle_states.hpp: every sample of every vehicle once, and every
// recorded number parsing back to exactly the bits that were sent. No DDS: this checks the
// recorder's output file, written by another process.
//   recorded_states_check FILE VEHICLES COUNT SEED
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/integration/tools/test_vehicle_states.hpp"

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream stream(line);
  std::string cell;
  while (std::getline(stream, cell, ',')) cells.push_back(cell);
  return cells;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: recorded_states_check FILE VEHICLES COUNT SEED\n");
    return 2;
  }
  const std::string file = argv[1];
  const auto vehicles = static_cast<std::uint32_t>(std::stoul(argv[2]));
  const auto count = std::stoull(argv[3]);
  const auto seed = std::stoull(argv[4]);
  std::ifstream in(file);
  std::string line;
  if (!std::getline(in, line)) {
    std::fprintf(stderr, "%s: empty\n", file.c_str());
    return 1;
  }
  std::map<std::string, std::size_t> column;
  const auto names = split(line);
  for (std::size_t i = 0; i < names.size(); ++i) column[names[i]] = i;
  for (const char* needed : {"vehicle_id", "source_seq", "x_m", "steer_rad", "source_sim_time_s"}) {
    if (!column.count(needed)) {
      std::fprintf(stderr, "%s: no column %s\n", file.c_str(), needed);
      return 1;
    }
  }
  std::map<std::pair<std::uint32_t, std::uint64_t>, int> seen;
  std::uint64_t rows = 0;
  std::uint64_t mismatches = 0;
  const auto check = [&](const std::string& cell, double expected, const char* name,
                         std::uint64_t seq) {
    const double parsed = std::strtod(cell.c_str(), nullptr);
    if (std::bit_cast<std::uint64_t>(parsed) != std::bit_cast<std::uint64_t>(expected)) {
      if (++mismatches <= 5) {
        std::fprintf(stderr, "seq %llu %s: recorded %s, sent %.17g\n",
                     static_cast<unsigned long long>(seq), name, cell.c_str(), expected);
      }
    }
  };
  while (std::getline(in, line)) {
    const auto cells = split(line);
    if (cells.size() != names.size()) {
      std::fprintf(stderr, "%s: row %llu has %zu cells, header %zu\n", file.c_str(),
                   static_cast<unsigned long long>(rows + 2), cells.size(), names.size());
      return 1;
    }
    ++rows;
    const auto vehicle = static_cast<std::uint32_t>(std::stoul(cells[column["vehicle_id"]]));
    const auto seq = std::stoull(cells[column["source_seq"]]);
    ++seen[{vehicle, seq}];
    const auto sent = leanguard::testing::make_test_state(seed, vehicle, seq);
    check(cells[column["source_sim_time_s"]], sent.header().source_stamp().sim_time_s(),
          "source_sim_time_s", seq);
    check(cells[column["x_m"]], sent.x_m(), "x_m", seq);
    check(cells[column["y_m"]], sent.y_m(), "y_m", seq);
    check(cells[column["yaw_rad"]], sent.yaw_rad(), "yaw_rad", seq);
    check(cells[column["speed_mps"]], sent.speed_mps(), "speed_mps", seq);
    check(cells[column["roll_rad"]], sent.roll_rad(), "roll_rad", seq);
    check(cells[column["chest_lean_rad"]], sent.chest_lean_rad(), "chest_lean_rad", seq);
    check(cells[column["steer_rad"]], sent.steer_rad(), "steer_rad", seq);
  }
  std::uint64_t complete = 0;
  for (std::uint32_t v = 1; v <= vehicles; ++v) {
    for (std::uint64_t k = 1; k <= count; ++k) complete += seen[{v, k}] == 1 ? 1 : 0;
  }
  std::printf(
      "recorded_states_check: %llu rows, %llu/%llu samples exactly once, %llu mismatching values\n",
      static_cast<unsigned long long>(rows), static_cast<unsigned long long>(complete),
      static_cast<unsigned long long>(vehicles * count),
      static_cast<unsigned long long>(mismatches));
  return complete == vehicles * count && rows == complete && mismatches == 0 ? 0 : 1;
}
