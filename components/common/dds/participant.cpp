#include "components/common/dds/participant.hpp"

#include <tinyxml2.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include <filesystem>
#include <set>

#include "components/common/config/config_file.hpp"
#include "components/common/dds/profile_policy.hpp"
#include "components/common/dds/security.hpp"

namespace leanguard::dds {
namespace {

using eprosima::fastdds::dds::DomainParticipantFactory;
using eprosima::fastdds::dds::DomainParticipantQos;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

}  // namespace

void load_profiles_file(const std::string& path) {
  static std::set<std::string> loaded;
  const std::string canonical =
      std::filesystem::exists(path) ? std::filesystem::canonical(path).string() : path;
  if (loaded.count(canonical)) return;
  // The gate every configuration file passes: no directory, device, FIFO or oversized file
  // reaches tinyxml2 (a FIFO would block it, /dev/zero grow it without bound).
  if (auto problem = config::config_file_problem(path)) {
    throw SetupError(path + ": DDS profiles file: " + *problem);
  }
  tinyxml2::XMLDocument document;
  if (document.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) {
    throw SetupError(path + ":" + std::to_string(document.ErrorLineNum()) +
                     ": DDS profiles file is not well-formed XML: " + document.ErrorStr());
  }
  if (DomainParticipantFactory::get_instance()->load_XML_profiles_file(path) !=
      ReturnCode::RETCODE_OK) {
    throw SetupError(path +
                     ": Fast DDS rejected the profiles file (its parser's message is on stdout; "
                     "an unknown element makes it reject the whole file)");
  }
  loaded.insert(canonical);
}

Participant::Participant(const ParticipantConfig& config,
                         eprosima::fastdds::dds::DomainParticipantListener* listener)
    : config_(config) {
  if (config.domain_id < 0 || config.domain_id > 232) {
    throw SetupError("--domain: " + std::to_string(config.domain_id) +
                     " is outside Fast DDS's domain range 0-232");
  }
  load_profiles_file(config.profiles_file);
  auto* factory = DomainParticipantFactory::get_instance();
  DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(config.profile_name, qos) !=
      ReturnCode::RETCODE_OK) {
    throw SetupError(config.profiles_file + ": no participant profile named '" +
                     config.profile_name + "'");
  }
  const auto problems = check_participant_qos(qos, required_scope(config.profile_name));
  if (!problems.empty()) {
    std::string text =
        config.profiles_file + ": participant profile '" + config.profile_name + "' is refused:";
    for (const auto& problem : problems) text += "\n  - it " + problem;
    throw SetupError(text);
  }
  if (!config.participant_name.empty()) qos.name(config.participant_name);
  // After the policy check, which it cannot weaken: security adds properties, no transport.
  if (!config.security_dir.empty()) {
    enable_security(qos, security_files(config.security_dir, config.identity));
  }
  participant_ = factory->create_participant(
      static_cast<eprosima::fastdds::dds::DomainId_t>(config.domain_id), qos, listener);
  if (participant_ == nullptr) {
    std::string text = config.profiles_file +
                       ": Fast DDS could not create a participant from profile '" +
                       config.profile_name + "' on domain " + std::to_string(config.domain_id);
    if (!config.security_dir.empty()) {
      text += " with the DDS Security credentials of '" + config.identity + "' in " +
              config.security_dir +
              " (Fast DDS's reason is on stdout: a certificate or signature that does not "
              "verify, or a permissions file without a grant for the certificate's subject)";
    }
    throw SetupError(text);
  }
  // Every participant knows the vehicle filter, so that a writer can apply it for its readers.
  if (participant_->register_content_filter_factory(
          kVehicleSliceFilterClass, &vehicle_slice_filter_factory()) != ReturnCode::RETCODE_OK) {
    throw SetupError("Fast DDS refused the vehicle filter class " +
                     std::string(kVehicleSliceFilterClass));
  }
  publisher_ = participant_->create_publisher(eprosima::fastdds::dds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(eprosima::fastdds::dds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    throw SetupError("Fast DDS could not create the publisher or subscriber");
  }
}

std::string Participant::refusal_hint() const {
  if (config_.security_dir.empty()) return "";
  return " (DDS Security: is it granted to '" + config_.identity + "' by " +
         security_files(config_.security_dir, config_.identity).permissions + "?)";
}

Participant::~Participant() {
  if (participant_ == nullptr) return;
  participant_->delete_contained_entities();
  DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

eprosima::fastdds::dds::Topic& Participant::topic_for(const std::string& topic_name,
                                                      const eprosima::fastdds::dds::TypeSupport& type) {
  if (auto found = topics_.find(topic_name); found != topics_.end()) return *found->second;
  if (type.register_type(participant_) != ReturnCode::RETCODE_OK) {
    throw SetupError("cannot register type " + type.get_type_name());
  }
  auto* topic = participant_->create_topic(topic_name, type.get_type_name(),
                                           eprosima::fastdds::dds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) throw SetupError("cannot create topic " + topic_name);
  topics_.emplace(topic_name, topic);
  return *topic;
}

eprosima::fastdds::dds::TopicDescription& Participant::filtered_topic(
    eprosima::fastdds::dds::Topic& related) {
  const std::string name = related.get_name() + "/vehicles=" + config_.vehicles.text();
  if (auto found = filtered_topics_.find(name); found != filtered_topics_.end())
    return *found->second;
  auto* filtered = participant_->create_contentfilteredtopic(
      name, &related, config_.vehicles.text(), {}, kVehicleSliceFilterClass);
  if (filtered == nullptr) throw SetupError("cannot create the filtered topic " + name);
  filtered_topics_.emplace(name, filtered);
  return *filtered;
}

}  // namespace leanguard::dds
