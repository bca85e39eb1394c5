// ros_name_subscriber: what a ROS 2 node would subscribe to, written as plain Fast DDS with none
// of LeanGuard's DDS layer (tests/integration/ros2_naming.sh). ROS 2 cannot be installed here,
// so the ROS names are spelled out by hand as rmw_fastrtps forms them: topic "rt/" + the ROS
// topic name, type "<package>::msg::dds_::<Message>_", and rclcpp's default subscription QoS
// (reliable, volatile, keep last 10). It reads VehicleState and RiderWarning under those names,
// and, as the control, the same topics under LeanGuard's own names.
//   ros_name_subscriber --seconds S [--domain N] [--profiles FILE]
// Prints one line per topic and name ("rt/leanguard/v1/vehicle_state: N samples, ...").
// Exit: 0 after S seconds, 1 DDS error, 2 bad arguments.
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>
#include <thread>

#include "leanguard_idl/RiderWarningPubSubTypes.h"
#include "leanguard_idl/VehicleStatePubSubTypes.h"
#include "leanguard_idl/contract.h"

using namespace eprosima::fastdds::dds;

namespace {

struct Counted {
  std::size_t samples = 0;
  std::size_t bad = 0;  // vehicle id 0 or a non-finite speed: not a LeanGuard sample
  std::set<int> levels;
};

template <class PubSubType>
DataReader* subscribe(DomainParticipant& participant, const std::string& topic_name,
                      const std::string& type_name) {
  TypeSupport type(new PubSubType());
  type->setName(type_name.c_str());
  if (type.register_type(&participant) != ReturnCode_t::RETCODE_OK) return nullptr;
  Topic* topic = participant.create_topic(topic_name, type_name, TOPIC_QOS_DEFAULT);
  Subscriber* subscriber = participant.create_subscriber(SUBSCRIBER_QOS_DEFAULT);
  if (topic == nullptr || subscriber == nullptr) return nullptr;
  DataReaderQos qos = DATAREADER_QOS_DEFAULT;  // rclcpp's default: reliable, volatile, last 10
  qos.reliability().kind = RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = VOLATILE_DURABILITY_QOS;
  qos.history().kind = KEEP_LAST_HISTORY_QOS;
  qos.history().depth = 10;
  return subscriber->create_datareader(topic, qos);
}

// Takes every sample of `reader` into `counted`; `inspect` checks one (true: well formed).
template <class Sample, class Inspect>
void take_all(DataReader* reader, Counted& counted, Inspect inspect) {
  Sample sample;
  SampleInfo info;
  while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    ++counted.samples;
    if (!inspect(sample, counted)) ++counted.bad;
  }
}

bool state_well_formed(const leanguard::msg::VehicleState& state, Counted&) {
  return state.vehicle_id() != 0 && std::isfinite(state.speed_mps());
}

bool warning_well_formed(const leanguard::msg::RiderWarning& warning, Counted& counted) {
  counted.levels.insert(static_cast<int>(warning.level()));
  return warning.vehicle_id() != 0;
}

int usage(const char* why) {
  std::fprintf(stderr,
               "ros_name_subscriber: %s\nusage: ros_name_subscriber --seconds S [--domain N] "
               "[--profiles FILE]\n",
               why);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = -1;
  long domain = std::getenv("LEANGUARD_DOMAIN") ? std::atol(std::getenv("LEANGUARD_DOMAIN")) : 0;
  std::string profiles;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (i + 1 >= argc) return usage("every flag takes a value");
    const char* value = argv[++i];
    char* end = nullptr;
    if (flag == "--seconds") {
      seconds = std::strtod(value, &end);
      if (*end != '\0' || !(seconds > 0 && seconds <= 3600)) return usage("--seconds: 0-3600");
    } else if (flag == "--domain") {
      domain = std::strtol(value, &end, 10);
      if (*end != '\0' || domain < 0 || domain > 232) return usage("--domain: 0-232");
    } else if (flag == "--profiles") {
      profiles = value;
    } else {
      return usage("unknown flag");
    }
  }
  if (seconds <= 0) return usage("--seconds is required");

  // A ROS 2 node's participant on this host: the shipped default profile (UDP on 127.0.0.1), as
  // FASTRTPS_DEFAULT_PROFILES_FILE would give rmw_fastrtps.
  DomainParticipantFactory* factory = DomainParticipantFactory::get_instance();
  DomainParticipant* participant = nullptr;
  if (!profiles.empty() && factory->load_XML_profiles_file(profiles) == ReturnCode_t::RETCODE_OK) {
    participant =
        factory->create_participant_with_profile(static_cast<DomainId_t>(domain), "localhost");
  }
  if (participant == nullptr) {
    std::fprintf(stderr, "ros_name_subscriber: no participant from profile 'localhost' of '%s'\n",
                 profiles.c_str());
    return 1;
  }
  const std::string ros_type_prefix = "leanguard_msgs::msg::dds_::";
  struct Subscription {
    std::string topic;
    DataReader* reader;
    bool states;
    Counted counted;
  };
  const std::string states_topic =
      std::string(LEANGUARD_TOPIC_PREFIX_VehicleState) + "vehicle_state";
  const std::string warning_topic = std::string(LEANGUARD_TOPIC_PREFIX_RiderWarning) + "warning";
  Subscription subscriptions[] = {
      {"rt/" + states_topic,
       subscribe<leanguard::msg::VehicleStatePubSubType>(*participant, "rt/" + states_topic,
                                                         ros_type_prefix + "VehicleState_"),
       true,
       {}},
      {"rt/" + warning_topic,
       subscribe<leanguard::msg::RiderWarningPubSubType>(*participant, "rt/" + warning_topic,
                                                         ros_type_prefix + "RiderWarning_"),
       false,
       {}},
      {states_topic,
       subscribe<leanguard::msg::VehicleStatePubSubType>(*participant, states_topic,
                                                         LEANGUARD_TYPE_NAME_VehicleState),
       true,
       {}},
      {warning_topic,
       subscribe<leanguard::msg::RiderWarningPubSubType>(*participant, warning_topic,
                                                         LEANGUARD_TYPE_NAME_RiderWarning),
       false,
       {}},
  };
  for (const Subscription& s : subscriptions) {
    if (s.reader == nullptr) {
      std::fprintf(stderr, "ros_name_subscriber: cannot subscribe to %s\n", s.topic.c_str());
      return 1;
    }
  }
  std::printf("ros_name_subscriber: ready\n");
  std::fflush(stdout);

  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < deadline) {
    for (Subscription& s : subscriptions) {
      if (s.states) {
        take_all<leanguard::msg::VehicleState>(s.reader, s.counted, state_well_formed);
      } else {
        take_all<leanguard::msg::RiderWarning>(s.reader, s.counted, warning_well_formed);
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  for (const Subscription& s : subscriptions) {
    std::string levels;
    for (int level : s.counted.levels) levels += " " + std::to_string(level);
    std::printf("%s: %zu samples, %zu bad, levels:%s\n", s.topic.c_str(), s.counted.samples,
                s.counted.bad, levels.empty() ? " none" : levels.c_str());
  }
  participant->delete_contained_entities();
  factory->delete_participant(participant);
  return 0;
}
