// The flags every node shares: defaults, environment, and bad input turned into exit code 2.
#include <gtest/gtest.h>

#include <cstdlib>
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
      {"--bogus"},        {"--domain", "233"},     {"--domain", "x"},
      {"--mode", "fast"}, {"--log-level", "loud"}, {"--config", "/nonexistent.yaml"},
      {"stray"}};
  int i = 0;
  for (const auto& args : bad) {
    NodeCommandLine line("node_bad" + std::to_string(i++), "test");
    EXPECT_EQ(parse(line, args), std::optional<int>(2)) << args[0];
  }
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
