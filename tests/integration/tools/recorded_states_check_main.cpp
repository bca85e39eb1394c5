// recorded_states_check: reads the recorder's vehicle_state.csv and checks it against the
// known stream of test_vehicle_states.hpp: every sample of every vehicle once, and every
// recorded field (through VehicleState's field table; the publish stamp's clocks are the
// writer's) parsing back to exactly the bits that were sent. No DDS: this checks the recorder's
// output file, written by another process.
//   recorded_states_check FILE VEHICLES COUNT SEED
#include <cstdio>
#include <exception>
#include <map>
#include <string>

#include "components/wire/csv_reader.hpp"
#include "tests/integration/tools/test_vehicle_states.hpp"

int main(int argc, char** argv) {
  namespace wire = leanguard::wire;
  if (argc != 5) {
    std::fprintf(stderr, "usage: recorded_states_check FILE VEHICLES COUNT SEED\n");
    return 2;
  }
  try {
    const auto vehicles = static_cast<std::uint32_t>(std::stoul(argv[2]));
    const auto count = std::stoull(argv[3]);
    const auto seed = std::stoull(argv[4]);
    const wire::CsvTable table = wire::read_csv(argv[1]);
    std::map<std::pair<std::uint32_t, std::uint64_t>, int> seen;
    std::uint64_t mismatches = 0;
    for (std::size_t i = 0; i < table.rows.size(); ++i) {
      const auto got = wire::read_sample<leanguard::msg::VehicleState>(wire::CsvRow(table, i));
      const std::uint64_t seq = got.header().source_seq();
      ++seen[{got.vehicle_id(), seq}];
      const auto sent = leanguard::testing::make_test_state(seed, got.vehicle_id(), seq);
      const std::string field = leanguard::testing::first_difference(got, sent);
      if (!field.empty() && ++mismatches <= 5) {
        std::fprintf(stderr, "%s: row %zu (vehicle %u seq %llu): %s differs from what was sent\n",
                     argv[1], i + 2, got.vehicle_id(), static_cast<unsigned long long>(seq),
                     field.c_str());
      }
    }
    std::uint64_t complete = 0;
    for (std::uint32_t v = 1; v <= vehicles; ++v) {
      for (std::uint64_t k = 1; k <= count; ++k) complete += seen[{v, k}] == 1 ? 1 : 0;
    }
    std::printf(
        "recorded_states_check: %zu rows, %llu/%llu samples exactly once, %llu mismatching "
        "samples\n",
        table.rows.size(), static_cast<unsigned long long>(complete),
        static_cast<unsigned long long>(vehicles * count),
        static_cast<unsigned long long>(mismatches));
    return complete == vehicles * count && table.rows.size() == complete && mismatches == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "recorded_states_check: %s\n", e.what());
    return 1;
  }
}
