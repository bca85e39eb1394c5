#include "components/common/dds/clock.hpp"

#include <time.h>

namespace leanguard::dds {
namespace {
std::int64_t read_ns(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}
}  // namespace

std::int64_t monotonic_ns() {
  return read_ns(CLOCK_MONOTONIC);
}
std::int64_t realtime_ns() {
  return read_ns(CLOCK_REALTIME);
}

msg::Stamp stamp_now(double sim_time_s) {
  msg::Stamp stamp;
  stamp.sim_time_s(sim_time_s);
  stamp.monotonic_ns(monotonic_ns());
  stamp.realtime_ns(realtime_ns());
  return stamp;
}

}  // namespace leanguard::dds
