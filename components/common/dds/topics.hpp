#pragma once
// The topic table of docs/system.md, in one place: for each wire type its topic name, its
// generated PubSubType and the name of its QoS profile in config/dds/leanguard_profiles.xml.
// Per-sample topics have one profile per timing mode ("vehicle_state.realtime",
// "vehicle_state.lockstep"); the others have one profile.

#include <string>
#include <string_view>

#include "leanguard_idl/ComponentHealthPubSubTypes.h"
#include "leanguard_idl/PlantTruthPubSubTypes.h"
#include "leanguard_idl/RiderCommandPubSubTypes.h"
#include "leanguard_idl/RiderWarningPubSubTypes.h"
#include "leanguard_idl/RiskAssessmentPubSubTypes.h"
#include "leanguard_idl/RoadHorizonPubSubTypes.h"
#include "leanguard_idl/RoadPositionPubSubTypes.h"
#include "leanguard_idl/VehicleStatePubSubTypes.h"

namespace leanguard::dds {

enum class TimingMode { kRealtime, kLockstep };

inline std::string_view to_string(TimingMode mode) {
  return mode == TimingMode::kLockstep ? "lockstep" : "realtime";
}

template <class T>
struct TopicTraits;

#define LEANGUARD_TOPIC(Type, topic, qos, per_mode)                    \
  template <>                                                          \
  struct TopicTraits<msg::Type> {                                      \
    using PubSubType = msg::Type##PubSubType;                          \
    static constexpr std::string_view topic_name = "leanguard/" topic; \
    static constexpr std::string_view qos_profile = qos;               \
    static constexpr bool qos_per_mode = per_mode;                     \
  }

LEANGUARD_TOPIC(VehicleState, "vehicle_state", "vehicle_state", true);
LEANGUARD_TOPIC(RoadPosition, "road_position", "road_position", true);
LEANGUARD_TOPIC(RoadHorizon, "road_horizon", "road_horizon", false);
LEANGUARD_TOPIC(RiskAssessment, "risk", "risk", true);
LEANGUARD_TOPIC(RiderWarning, "warning", "warning", false);
LEANGUARD_TOPIC(ComponentHealth, "health", "health", false);
LEANGUARD_TOPIC(PlantTruth, "plant_truth", "plant_truth", true);
LEANGUARD_TOPIC(RiderCommand, "rider_command", "rider_command", true);

#undef LEANGUARD_TOPIC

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
