// ASAM OpenDRIVE import (components/road/opendrive.hpp), with the default selection (the file's
// one road, lane -1) and with a two-road chain, which exercises the link checks.
#include "components/road/opendrive.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = leanguard::fuzz::text_of(data, size);
  leanguard::fuzz::expect_accepted_or_located(
      [&] { leanguard::road::parse_opendrive(text, "fuzz.xodr", {}); });
  leanguard::road::OpenDriveSelection chain;
  chain.road_ids = {"0", "1"};
  chain.lane_id = 1;
  leanguard::fuzz::expect_accepted_or_located(
      [&] { leanguard::road::parse_opendrive(text, "fuzz.xodr", chain); });
  return 0;
}
