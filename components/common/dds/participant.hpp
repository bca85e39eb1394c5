#pragma once
// The process's one DomainParticipant, created from a named profile of a validated Fast DDS XML
// file, with one publisher and one subscriber. Owns the topics (one per wire type, registered on
// first use). Every failure to set up is a SetupError naming the file and the profile.

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/ContentFilteredTopic.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <map>
#include <string>

#include "components/common/config/vehicle_slice.hpp"
#include "components/common/dds/setup_error.hpp"
#include "components/common/dds/topics.hpp"
#include "components/common/dds/vehicle_filter.hpp"

namespace leanguard::dds {

struct ParticipantConfig {
  int domain_id = 0;
  std::string profiles_file;                // Fast DDS XML with LeanGuard's profiles
  std::string profile_name = "localhost";   // participant profile in that file
  TimingMode mode = TimingMode::kRealtime;  // picks the per-sample topics' QoS profiles
  Naming naming = Naming::kLeanGuard;       // topic and type names on the wire (topics.hpp)
  // The participant's name as discovery shows it to other participants and tools; empty: the
  // profile's <name>. Nodes use participant_name() (node_command_line.hpp).
  std::string participant_name;
  // DDS Security (security.hpp): a credentials folder made by launch_scripts/make_certs.sh, and
  // the identity whose certificate, key and permissions in it this participant uses (a program
  // name). Empty folder: a plain participant.
  std::string security_dir;
  std::string identity;
  // The vehicles this process serves: its readers of per-vehicle topics are filtered to them
  // (reader_topic, vehicle_filter.hpp). Every vehicle by default.
  config::VehicleSlice vehicles = {};
};

// Loads the profiles file into Fast DDS, after checking that it exists and is well-formed XML
// (so that errors name file and line; Fast DDS itself only says "rejected"). Idempotent.
void load_profiles_file(const std::string& path);

class Participant {
 public:
  // `listener` (optional) hears discovery from the first moment; it must outlive the participant.
  explicit Participant(const ParticipantConfig& config,
                       eprosima::fastdds::dds::DomainParticipantListener* listener = nullptr);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  eprosima::fastdds::dds::DomainParticipant& get() { return *participant_; }
  eprosima::fastdds::dds::Publisher& publisher() { return *publisher_; }
  eprosima::fastdds::dds::Subscriber& subscriber() { return *subscriber_; }
  const ParticipantConfig& config() const { return config_; }
  // For an endpoint Fast DDS refused: under DDS Security, the permissions file that must grant
  // it (the usual cause); empty for a plain participant.
  std::string refusal_hint() const;

  template <class T>
  eprosima::fastdds::dds::Topic& topic() {
    using Traits = TopicTraits<T>;
    return topic_for(topic_name<T>(config_.naming),
                     eprosima::fastdds::dds::TypeSupport(
                         new typename Traits::PubSubType(type_name<T>(config_.naming))));
  }

  // What a reader of T subscribes to: the topic, or, for a per-vehicle type in a process that
  // serves a slice of the vehicles, a ContentFilteredTopic of it with that slice.
  template <class T>
  eprosima::fastdds::dds::TopicDescription& reader_topic() {
    eprosima::fastdds::dds::Topic& related = topic<T>();
    if constexpr (PerVehicle<T>) {
      if (!config_.vehicles.all()) return filtered_topic(related);
    }
    return related;
  }

 private:
  eprosima::fastdds::dds::Topic& topic_for(const std::string& topic_name,
                                           const eprosima::fastdds::dds::TypeSupport& type);
  eprosima::fastdds::dds::TopicDescription& filtered_topic(eprosima::fastdds::dds::Topic& related);

  ParticipantConfig config_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
  std::map<std::string, eprosima::fastdds::dds::TopicDescription*> filtered_topics_;
};

}  // namespace leanguard::dds
