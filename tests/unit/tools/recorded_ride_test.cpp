// A recorded ride as replay reads it: a trace.csv written by the batch runner's own row writer
// (wire::write_trace_row) gives the states it describes, numbered as the plant numbers them,
// with ay = v_dot + u r; a recorder's vehicle_state.csv of two vehicles comes back in time order.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "components/tools/recorded_ride.hpp"
#include "components/wire/csv_writer.hpp"
#include "components/wire/plant_trace.hpp"
#include "components/wire/wire_fields.hpp"

using leanguard::msg::VehicleState;
using leanguard::tools::read_recorded_ride;
using leanguard::tools::RecordedRide;

namespace {

std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + "/recorded_ride_" + name;
}

// Three trace rows 0.1 s apart: lateral speed 0, 0.1, 0.3 m/s at 10 m/s and 0.1 rad/s.
std::string write_trace() {
  const std::string path = temp_path("trace.csv");
  std::ofstream out(path);
  std::string header;
  for (const auto* names :
       {&leanguard::wire::kTraceColumns, &leanguard::wire::kExtraTraceColumns}) {
    for (const auto& n : *names) header += (header.empty() ? "" : ",") + n;
  }
  out << header << '\n';
  const double lateral_mps[] = {0.0, 0.1, 0.3};
  for (int i = 0; i < 3; ++i) {
    leanguard::wire::TraceRow row;
    row.t_s = 0.1 * i;
    row.x_m = 10.0 * row.t_s;
    row.speed_mps = 10.0;
    row.lateral_speed_mps = lateral_mps[i];
    row.yaw_rate_radps = 0.1;
    row.roll_rad = 0.05 * i;
    leanguard::wire::write_trace_row(out, row);
  }
  return path;
}

std::string error_of(const std::string& path, std::optional<std::uint32_t> vehicle = {}) {
  try {
    read_recorded_ride(path, vehicle);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(RecordedRide, TraceRowsAreTheStatesTheyDescribe) {
  const RecordedRide ride = read_recorded_ride(write_trace(), std::nullopt);
  EXPECT_EQ(ride.format, RecordedRide::Format::kTraceCsv);
  ASSERT_EQ(ride.states.size(), 3u);
  EXPECT_EQ(ride.vehicle_ids, std::vector<std::uint32_t>{1});
  // v_dot by central differences, one-sided at the ends: 1, 1.5, 2 m/s^2; u r = 1 m/s^2.
  const double ay_mps2[] = {2.0, 2.5, 3.0};
  for (std::size_t i = 0; i < 3; ++i) {
    const VehicleState& s = ride.states[i];
    EXPECT_EQ(s.vehicle_id(), 1u);
    EXPECT_EQ(s.header().source_seq(), i + 1);  // as the plant numbers sample i
    EXPECT_DOUBLE_EQ(s.header().source_stamp().sim_time_s(), 0.1 * static_cast<double>(i));
    EXPECT_DOUBLE_EQ(s.x_m(), 1.0 * static_cast<double>(i));
    EXPECT_DOUBLE_EQ(s.roll_rad(), 0.05 * static_cast<double>(i));
    EXPECT_NEAR(s.ay_mps2(), ay_mps2[i], 1e-12) << i;
  }
  const RecordedRide renamed = read_recorded_ride(write_trace(), 7u);
  EXPECT_EQ(renamed.vehicle_ids, std::vector<std::uint32_t>{7});
  EXPECT_EQ(renamed.states[2].vehicle_id(), 7u);
}

TEST(RecordedRide, TwoVehiclesComeBackInTimeOrder) {
  const std::string path = temp_path("vehicle_state.csv");
  std::remove(path.c_str());
  {
    leanguard::wire::CsvWriter csv(path);
    VehicleState prototype;
    csv.write_header_once([&](auto&& v) { leanguard::wire::visit_fields(prototype, v); });
    // Vehicle 2's states were recorded after vehicle 1's, at the same times.
    for (std::uint32_t vehicle : {1u, 2u}) {
      for (std::uint64_t seq = 1; seq <= 3; ++seq) {
        VehicleState s;
        s.vehicle_id(vehicle);
        s.header().source_seq(seq);
        s.header().source_stamp().sim_time_s(0.01 * static_cast<double>(seq));
        s.speed_mps(static_cast<double>(vehicle));
        csv.write_row([&](auto&& v) { leanguard::wire::visit_fields(s, v); });
      }
    }
  }
  const RecordedRide ride = read_recorded_ride(path, std::nullopt);
  EXPECT_EQ(ride.format, RecordedRide::Format::kVehicleStateCsv);
  EXPECT_EQ(ride.vehicle_ids, (std::vector<std::uint32_t>{1, 2}));
  ASSERT_EQ(ride.states.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    // Times 0.01, 0.01, 0.02, 0.02, ...; at equal times in file order, vehicle 1 first.
    EXPECT_EQ(ride.states[i].header().source_seq(), i / 2 + 1) << i;
    EXPECT_EQ(ride.states[i].vehicle_id(), i % 2 + 1) << i;
  }
  EXPECT_NE(error_of(path, 9u).find("--vehicle-id renames one vehicle"), std::string::npos);
}

TEST(RecordedRide, AValueBeyondItsBoundNamesLineAndColumn) {
  const std::string path = temp_path("fast.csv");
  std::ifstream in(write_trace());
  std::ofstream out(path);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    // speed_mps is the seventh column; 1000 m/s is beyond fields::ValidationLimits.
    if (n == 3) {
      std::size_t at = 0;
      for (int comma = 0; comma < 6; ++comma) at = line.find(',', at) + 1;
      line = line.substr(0, at) + "1000" + line.substr(line.find(',', at));
    }
    out << line << '\n';
  }
  out.close();
  EXPECT_NE(error_of(path).find(path + ":3: speed_mps: 1000 is outside"), std::string::npos)
      << error_of(path);
}
