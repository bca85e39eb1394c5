#pragma once
// The two wall clocks every sample is stamped with (Common.idl Stamp).

#include <cstdint>

#include "leanguard_idl/Common.h"

namespace leanguard::dds {

std::int64_t monotonic_ns();
std::int64_t realtime_ns();
// A stamp for "now" at the given simulation time.
msg::Stamp stamp_now(double sim_time_s);

}  // namespace leanguard::dds
