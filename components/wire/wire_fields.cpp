#include "components/wire/wire_fields.hpp"

namespace leanguard::wire {

// Names exactly as in the IDL, so that a CSV reads like the contract.
std::string_view to_string(msg::MatchStatus value) {
  switch (value) {
    case msg::MATCH_ON_MAP:
      return "MATCH_ON_MAP";
    case msg::MATCH_OFF_MAP:
      return "MATCH_OFF_MAP";
    case msg::MATCH_NOT_INITIALIZED:
      return "MATCH_NOT_INITIALIZED";
  }
  return "UNKNOWN";
}

std::string_view to_string(msg::RiskStatus value) {
  switch (value) {
    case msg::RISK_OK:
      return "RISK_OK";
    case msg::RISK_NO_ADMISSIBLE_LEAN:
      return "RISK_NO_ADMISSIBLE_LEAN";
    case msg::RISK_INVALID_INPUT:
      return "RISK_INVALID_INPUT";
  }
  return "UNKNOWN";
}

std::string_view to_string(msg::HorizonStatus value) {
  switch (value) {
    case msg::HORIZON_OK:
      return "HORIZON_OK";
    case msg::HORIZON_MISSING:
      return "HORIZON_MISSING";
    case msg::HORIZON_STALE:
      return "HORIZON_STALE";
    case msg::HORIZON_SHORT:
      return "HORIZON_SHORT";
  }
  return "UNKNOWN";
}

std::string_view to_string(msg::WarningLevel value) {
  switch (value) {
    case msg::WARNING_NONE:
      return "WARNING_NONE";
    case msg::WARNING_LOW:
      return "WARNING_LOW";
    case msg::WARNING_MEDIUM:
      return "WARNING_MEDIUM";
    case msg::WARNING_STRONG:
      return "WARNING_STRONG";
    case msg::WARNING_UNAVAILABLE:
      return "WARNING_UNAVAILABLE";
  }
  return "UNKNOWN";
}

std::string_view to_string(msg::WarningCause value) {
  switch (value) {
    case msg::CAUSE_NONE:
      return "CAUSE_NONE";
    case msg::CAUSE_CURRENT_LEAN:
      return "CAUSE_CURRENT_LEAN";
    case msg::CAUSE_CURVE_AHEAD:
      return "CAUSE_CURVE_AHEAD";
    case msg::CAUSE_LONGITUDINAL_DEMAND:
      return "CAUSE_LONGITUDINAL_DEMAND";
  }
  return "UNKNOWN";
}

std::string_view to_string(msg::UnavailableReason value) {
  switch (value) {
    case msg::REASON_NONE:
      return "REASON_NONE";
    case msg::REASON_RISK_MISSING:
      return "REASON_RISK_MISSING";
    case msg::REASON_STATE_MISSING:
      return "REASON_STATE_MISSING";
    case msg::REASON_HORIZON_MISSING:
      return "REASON_HORIZON_MISSING";
    case msg::REASON_INVALID_INPUT:
      return "REASON_INVALID_INPUT";
  }
  return "UNKNOWN";
}

std::string_view to_string(msg::LossOfControl value) {
  switch (value) {
    case msg::LOC_NONE:
      return "LOC_NONE";
    case msg::LOC_CAPSIZE:
      return "LOC_CAPSIZE";
    case msg::LOC_SLIDE_FRONT:
      return "LOC_SLIDE_FRONT";
    case msg::LOC_SLIDE_REAR:
      return "LOC_SLIDE_REAR";
    case msg::LOC_ROAD_DEPARTURE:
      return "LOC_ROAD_DEPARTURE";
  }
  return "UNKNOWN";
}

std::string_view to_string(msg::HealthState value) {
  switch (value) {
    case msg::HEALTH_STARTING:
      return "HEALTH_STARTING";
    case msg::HEALTH_RUNNING:
      return "HEALTH_RUNNING";
    case msg::HEALTH_DEGRADED:
      return "HEALTH_DEGRADED";
    case msg::HEALTH_STOPPING:
      return "HEALTH_STOPPING";
  }
  return "UNKNOWN";
}

}  // namespace leanguard::wire
