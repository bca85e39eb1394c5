#pragma once
// The vehicle-rider parameters of the DIP model (docs/model.md sections 2, 4 and 10) as a plain
// value type. Field names carry their units; every field is required in YAML except the optional
// products of inertia. The rules a parameter set must obey live in one place
// (find_parameter_problems) so that YAML loading and programmatic construction agree.

#include <string>
#include <vector>

namespace leanguard::model {

// Inertia about a body's centre of gravity in its own (rolled) axes. xz is the product of inertia
// integral(x z dm), so the tensor is [[xx, 0, -xz], [0, yy, 0], [-xz, 0, zz]].
struct InertiaTensor {
  double xx_kgm2 = 0.0;
  double yy_kgm2 = 0.0;
  double zz_kgm2 = 0.0;
  double xz_kgm2 = 0.0;
};

// Main body: frame, both wheels, rider's lower body. CoG above O at height cog_height_m.
struct MainBodyParameters {
  double mass_kg = 0.0;
  double cog_height_m = 0.0;
  InertiaTensor inertia;
};

// Rider's upper body, hinged at the lean joint on the symmetry plane.
struct ChestParameters {
  double mass_kg = 0.0;
  double joint_height_m = 0.0;     // hc: lean joint above the ground when upright
  double cog_above_joint_m = 0.0;  // lc
  InertiaTensor inertia;
};

struct TyreParameters {
  double cornering_stiffness_per_rad = 0.0;  // k_alpha: Fy / Fz per rad of slip angle
  double camber_stiffness_per_rad = 0.0;     // k_gamma: Fy / Fz per rad of camber
  double relaxation_length_m = 0.0;          // sigma
  double crown_radius_m = 0.0;               // t: tyre cross-section radius
  double pneumatic_trail_m = 0.0;            // tp
  double spin_inertia_kgm2 = 0.0;            // i_w: wheel polar inertia about its axle
  double rolling_radius_m = 0.0;             // R_w
};

struct ResistanceParameters {
  double drag_area_m2 = 0.0;              // Cd * A
  double air_density_kgpm3 = 1.2;         // rho
  double rolling_resistance_coeff = 0.0;  // Froll / total normal load
};

struct VehicleParameters {
  std::string name;
  MainBodyParameters main_body;
  ChestParameters chest;
  double front_contact_ahead_m = 0.0;  // Lf: O to front contact
  double rear_contact_behind_m = 0.0;  // Lr: O to rear contact
  TyreParameters front_tyre;
  TyreParameters rear_tyre;
  ResistanceParameters resistance;

  double total_mass_kg() const { return main_body.mass_kg + chest.mass_kg; }
  double wheelbase_m() const { return front_contact_ahead_m + rear_contact_behind_m; }
  // Height of the combined CoG above the ground when upright with the chest straight.
  double upright_cog_height_m() const;
};

// One violated rule. key is the YAML key path ("main_body.inertia.xz_kgm2"), so that the YAML
// loader can point at the offending line.
struct ParameterProblem {
  std::string key;
  std::string reason;
};

// Every rule: finite values, positive masses and lengths, positive-definite and physically
// realizable inertias, plausible ranges for a powered two-wheeler with rider. Empty when valid.
std::vector<ParameterProblem> find_parameter_problems(const VehicleParameters& parameters);

// Throws std::invalid_argument naming the first problem (for parameters built in code).
void require_valid(const VehicleParameters& parameters);

}  // namespace leanguard::model
