// Rider parameter files (sim/rider/rider_parameters.hpp), read as load_rider_parameters does.
#include "components/common/config/yaml_reader.hpp"
#include "sim/rider/rider_parameters.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = leanguard::fuzz::text_of(data, size);
  leanguard::fuzz::expect_accepted_or_located(text, [&] {
    auto doc = leanguard::config::YamlMap::load_string(text, "fuzz_rider.yaml");
    leanguard::rider::read_rider_parameters(doc);
  });
  return 0;
}
