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
