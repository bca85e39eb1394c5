#pragma once
// Shared assessments of the arbiter tests (tests/unit/arbiter) and the warning_arbiter node's
// core tests (tests/unit/warning_arbiter): a calm ride at 100 Hz and a hazard ahead.

#include <cstdint>

#include "components/arbiter/arbiter.hpp"

namespace arbiter_test {

// A calm assessment of `vehicle` at simulation time seq / 100 s: leaning 0.3 rad, low
// utilization, nothing ahead, 20 m/s.
inline leanguard::arbiter::Assessment calm(std::uint64_t seq, std::uint32_t vehicle = 1) {
  leanguard::arbiter::Assessment a;
  a.vehicle_id = vehicle;
  a.seq = seq;
  a.sim_time_s = 0.01 * static_cast<double>(seq);
  a.phi_equ_rad = 0.3;
  a.util_equ_front = a.util_equ_rear = 0.3;
  a.util_now_front = a.util_now_rear = 0.3;
  a.peak_util = 0.4;
  a.peak_distance_m = 80.0;
  a.safe_speed_mps = 25.0;
  a.speed_mps = 20.0;
  return a;
}

// A hazard at s 100-150 m (binding point at its start, safe speed 15 m/s) with the given
// envelopes (LOW <= MEDIUM <= STRONG); the vehicle at s 0.
inline leanguard::arbiter::Assessment with_envelopes(leanguard::arbiter::Assessment a, double low,
                                                     double medium, double strong) {
  a.hazard_ahead = true;
  a.s_m = 0.0;
  a.hazard_start_s_m = 100.0;
  a.hazard_binding_s_m = 100.0;
  a.hazard_end_s_m = 150.0;
  a.hazard_safe_speed_mps = 15.0;
  a.envelope_low_mps = low;
  a.envelope_medium_mps = medium;
  a.envelope_strong_mps = strong;
  return a;
}

}  // namespace arbiter_test
