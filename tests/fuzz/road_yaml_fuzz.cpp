// LeanGuard road files (components/road/road_yaml.hpp).
#include "components/road/road_yaml.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = leanguard::fuzz::text_of(data, size);
  leanguard::fuzz::expect_accepted_or_located(
      text, [&] { leanguard::road::parse_road_yaml(text, "fuzz_road.yaml"); });
  return 0;
}
