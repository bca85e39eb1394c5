// participant_names: the names discovery shows for the participants on the domain. Prints each
// name once as it is discovered ("participant NAME"), and ends with exit 0 as soon as every
// --expect name was seen, or exit 1 naming the missing ones after --timeout seconds. For the
// participant-name test (tests/integration/replay.sh; the format: dds::participant_name).
//   participant_names --expect NAME [--expect NAME]... [--timeout S] [--domain N] ...
#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include <chrono>
#include <cstdio>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "components/common/dds/node_command_line.hpp"
#include "components/common/dds/participant.hpp"

namespace leanguard {
namespace {

class NameListener : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  void on_participant_discovery(
      eprosima::fastdds::dds::DomainParticipant*,
      eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    const std::string name = info.info.m_participantName.to_string();
    std::lock_guard lock(mutex_);
    if (names_.insert(name).second) {
      std::printf("participant %s\n", name.c_str());
      std::fflush(stdout);
    }
  }
  bool saw(const std::string& name) {
    std::lock_guard lock(mutex_);
    return names_.count(name) > 0;
  }

 private:
  std::mutex mutex_;
  std::set<std::string> names_;
};

int run(int argc, char** argv) {
  std::vector<std::string> expected;
  double timeout_s = 20.0;
  dds::NodeCommandLine line("participant_names", "test tool: participant names on the domain");
  line.app().add_option("--expect", expected, "a name that must be discovered (repeatable)");
  line.app().add_option("--timeout", timeout_s, "seconds to wait for them");
  if (auto code = line.parse(argc, argv)) return *code;
  NameListener listener;
  dds::Participant participant(line.options().participant_config(), &listener);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    std::string missing;
    for (const auto& name : expected) {
      if (!listener.saw(name)) missing += " " + name;
    }
    if (missing.empty()) return 0;
    if (std::chrono::steady_clock::now() >= deadline) {
      std::fprintf(stderr, "participant_names: not discovered within %.1f s:%s\n", timeout_s,
                   missing.c_str());
      return 1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

}  // namespace
}  // namespace leanguard

int main(int argc, char** argv) {
  try {
    return leanguard::run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "participant_names: %s\n", e.what());
    return 2;
  }
}
