#pragma once
// Conversions between the arbiter library's value types and the wire types (RiskAssessment in,
// RiderWarning out), shared by the warning_arbiter node, the batch deployment and the tools that
// test it, so that all convert alike. Every field goes through the types' field tables
// (components/fields); header-only, generated types only, no DDS runtime.

#include <optional>

#include "components/arbiter/arbiter.hpp"
#include "components/wire/wire_fields.hpp"
#include "leanguard_idl/RiderWarning.h"
#include "leanguard_idl/RiskAssessment.h"

namespace leanguard::arbiter_wire {

// Nothing when an enum carries a value outside the IDL (a corrupted or foreign sample).
inline std::optional<arbiter::Assessment> to_assessment(const msg::RiskAssessment& in) {
  const auto a = wire::from_message<arbiter::Assessment>(in);
  if (static_cast<int>(a.status) > static_cast<int>(arbiter::RiskStatus::kInvalidInput) ||
      static_cast<int>(a.horizon_status) > static_cast<int>(arbiter::HorizonStatus::kShort)) {
    return std::nullopt;
  }
  return a;
}

inline void to_risk_assessment(const arbiter::Assessment& a, msg::RiskAssessment& out) {
  wire::to_message(a, out);
}

// The decision with its provenance (the assessment decided on); the writer stamps the rest.
inline void to_rider_warning(const arbiter::Warning& w, bool heartbeat, msg::RiderWarning& out) {
  wire::to_message(w, out);
  out.heartbeat(heartbeat);
}

inline arbiter::Warning from_rider_warning(const msg::RiderWarning& in) {
  return wire::from_message<arbiter::Warning>(in);
}

}  // namespace leanguard::arbiter_wire
