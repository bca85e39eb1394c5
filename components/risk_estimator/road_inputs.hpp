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
    HorizonSampleValue& v = out.samples.emplace_back();
    v.curvature_1pm = s.curvature_1pm;
    v.dcurvature_1pm2 = s.dcurvature_ds_1pm2;
    v.bank_rad = s.bank_rad;
    v.grade_rad = s.grade_rad;
    v.mu_x_map = s.mu_x;
    v.mu_y_map = s.mu_y;
    v.speed_limit_mps = s.speed_limit_mps;
    v.road_width_m = s.width_m;
  }
  return out;
}

}  // namespace leanguard::risk_estimator
