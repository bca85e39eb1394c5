// Vehicle files: the shipped ones load and obey their stated simplifications; every file of the
// malformed corpus (tests/data/bad_vehicles) fails with file, line and key named. The expected
// lines were counted from the corpus files, not taken from the loader.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iterator>
#include <string>

#include "components/common/config/config_error.hpp"
#include "components/vehicle/vehicle_parameters_yaml.hpp"

using leanguard::config::ConfigError;
using leanguard::model::find_parameter_problems;
using leanguard::model::load_vehicle_parameters;
using leanguard::model::VehicleParameters;

namespace {

std::string source(const std::string& relative) {
  return std::string(LEANGUARD_TEST_SOURCE_DIR) + "/" + relative;
}

}  // namespace

TEST(VehicleFiles, SportTourerMatchesModelSection10) {
  const VehicleParameters p = load_vehicle_parameters(source("config/vehicles/sport_tourer.yaml"));
  EXPECT_EQ(p.name, "sport_tourer");
  EXPECT_DOUBLE_EQ(p.main_body.mass_kg, 225.5);
  EXPECT_DOUBLE_EQ(p.main_body.cog_height_m, 0.563);
  EXPECT_DOUBLE_EQ(p.chest.mass_kg, 44.5);
  EXPECT_DOUBLE_EQ(p.chest.joint_height_m, 0.78);
  EXPECT_DOUBLE_EQ(p.chest.cog_above_joint_m, 0.25);
  EXPECT_DOUBLE_EQ(p.front_contact_ahead_m, 0.760);
  EXPECT_DOUBLE_EQ(p.rear_contact_behind_m, 0.688);
  EXPECT_DOUBLE_EQ(p.main_body.inertia.xx_kgm2, 26.0);
  EXPECT_DOUBLE_EQ(p.main_body.inertia.yy_kgm2, 84.0);
  EXPECT_DOUBLE_EQ(p.main_body.inertia.zz_kgm2, 57.9);
  EXPECT_DOUBLE_EQ(p.chest.inertia.xx_kgm2, 1.3);
  EXPECT_DOUBLE_EQ(p.chest.inertia.yy_kgm2, 2.1);
  EXPECT_DOUBLE_EQ(p.chest.inertia.zz_kgm2, 1.4);
  EXPECT_DOUBLE_EQ(p.front_tyre.cornering_stiffness_per_rad, 16.0);
  EXPECT_DOUBLE_EQ(p.rear_tyre.cornering_stiffness_per_rad, 14.5);
  EXPECT_DOUBLE_EQ(p.front_tyre.camber_stiffness_per_rad, 0.85);
  EXPECT_DOUBLE_EQ(p.rear_tyre.camber_stiffness_per_rad, 0.95);
  EXPECT_DOUBLE_EQ(p.front_tyre.relaxation_length_m, 0.25);
  EXPECT_DOUBLE_EQ(p.front_tyre.crown_radius_m, 0.064);
  EXPECT_DOUBLE_EQ(p.rear_tyre.crown_radius_m, 0.078);
  EXPECT_DOUBLE_EQ(p.front_tyre.pneumatic_trail_m, 0.03);
  EXPECT_DOUBLE_EQ(p.front_tyre.spin_inertia_kgm2, 0.6);
  EXPECT_DOUBLE_EQ(p.rear_tyre.spin_inertia_kgm2, 0.8);
  EXPECT_DOUBLE_EQ(p.front_tyre.rolling_radius_m, 0.294);
  EXPECT_DOUBLE_EQ(p.rear_tyre.rolling_radius_m, 0.299);
  EXPECT_NEAR(p.total_mass_kg(), 270.0, 1e-12);
}

TEST(VehicleFiles, PaperIsSportTourerWithoutTyreWidthAndSpin) {
  const VehicleParameters sport =
      load_vehicle_parameters(source("config/vehicles/sport_tourer.yaml"));
  const VehicleParameters paper = load_vehicle_parameters(source("config/vehicles/paper.yaml"));
  EXPECT_EQ(paper.front_tyre.crown_radius_m, 0.0);
  EXPECT_EQ(paper.rear_tyre.crown_radius_m, 0.0);
  EXPECT_EQ(paper.front_tyre.spin_inertia_kgm2, 0.0);
  EXPECT_EQ(paper.rear_tyre.spin_inertia_kgm2, 0.0);
  VehicleParameters expected = sport;
  expected.name = "paper";
  expected.front_tyre.crown_radius_m = expected.rear_tyre.crown_radius_m = 0.0;
  expected.front_tyre.spin_inertia_kgm2 = expected.rear_tyre.spin_inertia_kgm2 = 0.0;
  EXPECT_EQ(paper.main_body.mass_kg, expected.main_body.mass_kg);
  EXPECT_EQ(paper.chest.inertia.zz_kgm2, expected.chest.inertia.zz_kgm2);
  EXPECT_EQ(paper.front_tyre.cornering_stiffness_per_rad,
            expected.front_tyre.cornering_stiffness_per_rad);
  EXPECT_EQ(paper.rear_tyre.rolling_radius_m, expected.rear_tyre.rolling_radius_m);
  EXPECT_EQ(paper.resistance.drag_area_m2, expected.resistance.drag_area_m2);
}

