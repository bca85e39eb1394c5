#pragma once
// The VehicleState stream of the round-trip test, regenerated identically on both sides from
// (seed, vehicle, sequence number): the receiver knows, independently of the transport, exactly
// which bits each sample must carry. Values span signs, magnitudes and edge cases of IEEE 754.

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>

#include "components/fields/vehicle_state.hpp"
#include "leanguard_idl/VehicleState.h"

namespace leanguard::testing {

inline std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// A double from 64 pseudo-random bits; every 16th field is an edge case.
inline double test_double(std::uint64_t seed, std::uint32_t vehicle, std::uint64_t seq, int field) {
  const std::uint64_t bits =
      splitmix64(seed ^ splitmix64(vehicle * 0x100000001B3ull ^
                                   splitmix64(seq * 64 + static_cast<std::uint64_t>(field))));
  switch (bits % 16) {
    case 0: {
      constexpr double edges[] = {-0.0,
                                  std::numeric_limits<double>::denorm_min(),
                                  std::numeric_limits<double>::max(),
                                  -std::numeric_limits<double>::min(),
                                  1.0 / 3.0,
                                  -1e-300};
      return edges[(bits >> 8) % 6];
    }
    default: {
      // Uniform mantissa and a wide spread of exponents, both signs.
      const double unit = static_cast<double>(bits >> 11) * 0x1.0p-53;
      const int exponent = static_cast<int>((bits >> 4) % 40) - 20;
      return ((bits & 8) ? -1.0 : 1.0) * unit * std::ldexp(1.0, exponent);
    }
  }
}

inline msg::VehicleState make_test_state(std::uint64_t seed, std::uint32_t vehicle,
                                         std::uint64_t seq) {
  msg::VehicleState s;
  int f = 0;
  s.vehicle_id(vehicle);
  s.header().source_seq(seq);
  s.header().source_stamp().sim_time_s(test_double(seed, vehicle, seq, f++));
  s.header().source_stamp().monotonic_ns(static_cast<std::int64_t>(splitmix64(seed + seq)));
  s.header().source_stamp().realtime_ns(
      -static_cast<std::int64_t>(splitmix64(seed + seq + 1) >> 1));
  s.header().publish_stamp().sim_time_s(test_double(seed, vehicle, seq, f++));
  s.x_m(test_double(seed, vehicle, seq, f++));
  s.y_m(test_double(seed, vehicle, seq, f++));
  s.yaw_rad(test_double(seed, vehicle, seq, f++));
  s.speed_mps(test_double(seed, vehicle, seq, f++));
  s.lateral_speed_mps(test_double(seed, vehicle, seq, f++));
  s.yaw_rate_radps(test_double(seed, vehicle, seq, f++));
  s.ax_mps2(test_double(seed, vehicle, seq, f++));
  s.ay_mps2(test_double(seed, vehicle, seq, f++));
  s.roll_rad(test_double(seed, vehicle, seq, f++));
  s.roll_rate_radps(test_double(seed, vehicle, seq, f++));
  s.chest_lean_rad(test_double(seed, vehicle, seq, f++));
  s.chest_lean_rate_radps(test_double(seed, vehicle, seq, f++));
  s.steer_rad(test_double(seed, vehicle, seq, f++));
  return s;
}

// The first field whose bits differ (publish_stamp's clocks are the writer's and excluded);
// empty when the samples are identical.
inline std::string first_difference(const msg::VehicleState& a, const msg::VehicleState& b) {
  const char* field =
      fields::first_wire_difference(fields::kVehicleStateFields, a, b, [](std::string_view name) {
        return name == "publish_monotonic_ns" || name == "publish_realtime_ns";
      });
  return field ? field : "";
}

}  // namespace leanguard::testing
