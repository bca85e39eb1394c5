#include "components/vehicle/vehicle_parameters.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace leanguard::model {
namespace {

// Plausible ranges for a powered two-wheeler with its rider, from a 125 cc scooter to a heavy
// tourer (Cossalter, Motorcycle Dynamics, ch. 2-4 and table 7.2; Sharp & Limebeer 2001 for the
// rider). They catch unit mistakes (mm for m, g for kg) and typos, not unusual vehicles.
struct Range {
  double min;
  double max;
  bool min_inclusive;
};

constexpr Range kPositiveUpTo(double max) {
  return {0.0, max, false};
}
constexpr Range kClosed(double min, double max) {
  return {min, max, true};
}

std::string describe(const Range& range) {
  std::ostringstream text;
  text << (range.min_inclusive ? "[" : "(") << range.min << ", " << range.max << "]";
  return text.str();
}

void check_range(std::vector<ParameterProblem>& problems, const std::string& key, double value,
                 const Range& range) {
  if (!std::isfinite(value)) {
    problems.push_back({key, "must be finite"});
    return;
  }
  const bool above = range.min_inclusive ? value >= range.min : value > range.min;
  if (!above || value > range.max) {
    std::ostringstream text;
    text << "value " << value << " is outside the plausible range " << describe(range);
    problems.push_back({key, text.str()});
  }
}

void check_inertia(std::vector<ParameterProblem>& problems, const std::string& key,
                   const InertiaTensor& inertia, double max_moment_kgm2, double max_product_kgm2) {
  const std::size_t before = problems.size();
  check_range(problems, key + ".xx_kgm2", inertia.xx_kgm2, kPositiveUpTo(max_moment_kgm2));
  check_range(problems, key + ".yy_kgm2", inertia.yy_kgm2, kPositiveUpTo(max_moment_kgm2));
  check_range(problems, key + ".zz_kgm2", inertia.zz_kgm2, kPositiveUpTo(max_moment_kgm2));
  check_range(problems, key + ".xz_kgm2", inertia.xz_kgm2,
              kClosed(-max_product_kgm2, max_product_kgm2));
  if (problems.size() != before) return;
  // The x-z block [[xx, -xz], [-xz, zz]] must be positive definite.
  const double determinant = inertia.xx_kgm2 * inertia.zz_kgm2 - inertia.xz_kgm2 * inertia.xz_kgm2;
  if (!(determinant > 0.0)) {
    problems.push_back(
        {key + ".xz_kgm2", "inertia tensor is not positive definite (xx*zz <= xz^2)"});
    return;
  }
  // A rigid body's principal moments obey the triangle inequality. Published lumped data break
  // it by rounding (Cossalter's sport-tourer: yy 84.0 > xx + zz = 83.9), hence 5 % slack.
  const double mean = 0.5 * (inertia.xx_kgm2 + inertia.zz_kgm2);
  const double half_gap = 0.5 * (inertia.xx_kgm2 - inertia.zz_kgm2);
  const double radius = std::hypot(half_gap, inertia.xz_kgm2);
  const double principal[3] = {mean + radius, inertia.yy_kgm2, mean - radius};
  const double sum = principal[0] + principal[1] + principal[2];
  for (double moment : principal) {
    if (moment > 1.05 * (sum - moment)) {
      problems.push_back(
          {key,
           "principal moments violate the triangle inequality (one exceeds the sum of the "
           "other two by more than 5 %): not a rigid body"});
      return;
    }
  }
}

void check_tyre(std::vector<ParameterProblem>& problems, const std::string& key,
                const TyreParameters& tyre) {
  check_range(problems, key + ".cornering_stiffness_per_rad", tyre.cornering_stiffness_per_rad,
              kClosed(2.0, 40.0));
  check_range(problems, key + ".camber_stiffness_per_rad", tyre.camber_stiffness_per_rad,
              kClosed(0.0, 3.0));
  check_range(problems, key + ".relaxation_length_m", tyre.relaxation_length_m, kClosed(0.02, 1.0));
  check_range(problems, key + ".crown_radius_m", tyre.crown_radius_m, kClosed(0.0, 0.15));
  check_range(problems, key + ".pneumatic_trail_m", tyre.pneumatic_trail_m, kClosed(0.0, 0.1));
  check_range(problems, key + ".spin_inertia_kgm2", tyre.spin_inertia_kgm2, kClosed(0.0, 3.0));
  check_range(problems, key + ".rolling_radius_m", tyre.rolling_radius_m, kClosed(0.15, 0.45));
  if (std::isfinite(tyre.crown_radius_m) && std::isfinite(tyre.rolling_radius_m) &&
      tyre.crown_radius_m >= tyre.rolling_radius_m) {
    problems.push_back({key + ".crown_radius_m", "must be smaller than rolling_radius_m"});
  }
}

}  // namespace

