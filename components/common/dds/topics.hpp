#pragma once
// The topic table of docs/system.md, in one place: for each wire type its topic name, its
// generated PubSubType and the name of its QoS profile in config/dds/leanguard_profiles.xml.
// Topics whose QoS depends on the timing mode (the per-sample ones and the warning) have one
// profile per mode ("vehicle_state.realtime", "vehicle_state.lockstep"); the others have one.
// The topic's prefix (leanguard/v1/ for data, leanguard/ for health) and the type's DDS name
// (with its hash) come from the contract header generated from the IDL
// (leanguard_idl/contract.h, docs/system.md, "The wire contract").

#include <string>
#include <string_view>
#include <type_traits>

#include <fastcdr/exceptions/Exception.h>

#include <cstdint>

#include "leanguard_idl/ComponentHealthPubSubTypes.h"
#include "leanguard_idl/PlantTruthPubSubTypes.h"
#include "leanguard_idl/RiderCommandPubSubTypes.h"
#include "leanguard_idl/RiderWarningPubSubTypes.h"
#include "leanguard_idl/RiskAssessmentPubSubTypes.h"
#include "leanguard_idl/RoadHorizonPubSubTypes.h"
#include "leanguard_idl/RoadPositionPubSubTypes.h"
#include "leanguard_idl/VehicleStatePubSubTypes.h"
#include "leanguard_idl/contract.h"

namespace leanguard::dds {

enum class TimingMode { kRealtime, kLockstep };

inline std::string_view to_string(TimingMode mode) {
  return mode == TimingMode::kLockstep ? "lockstep" : "realtime";
}

// How topics and types are named on the wire (docs/system.md, "ROS 2 naming"). kLeanGuard: the
// contract's names (leanguard/v1/vehicle_state, the IDL name with its hash). kRos2: what a ROS 2
// node of the leanguard_msgs package expects: rt/leanguard/v1/vehicle_state and
// leanguard_msgs::msg::dds_::VehicleState_, with the realtime per-sample writers reliable (a ROS
// subscriber is reliable by default, and a reliable reader never matches a best-effort writer).
enum class Naming { kLeanGuard, kRos2 };

inline std::string_view to_string(Naming naming) {
  return naming == Naming::kRos2 ? "ros2" : "leanguard";
}
// The naming a config key or flag names: "ros2", else LeanGuard's (the caller has checked the
// text is one of to_string's).
inline Naming naming_from(std::string_view text) {
  return text == "ros2" ? Naming::kRos2 : Naming::kLeanGuard;
}

template <class T>
struct TopicTraits;

namespace detail {
// Payloads CheckedPubSubType refused in this thread. Fast DDS deserializes a sample inside the
// take() that returns it, in the taking thread, so a reader that reads this count around its
// take learns how many samples it dropped, even with other readers of the type in the process.
inline thread_local std::uint64_t refused_payloads = 0;

// A ComponentHealth that does not decode as this build's, read as far as its stable prefix
// (contract version and hash, component name, instance): true, with only those members set,
// when they decode and name another contract, so that a peer whose health is shorter than ours
// (another version's) is still heard and refused by name (contract.hpp). Defined in
// contract.cpp.
bool decode_health_prefix(eprosima::fastrtps::rtps::SerializedPayload_t* payload,
                          msg::ComponentHealth* health);
}  // namespace detail

// The generated type, except that a payload its deserializer cannot decode is refused instead
// of thrown on. Fast CDR throws for bytes no LeanGuard writer produces (an encapsulation that
// is not CDR, a boolean byte other than 0 or 1) and the generated code catches only a short
// payload, so one forged sample would escape take() and end the node; refused, Fast DDS drops
// the sample and the reader counts it (Reader::take_each).
//
// It is registered under the type name of the contract header (the IDL name plus the type's
// hash): an endpoint whose IDL differs has another name, and DDS never matches the two, so
// no sample of an altered type is ever decoded as ours with its fields shifted.
template <class GeneratedType>
class CheckedPubSubType : public GeneratedType {
 public:
  using Generated = GeneratedType;

  CheckedPubSubType() : CheckedPubSubType(TopicTraits<typename Generated::type>::type_name) {}
  // Under another name (ROS 2 naming): the same bytes on the wire.
  explicit CheckedPubSubType(std::string_view type_name) {
    this->setName(std::string(type_name).c_str());
  }

  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    bool decoded = false;
    try {
      decoded = Generated::deserialize(payload, data);
    } catch (const eprosima::fastcdr::exception::Exception&) {
      decoded = false;
    }
    if constexpr (std::is_same_v<typename Generated::type, msg::ComponentHealth>) {
      if (!decoded)
        decoded = detail::decode_health_prefix(payload, static_cast<msg::ComponentHealth*>(data));
    }
    if (!decoded) ++detail::refused_payloads;
    return decoded;
  }
};

#define LEANGUARD_TOPIC(Type, topic, qos, per_mode)                                            \
  template <>                                                                                  \
  struct TopicTraits<msg::Type> {                                                              \
    using PubSubType = CheckedPubSubType<msg::Type##PubSubType>;                               \
    static constexpr std::string_view topic_name = LEANGUARD_TOPIC_PREFIX_##Type topic;        \
    static constexpr std::string_view type_name = LEANGUARD_TYPE_NAME_##Type;                  \
    static constexpr std::string_view ros_type_name = "leanguard_msgs::msg::dds_::" #Type "_"; \
    static constexpr std::string_view qos_profile = qos;                                       \
    static constexpr bool qos_per_mode = per_mode;                                             \
  }

LEANGUARD_TOPIC(VehicleState, "vehicle_state", "vehicle_state", true);
LEANGUARD_TOPIC(RoadPosition, "road_position", "road_position", true);
LEANGUARD_TOPIC(RoadHorizon, "road_horizon", "road_horizon", false);
LEANGUARD_TOPIC(RiskAssessment, "risk", "risk", true);
LEANGUARD_TOPIC(RiderWarning, "warning", "warning", true);
LEANGUARD_TOPIC(ComponentHealth, "health", "health", false);
LEANGUARD_TOPIC(PlantTruth, "plant_truth", "plant_truth", true);
LEANGUARD_TOPIC(RiderCommand, "rider_command", "rider_command", true);

#undef LEANGUARD_TOPIC

// T's topic and type names on the wire under `naming`.
template <class T>
std::string topic_name(Naming naming) {
  const std::string name(TopicTraits<T>::topic_name);
  return naming == Naming::kRos2 ? "rt/" + name : name;
}
template <class T>
std::string type_name(Naming naming) {
  return std::string(naming == Naming::kRos2 ? TopicTraits<T>::ros_type_name
                                             : TopicTraits<T>::type_name);
}

// The QoS profile name a writer or reader of T uses in the given timing mode.
template <class T>
std::string qos_profile_name(TimingMode mode) {
  std::string name(TopicTraits<T>::qos_profile);
  if constexpr (TopicTraits<T>::qos_per_mode) {
    name += ".";
    name += to_string(mode);
  }
  return name;
}

}  // namespace leanguard::dds
