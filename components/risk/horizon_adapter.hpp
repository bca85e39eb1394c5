#pragma once
// road::HorizonSample -> risk::HorizonPoint. Header-only on purpose: leanguard_risk stays free of
// the road library (HorizonSample is a plain struct), a caller that has both links both.

#include "components/risk/risk.hpp"
#include "components/road/horizon.hpp"

namespace leanguard::risk {

inline HorizonPoint to_horizon_point(const road::HorizonSample& s) {
  return {s.s_m,  s.curvature_1pm, s.dcurvature_ds_1pm2, s.bank_rad,
          s.mu_x, s.mu_y,          s.speed_limit_mps};
}

}  // namespace leanguard::risk