double VehicleParameters::upright_cog_height_m() const {
  return (main_body.mass_kg * main_body.cog_height_m +
          chest.mass_kg * (chest.joint_height_m + chest.cog_above_joint_m)) /
         total_mass_kg();
}

std::vector<ParameterProblem> find_parameter_problems(const VehicleParameters& p) {
  std::vector<ParameterProblem> problems;
  check_range(problems, "main_body.mass_kg", p.main_body.mass_kg, kClosed(40.0, 600.0));
  check_range(problems, "main_body.cog_height_m", p.main_body.cog_height_m, kClosed(0.25, 1.0));
  check_inertia(problems, "main_body.inertia", p.main_body.inertia, 600.0, 100.0);
  check_range(problems, "chest.mass_kg", p.chest.mass_kg, kClosed(15.0, 100.0));
  check_range(problems, "chest.joint_height_m", p.chest.joint_height_m, kClosed(0.4, 1.4));
  check_range(problems, "chest.cog_above_joint_m", p.chest.cog_above_joint_m, kClosed(0.1, 0.6));
  check_inertia(problems, "chest.inertia", p.chest.inertia, 10.0, 5.0);
  check_range(problems, "geometry.front_contact_ahead_m", p.front_contact_ahead_m,
              kClosed(0.2, 1.5));
  check_range(problems, "geometry.rear_contact_behind_m", p.rear_contact_behind_m,
              kClosed(0.2, 1.5));
  if (problems.empty() && (p.wheelbase_m() < 0.9 || p.wheelbase_m() > 2.0)) {
    std::ostringstream text;
    text << "wheelbase (front + rear) " << p.wheelbase_m()
         << " m is outside the plausible range [0.9, 2]";
    problems.push_back({"geometry.rear_contact_behind_m", text.str()});
  }
  check_tyre(problems, "tyres.front", p.front_tyre);
  check_tyre(problems, "tyres.rear", p.rear_tyre);
  check_range(problems, "resistance.drag_area_m2", p.resistance.drag_area_m2, kClosed(0.0, 1.5));
  check_range(problems, "resistance.air_density_kgpm3", p.resistance.air_density_kgpm3,
              kClosed(0.6, 1.5));
  check_range(problems, "resistance.rolling_resistance_coeff",
              p.resistance.rolling_resistance_coeff, kClosed(0.0, 0.05));
  if (problems.empty()) {
    // The tyre-width lean (docs/model.md section 7) and the overturning moment assume the crown
    // centre lies well below the combined CoG.
    const double cog_m = p.upright_cog_height_m();
    for (const auto& [key, tyre] :
         {std::pair{"tyres.front", p.front_tyre}, std::pair{"tyres.rear", p.rear_tyre}}) {
      if (tyre.crown_radius_m > 0.5 * cog_m) {
        problems.push_back(
            {std::string(key) + ".crown_radius_m", "must be below half the combined CoG height"});
      }
    }
  }
  return problems;
}

void require_valid(const VehicleParameters& parameters) {
  const auto problems = find_parameter_problems(parameters);
  if (!problems.empty()) {
    throw std::invalid_argument("vehicle '" + parameters.name + "': " + problems.front().key +
                                ": " + problems.front().reason);
  }
}

}  // namespace leanguard::model
