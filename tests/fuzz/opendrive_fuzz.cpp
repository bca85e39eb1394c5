// ASAM OpenDRIVE import (components/road/opendrive.hpp), with the default selection (the file's
// one road, lane -1), with a three-road chain, which exercises the link checks, and with routes
// through whatever network the input holds: straight on from road "1", the shortest path from
// road "0" to road "3", and from a pose.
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
  leanguard::road::OpenDriveSelection straightest;
  straightest.route.start_road = "1";
  straightest.route.at_junctions = leanguard::road::JunctionChoice::kStraightest;
  leanguard::fuzz::expect_accepted_or_located(
      read, [&] { leanguard::road::parse_opendrive(text, "fuzz.xodr", straightest, &warnings); });
  leanguard::road::OpenDriveSelection shortest;
  shortest.route.start_road = "0";
  shortest.route.to_road = "3";
  shortest.route.at_junctions = leanguard::road::JunctionChoice::kShortestPath;
  leanguard::fuzz::expect_accepted_or_located(
      read, [&] { leanguard::road::parse_opendrive(text, "fuzz.xodr", shortest, &warnings); });
  leanguard::road::OpenDriveSelection posed;
  posed.route.start_pose = leanguard::road::Pose2{40.0, -10.0, -1.4};
  leanguard::fuzz::expect_accepted_or_located(
      read, [&] { leanguard::road::parse_opendrive(text, "fuzz.xodr", posed, &warnings); });
  return 0;
}