TEST(VehicleFiles, ScooterIsAPlausibleSmallScooter) {
  const VehicleParameters p = load_vehicle_parameters(source("config/vehicles/scooter.yaml"));
  EXPECT_TRUE(find_parameter_problems(p).empty());
  EXPECT_GT(p.total_mass_kg(), 180.0);  // 125-300 cc scooter (130-180 kg) plus a 75 kg rider
  EXPECT_LT(p.total_mass_kg(), 260.0);
  EXPECT_GT(p.wheelbase_m(), 1.25);
  EXPECT_LT(p.wheelbase_m(), 1.6);
  // Scooters carry most of the load on the rear wheel: O (under the CoG) nearer the rear.
  EXPECT_LT(p.rear_contact_behind_m, p.front_contact_ahead_m);
}

struct BadCase {
  const char* file;
  int line;
  const char* key;
  const char* reason = nullptr;  // when set, the reason must be exactly this
};

class BadVehicleFile : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadVehicleFile, FailsWithFileLineAndKey) {
  const BadCase& bad = GetParam();
  const std::string path = source(std::string("tests/data/bad_vehicles/") + bad.file + ".yaml");
  try {
    load_vehicle_parameters(path);
    FAIL() << path << " was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), bad.line) << e.what();
    EXPECT_GT(e.column(), 0) << e.what();
    EXPECT_EQ(e.key(), bad.key) << e.what();
    const std::string prefix = path + ":" + std::to_string(bad.line) + ":";
    EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find(bad.key), std::string::npos) << e.what();
    if (bad.reason) {
      EXPECT_EQ(e.reason(), bad.reason) << e.what();
    }
  }
}

// Lines: the line of the offending value; a missing key is reported at its mapping (first key
// of main_body), a rule on a whole tensor at the tensor's mapping.
const BadCase kBadCases[] = {
    BadCase{"missing_mass", 8, "main_body.mass_kg"},
    BadCase{"unknown_key", 26, "geometry.wheel_base_m"},
    BadCase{"wrong_type", 16, "chest.mass_kg"},
    BadCase{"negative_mass", 8, "main_body.mass_kg"},
    BadCase{"nan_stiffness", 28, "tyres.front.cornering_stiffness_per_rad"},
    BadCase{"infinite_drag", 46, "resistance.drag_area_m2"},
    BadCase{"non_pd_inertia", 14, "main_body.inertia.xz_kgm2"},
    BadCase{"negative_inertia", 22, "chest.inertia.zz_kgm2"},
    BadCase{"out_of_range_cm", 18, "chest.cog_above_joint_m"},
    BadCase{"out_of_range_mm", 24, "geometry.front_contact_ahead_m"},
    BadCase{"triangle_inequality", 20, "chest.inertia"},
    BadCase{"wheelbase", 25, "geometry.rear_contact_behind_m"},
    BadCase{"crown_radius", 39, "tyres.rear.crown_radius_m"},
    BadCase{"list_instead_of_map", 27, "tyres.front"},
    BadCase{"name_not_string", 6, "name"},
    BadCase{"duplicate_key", 26, "tyres.front.cornering_stiffness_per_rad",
            "duplicate key (first given at line 25)"},
    BadCase{"duplicate_top_key", 44, "name", "duplicate key (first given at line 3)"}};

INSTANTIATE_TEST_SUITE_P(Corpus, BadVehicleFile, ::testing::ValuesIn(kBadCases),
                         [](const ::testing::TestParamInfo<BadCase>& param_info) {
                           return std::string(param_info.param.file);
                         });

// A file added to the corpus without its expected line and key would be checked only loosely
// (batch_e2e: exit 2 and some line): every one must be in the table above.
TEST(VehicleFiles, EveryBadFileHasItsExpectedLocation) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(source("tests/data/bad_vehicles"))) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    const std::string stem = entry.path().stem().string();
    const bool listed = std::any_of(std::begin(kBadCases), std::end(kBadCases),
                                    [&](const BadCase& bad) { return stem == bad.file; });
    EXPECT_TRUE(listed) << entry.path() << " is not in kBadCases";
  }
  EXPECT_EQ(files, static_cast<int>(std::size(kBadCases)));
}

TEST(VehicleFiles, MissingFileIsAConfigError) {
  EXPECT_THROW(load_vehicle_parameters("/nonexistent/vehicle.yaml"), ConfigError);
}
