// ASAM OpenDRIVE import (components/road/opendrive.hpp), with the default selection (the file's
// one road, lane -1) and with a three-road chain, which exercises the link checks.
#include "components/road/opendrive.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = leanguard::fuzz::text_of(data, size);
  // tinyxml2 reads up to the first NUL byte: when what it reads is blank, its "empty document"
  // has no line to name (the import reports line 0 then; the road's owners know).
  const std::string read = text.substr(0, text.find('\0'));
  leanguard::road::LoadWarnings warnings;  // kept, not printed
  leanguard::fuzz::expect_accepted_or_located(
      read, [&] { leanguard::road::parse_opendrive(text, "fuzz.xodr", {}, &warnings); });
  leanguard::road::OpenDriveSelection chain;
  chain.road_ids = {"10", "11", "12"};  // tests/data/opendrive/leanguard_chain.xodr's
  leanguard::fuzz::expect_accepted_or_located(
      read, [&] { leanguard::road::parse_opendrive(text, "fuzz.xodr", chain, &warnings); });
  return 0;
}
