#pragma once
// road library values -> RiskEstimatorCore inputs, for in-process callers (today the core's
// unit tests) that hold road::Horizon rather than the wire's RoadHorizon. Header-only on purpose,
// like components/risk/horizon_adapter.hpp: leanguard_risk_estimator stays free of the road
// library; a caller that has both links both. The fields copied are the ones the wire carries,
// so the core sees the same bits in-process as through DDS.

#include <cstdint>

#include "components/risk_estimator/risk_estimator_core.hpp"
#include "components/road/horizon.hpp"

namespace leanguard::risk_estimator {

inline HorizonInput to_horizon_input(std::uint32_t vehicle_id, std::uint64_t horizon_seq,
                                     const road::Horizon& horizon, double road_length_m) {
  HorizonInput out;
  out.vehicle_id = vehicle_id;
  out.horizon_seq = horizon_seq;
  out.first_index = horizon.first_index;
  out.ds_m = horizon.ds_m;
  out.road_length_m = road_length_m;
  out.samples.reserve(horizon.samples.size());
  for (const road::HorizonSample& s : horizon.samples) {
    out.samples.push_back({s.curvature_1pm, s.dcurvature_ds_1pm2, s.bank_rad, s.mu_x, s.mu_y});
  }
  return out;
}

}  // namespace leanguard::risk_estimator
