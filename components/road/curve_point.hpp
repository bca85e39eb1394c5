#pragma once
// What a reference line knows at one arc length: exact pose, curvature and its rate.

namespace leanguard::road {

struct CurvePoint {
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;
  double curvature_1pm = 0.0;       // > 0 turning left
  double dcurvature_ds_1pm2 = 0.0;  // per metre of arc length along the curve itself
};

}  // namespace leanguard::road
