#pragma once
// A scenario profile (speed, chest lean) as a piecewise-linear function of distance along the
// road or of time, held constant before its first and after its last point. Linear pieces keep
// the commanded signals continuous, so the rider never asks for a jump it could not ride.

#include <string>
#include <vector>

namespace leanguard::rider {

enum class ProfileAxis {
  kDistance,  // abscissa is the road's s in metres
  kTime,      // abscissa is simulation time in seconds
};

struct ProfilePoint {
  double at = 0.0;     // s_m or t_s, per the profile's axis
  double value = 0.0;  // SI value (m/s, rad)
};

class Profile {
 public:
  // A constant everywhere.
  explicit Profile(double constant = 0.0);
  // Points with strictly increasing abscissae, all finite; throws std::invalid_argument.
  Profile(ProfileAxis axis, std::vector<ProfilePoint> points);

  ProfileAxis axis() const { return axis_; }
  const std::vector<ProfilePoint>& points() const { return points_; }
  double value(double t_s, double s_m) const;
  // d value / d abscissa (per metre or per second) on the piece containing the abscissa.
  double slope(double t_s, double s_m) const;
  // d value / dt for a rider moving at speed_mps (chain rule on a distance profile).
  double rate(double t_s, double s_m, double speed_mps) const;

 private:
  ProfileAxis axis_ = ProfileAxis::kTime;
  std::vector<ProfilePoint> points_;
};

}  // namespace leanguard::rider
