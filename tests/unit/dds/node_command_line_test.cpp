// The flags every node shares: defaults, environment, and bad input turned into exit code 2.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "components/common/dds/node_command_line.hpp"

using leanguard::dds::NodeCommandLine;
using leanguard::dds::TimingMode;

namespace {

std::optional<int> parse(NodeCommandLine& line, std::vector<std::string> args) {
  args.insert(args.begin(), "node");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  return line.parse(static_cast<int>(argv.size()), argv.data());
}

}  // namespace

TEST(NodeCommandLine, ParsesTheCommonFlags) {
  ::unsetenv("LEANGUARD_DOMAIN");
  NodeCommandLine line("node_a", "test");
  const auto result = parse(line, {"--domain", "42", "--mode", "lockstep", "--dds-profile", "lan",
                                   "--dds-profiles", "/tmp/x.xml", "--log-level", "warn"});
  ASSERT_FALSE(result.has_value());
  EXPECT_EQ(line.options().domain_id, 42);
  EXPECT_EQ(line.options().mode, TimingMode::kLockstep);
  EXPECT_EQ(line.options().dds_profile, "lan");
  EXPECT_EQ(line.options().dds_profiles_file, "/tmp/x.xml");
}

TEST(NodeCommandLine, DomainComesFromTheEnvironment) {
  ::setenv("LEANGUARD_DOMAIN", "17", 1);
  NodeCommandLine line("node_b", "test");
  ASSERT_FALSE(parse(line, {}).has_value());
  EXPECT_EQ(line.options().domain_id, 17);
  EXPECT_EQ(line.options().dds_profile, "localhost");
  EXPECT_EQ(line.options().mode, TimingMode::kRealtime);
  ::unsetenv("LEANGUARD_DOMAIN");
}

TEST(NodeCommandLine, BadInputExitsTwo) {
  const std::vector<std::vector<std::string>> bad = {
      {"--bogus"},        {"--domain", "233"},         {"--domain", "x"},
      {"--mode", "fast"}, {"--log-level", "loud"},     {"--config", "/nonexistent.yaml"},
      {"stray"},          {"--serve-vehicles", "3-1"}, {"--serve-vehicles", "x"}};
  int i = 0;
  for (const auto& args : bad) {
    NodeCommandLine line("node_bad" + std::to_string(i++), "test");
    EXPECT_EQ(parse(line, args), std::optional<int>(2)) << args[0];
  }
}

TEST(NodeCommandLine, ServeVehiclesGivesTheParticipantItsSlice) {
  NodeCommandLine line("node_slice", "test");
  ASSERT_FALSE(parse(line, {"--serve-vehicles", "1-100,200"}).has_value());
  ASSERT_TRUE(line.options().serve_vehicles.has_value());
  const auto config = line.options().participant_config();
  EXPECT_TRUE(config.vehicles.contains(200));
  EXPECT_FALSE(config.vehicles.contains(150));
  NodeCommandLine unset("node_slice_unset", "test");
  ASSERT_FALSE(parse(unset, {}).has_value());
  EXPECT_FALSE(unset.options().serve_vehicles.has_value());  // the config's key decides
  EXPECT_TRUE(unset.options().participant_config().vehicles.all());
}

TEST(NodeCommandLine, HelpExitsZero) {
  NodeCommandLine line("node_help", "test");
  EXPECT_EQ(parse(line, {"--help"}), std::optional<int>(0));
}

