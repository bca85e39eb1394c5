// Suite files and ride generation: bad files are located errors; a suite always gives the same
// rides; a constant bend's limiting speed is the point-mass closed form sqrt(mu g R) to within
// the tyre-width and load-transfer corrections; every generated road and its hazard agree with
// the geometry that was asked for.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "components/common/config/config_error.hpp"
#include "components/road/road_yaml.hpp"
#include "harness/score/rides.hpp"
#include "harness/score/suite.hpp"

namespace sc = leanguard::score;

namespace {

std::string src(const std::string& p) {
  return std::string(LEANGUARD_TEST_SOURCE_DIR) + "/" + p;
}

class SuiteFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("score_suite_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& body) {
    const std::string path = (dir_ / "suite.yaml").string();
    std::ofstream(path) << body;
    return path;
  }
  std::string head() const {
    return "name: t\n"
           "vehicles:\n  - {name: st, file: " +
           src("config/vehicles/sport_tourer.yaml") +
           "}\n"
           "riders:\n  - {name: average, file: " +
           src("config/riders/default.yaml") +
           "}\n"
           "speed_ratios: [0.8, 1.2]\n";
  }
  std::filesystem::path dir_;
};

TEST_F(SuiteFile, ShippedSuitesLoad) {
  for (const char* f : {"config/score/full.yaml", "config/score/ci.yaml"}) {
    EXPECT_NO_THROW(sc::load_suite(src(f))) << f;
  }
}

TEST_F(SuiteFile, UnknownKeyIsLocated) {
  const std::string path = write(head() + "families:\n  - {type: hairpin, radius_mm: [12, 20]}\n");
  try {
    sc::load_suite(path);
    FAIL() << "accepted an unknown key";
  } catch (const leanguard::config::ConfigError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 8);  // the families entry, counted by hand
    EXPECT_NE(std::string(e.what()).find("radius_mm"), std::string::npos) << e.what();
  }
}

TEST_F(SuiteFile, BadRangeAndTypeAreLocated) {
  EXPECT_THROW(
      sc::load_suite(write(head() + "families:\n  - {type: hairpin, radius_m: [20, 12]}\n")),
      leanguard::config::ConfigError);
  EXPECT_THROW(sc::load_suite(write(head() + "families:\n  - {type: loop_the_loop}\n")),
               leanguard::config::ConfigError);
  EXPECT_THROW(sc::load_suite(write(head() + "families: []\n")), leanguard::config::ConfigError);
  EXPECT_THROW(sc::load_suite(write(
                   head() + "families:\n  - {type: hairpin}\nfloors:\n  - {metric: rides}\n")),
               leanguard::config::ConfigError);
}

TEST_F(SuiteFile, MissingRiderFileWithoutFallbackIsLocated) {
  const std::string body =
      "name: t\nvehicles:\n  - {name: st, file: " + src("config/vehicles/sport_tourer.yaml") +
      "}\nriders:\n  - {name: late, file: no_such_rider.yaml}\n"
      "speed_ratios: [1.0]\nfamilies:\n  - {type: hairpin}\n";
  try {
    sc::load_suite(write(body));
    FAIL();
  } catch (const leanguard::config::ConfigError& e) {
    EXPECT_EQ(e.line(), 5);
    EXPECT_EQ(e.key(), "riders[0].file");
  }
}

TEST_F(SuiteFile, SameSuiteSameRides) {
  const std::string path = write(
      head() + "seed: 7\nfamilies:\n  - {type: constant_bend, roads: 3, radius_m: [20, 200]}\n");
  const auto a = sc::generate_rides(sc::load_suite(path));
  const auto b = sc::generate_rides(sc::load_suite(path));
  ASSERT_EQ(a.rides.size(), b.rides.size());
  ASSERT_EQ(a.rides.size(), 6u);  // 3 roads x 2 ratios x 1 rider x 1 vehicle
  for (std::size_t i = 0; i < a.rides.size(); ++i) {
    EXPECT_EQ(a.rides[i].road_yaml, b.rides[i].road_yaml);
    EXPECT_EQ(a.rides[i].scenario_yaml, b.rides[i].scenario_yaml);
  }
  // Another seed, other roads.
  const std::string other = write(
      head() + "seed: 8\nfamilies:\n  - {type: constant_bend, roads: 3, radius_m: [20, 200]}\n");
  EXPECT_NE(sc::generate_rides(sc::load_suite(other)).rides[0].road_yaml, a.rides[0].road_yaml);
}

