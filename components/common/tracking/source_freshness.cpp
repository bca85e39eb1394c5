#include "components/common/tracking/source_freshness.hpp"

#include <random>

namespace leanguard::tracking {

std::uint64_t new_writer_incarnation() {
  std::random_device device;
  std::uint64_t x = 0;
  while (x == 0) x = (static_cast<std::uint64_t>(device()) << 32) ^ device();
  return x;
}

}  // namespace leanguard::tracking