// --secure names the credentials folder (or LEANGUARD_SECURITY_DIR does); the participant uses
// the program's own identity in it. A folder that does not exist is a bad flag.
TEST(NodeCommandLine, SecureNamesTheCredentialsAndTheProgramsIdentity) {
  ::unsetenv("LEANGUARD_SECURITY_DIR");
  const std::string dir = ::testing::TempDir();
  NodeCommandLine plain("node_plain", "test");
  ASSERT_FALSE(parse(plain, {}).has_value());
  EXPECT_EQ(plain.options().participant_config().security_dir, "");

  NodeCommandLine secure("node_secure", "test");
  ASSERT_FALSE(parse(secure, {"--secure", dir}).has_value());
  EXPECT_EQ(secure.options().participant_config().security_dir, dir);
  EXPECT_EQ(secure.options().participant_config().identity, "node_secure");

  ::setenv("LEANGUARD_SECURITY_DIR", dir.c_str(), 1);
  NodeCommandLine from_env("node_env", "test");
  ASSERT_FALSE(parse(from_env, {}).has_value());
  EXPECT_EQ(from_env.options().security_dir, dir);
  ::unsetenv("LEANGUARD_SECURITY_DIR");

  NodeCommandLine missing("node_missing", "test");
  EXPECT_EQ(parse(missing, {"--secure", "/nonexistent/credentials"}), std::optional<int>(2));
}

// The participant's name says which process it is and which vehicles it serves (the format
// docs/operations.md, "Participant names", documents).
TEST(NodeCommandLine, ParticipantIsNamedAfterTheProgramAndItsVehicles) {
  using leanguard::dds::participant_name;
  EXPECT_EQ(participant_name("road_map", {}), "leanguard/road_map/vehicles=all");
  EXPECT_EQ(participant_name("plant", {1}), "leanguard/plant/vehicles=1");
  // Ascending whatever the order given; consecutive ids as one range, a repeat once.
  EXPECT_EQ(participant_name("plant", {7, 2, 1, 3, 3, 9, 10}),
            "leanguard/plant/vehicles=1-3,7,9-10");
  EXPECT_EQ(participant_name("replay", {4294967295u}), "leanguard/replay/vehicles=4294967295");
  NodeCommandLine line("node_named", "test");
  ASSERT_FALSE(parse(line, {}).has_value());
  EXPECT_EQ(line.options().participant_config().participant_name,
            "leanguard/node_named/vehicles=all");
  EXPECT_EQ(line.options().participant_config({5, 6}).participant_name,
            "leanguard/node_named/vehicles=5-6");
  // Every other id of 0 .. 999: far more than Fast DDS's 255 characters can spell.
  std::vector<std::uint32_t> many;
  for (std::uint32_t id = 0; id < 1000; id += 2) many.push_back(id);
  const std::string name = participant_name("plant", many);
  EXPECT_LE(name.size(), 255u);
  EXPECT_EQ(name.rfind("leanguard/plant/vehicles=0,2,4,", 0), 0u) << name;
  EXPECT_EQ(name.substr(name.size() - 4), ",...") << name;
}

TEST(NodeCommandLine, NamingComesFromTheFlagOrTheEnvironmentElseIsLeftToTheConfig) {
  ::unsetenv("LEANGUARD_NAMING");
  NodeCommandLine unset("node_naming_unset", "test");
  ASSERT_FALSE(parse(unset, {}).has_value());
  EXPECT_FALSE(unset.options().naming.has_value());  // the config's key decides
  EXPECT_EQ(unset.options().participant_config().naming, leanguard::dds::Naming::kLeanGuard);

  NodeCommandLine flag("node_naming_flag", "test");
  ASSERT_FALSE(parse(flag, {"--naming", "ros2"}).has_value());
  EXPECT_EQ(flag.options().naming, leanguard::dds::Naming::kRos2);
  EXPECT_EQ(flag.options().participant_config().naming, leanguard::dds::Naming::kRos2);

  ::setenv("LEANGUARD_NAMING", "ros2", 1);
  NodeCommandLine env("node_naming_env", "test");
  ASSERT_FALSE(parse(env, {}).has_value());
  EXPECT_EQ(env.options().naming, leanguard::dds::Naming::kRos2);
  NodeCommandLine flag_wins("node_naming_flag_wins", "test");
  ASSERT_FALSE(parse(flag_wins, {"--naming", "leanguard"}).has_value());
  EXPECT_EQ(flag_wins.options().naming, leanguard::dds::Naming::kLeanGuard);
  ::unsetenv("LEANGUARD_NAMING");

  NodeCommandLine bad("node_naming_bad", "test");
  EXPECT_EQ(parse(bad, {"--naming", "ros3"}), std::optional<int>(2));
}