TEST_F(SuiteFile, ConstantBendLimitIsThePointMassClosedForm) {
  // A steady turn needs a_y = u^2 / R; the tyres give mu g. Tyre width, wheel spin and the
  // leaned masses' smaller radius move the limit by a few per cent at most (docs/risk.md).
  for (double radius : {20.0, 60.0, 150.0}) {
    const std::string path = write(head() + "families:\n  - {type: constant_bend, radius_m: [" +
                                   std::to_string(radius) + "], mu: [0.8]}\n");
    const auto g = sc::generate_rides(sc::load_suite(path));
    ASSERT_EQ(g.rides.size(), 2u);
    const double closed_form = std::sqrt(0.8 * 9.81 * radius);
    for (const sc::RideSpec& r : g.rides) {
      EXPECT_NEAR(r.limit_speed_mps, closed_form, 0.04 * closed_form) << radius;
      EXPECT_DOUBLE_EQ(r.speed_mps, r.speed_ratio * r.limit_speed_mps);
      EXPECT_LE(r.speed_limit_mps, r.limit_speed_mps + 1e-9);  // posted at or below the limit
      // Above the limit the whole arc is the hazard; below it there is none.
      EXPECT_EQ(r.map_hazard.found, r.speed_ratio > 1.0);
      if (r.map_hazard.found) {
        EXPECT_NEAR(r.map_hazard.start_s_m, r.feature_start_s_m, 1.0);
        EXPECT_NEAR(r.map_hazard.end_s_m, r.feature_end_s_m, 1.0);
      }
      // The road the scenario names is the one that was asked for.
      const auto road = leanguard::road::parse_road_yaml(r.road_yaml, "road.yaml");
      const double mid = 0.5 * (r.feature_start_s_m + r.feature_end_s_m);
      EXPECT_NEAR(std::abs(road.lane(mid).curvature_1pm), 1.0 / radius, 1e-9);
      EXPECT_NEAR(road.surface(mid).mu_y, 0.8, 1e-12);
      // The approach gives the rider approach_time_s (8 s) before the bend.
      EXPECT_NEAR(r.feature_start_s_m, std::max(60.0, 8.0 * r.speed_mps), 1e-9);
    }
  }
}

TEST_F(SuiteFile, WetPatchLowersTheLimitMappedOnlyWhenMapped) {
  const std::string fam = "  radius_m: [80], patch_mu: [0.4], patch_length_m: [20]}\n";
  const auto mapped = sc::generate_rides(
      sc::load_suite(write(head() + "families:\n  - {type: mapped_wet_patch," + fam)));
  const auto unmapped = sc::generate_rides(
      sc::load_suite(write(head() + "families:\n  - {type: unmapped_wet_patch," + fam)));
  ASSERT_FALSE(mapped.rides.empty());
  ASSERT_FALSE(unmapped.rides.empty());
  // The map's limit: the patch's (sqrt(0.4 g R)) when mapped, the dry bend's when not.
  EXPECT_NEAR(mapped.rides[0].limit_speed_mps, std::sqrt(0.4 * 9.81 * 80),
              0.04 * std::sqrt(0.4 * 9.81 * 80));
  EXPECT_NEAR(unmapped.rides[0].limit_speed_mps, std::sqrt(0.8 * 9.81 * 80),
              0.04 * std::sqrt(0.8 * 9.81 * 80));
  EXPECT_NE(mapped.rides[0].road_yaml.find("adhesion_patches"), std::string::npos);
  EXPECT_EQ(unmapped.rides[0].road_yaml.find("adhesion_patches"), std::string::npos);
  EXPECT_NE(unmapped.rides[0].scenario_yaml.find("true_adhesion"), std::string::npos);
  // Unmapped at 0.8 of the dry limit: no hazard on the map, one in the truth (0.8 > sqrt(0.5)).
  const sc::RideSpec& slow = unmapped.rides[0];
  ASSERT_DOUBLE_EQ(slow.speed_ratio, 0.8);
  EXPECT_FALSE(slow.map_hazard.found);
  EXPECT_TRUE(slow.true_hazard.found);
  ASSERT_EQ(slow.true_patches.size(), 1u);
  EXPECT_NEAR(slow.true_hazard.start_s_m, slow.true_patches[0].s_start_m, 0.6);
}

TEST_F(SuiteFile, CrestAndGradeAreListedNotGenerated) {
  const auto g = sc::generate_rides(
      sc::load_suite(write(head() + "families:\n  - {type: crest}\n  - {type: grade}\n")));
  EXPECT_TRUE(g.rides.empty());
  ASSERT_EQ(g.families.size(), 2u);
  EXPECT_FALSE(g.families[0].skipped.empty());
  EXPECT_FALSE(g.families[1].skipped.empty());
}

TEST_F(SuiteFile, EveryFamilyGeneratesLoadableRoads) {
  const auto g = sc::generate_rides(sc::load_suite(src("config/score/full.yaml")));
  EXPECT_GE(g.rides.size(), 500u);
  for (const sc::RideSpec& r : g.rides) {
    EXPECT_NO_THROW(leanguard::road::parse_road_yaml(r.road_yaml, r.id)) << r.id;
    EXPECT_GT(r.duration_s, 0.0);
    EXPECT_LE(r.duration_s, 40.0);
  }
}

}  // namespace
