#include "harness/score/rides.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "components/risk/risk.hpp"
#include "components/road/road_yaml.hpp"
#include "components/vehicle/vehicle_parameters_yaml.hpp"

namespace leanguard::score {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kScanStep_m = 0.5;

std::uint64_t mix(std::uint64_t a, std::uint64_t b) {
  Random r(a ^ (b * 0x9E3779B97F4A7C15ull));
  return r.next();
}

std::string num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", v);
  return buffer;
}

// One road segment in the road YAML's signed-curvature form.
struct Piece {
  enum Kind { kLine, kArc, kClothoid } kind = kLine;
  double length_m = 0.0;
  double k0 = 0.0, k1 = 0.0;        // curvature at start and end (arc: both)
  double bank0 = 0.0, bank1 = 0.0;  // deg
};

// The feature of one road variant, between the approach and the exit straights.
struct Feature {
  std::vector<Piece> pieces;
  double length_m() const {
    double l = 0.0;
    for (const Piece& p : pieces) l += p.length_m;
    return l;
  }
  // A patch relative to the feature's start; mu_x = mu_y = patch_mu.
  bool has_patch = false;
  double patch_start_m = 0.0, patch_end_m = 0.0, patch_mu = 0.0;
  double mu = 0.8;
  std::string description;
};

Piece line(double length) {
  return {Piece::kLine, length, 0, 0, 0, 0};
}
Piece arc(double k, double length, double bank = 0.0) {
  return {Piece::kArc, length, k, k, bank, bank};
}
Piece clothoid(double k0, double k1, double length, double bank0 = 0.0, double bank1 = 0.0) {
  return {Piece::kClothoid, length, k0, k1, bank0, bank1};
}

double arc_length(double radius, double angle_deg, double max_length) {
  return std::min(radius * angle_deg * kDeg, max_length);
}

Feature draw_feature(const Family& f, Random& rng) {
  Feature out;
  const double radius = rng.log_in(f.radius_m);
  const double angle = rng.in(f.angle_deg);
  const double clothoid_length = rng.in(f.clothoid_length_m);
  const double sign = rng.uniform() < 0.5 ? 1.0 : -1.0;  // left or right
  out.mu = rng.in(f.mu);
  const double k = sign / radius;
  const double length = arc_length(radius, angle, f.max_arc_length_m);
  char text[160];
  std::snprintf(text, sizeof text, "%s R %.1f m, %.0f deg arc, clothoid %.0f m, mu %.2f",
                sign > 0 ? "left" : "right", radius, length / radius / kDeg, clothoid_length,
                out.mu);
  out.description = text;
  switch (f.type) {
    case FamilyType::kConstantBend:
      out.pieces = {arc(k, length)};
      std::snprintf(text, sizeof text, "%s R %.1f m, %.0f deg, step entry, mu %.2f",
                    sign > 0 ? "left" : "right", radius, length / radius / kDeg, out.mu);
      out.description = text;
      break;
    case FamilyType::kClothoidEntry:
    case FamilyType::kHairpin:
      out.pieces = {clothoid(0, k, clothoid_length), arc(k, length),
                    clothoid(k, 0, clothoid_length)};
      break;
    case FamilyType::kDecreasingRadius: {
      const double ratio = rng.in(f.entry_radius_ratio);
      const double k_wide = k / ratio;
      const double wide_length = arc_length(radius * ratio, 0.5 * angle, f.max_arc_length_m);
      out.pieces = {clothoid(0, k_wide, clothoid_length), arc(k_wide, wide_length),
                    clothoid(k_wide, k, clothoid_length), arc(k, length),
                    clothoid(k, 0, clothoid_length)};
      std::snprintf(text, sizeof text, "%s R %.1f m tightening to R %.1f m, mu %.2f",
                    sign > 0 ? "left" : "right", radius * ratio, radius, out.mu);
      out.description = text;
      break;
    }
    case FamilyType::kSBend:
      out.pieces = {clothoid(0, k, clothoid_length), arc(k, length),
                    clothoid(k, -k, 2.0 * clothoid_length), arc(-k, length),
                    clothoid(-k, 0, clothoid_length)};
      break;
    case FamilyType::kBankedBend:
    case FamilyType::kAdverseBankedBend: {
      // Bank < 0 lowers the left side, which helps a left bend (k > 0).
      const double magnitude = rng.in(f.bank_deg);
      const double favourable = f.type == FamilyType::kBankedBend;
      const double bank = (favourable ? -sign : sign) * magnitude;
      out.pieces = {clothoid(0, k, clothoid_length, 0, bank), arc(k, length, bank),
                    clothoid(k, 0, clothoid_length, bank, 0)};
      std::snprintf(text, sizeof text, "%s R %.1f m, %.0f deg arc, bank %.1f deg %s, mu %.2f",
                    sign > 0 ? "left" : "right", radius, length / radius / kDeg, magnitude,
                    favourable ? "into the turn" : "adverse", out.mu);
      out.description = text;
      break;
    }
    case FamilyType::kMappedWetPatch:
    case FamilyType::kUnmappedWetPatch: {
      out.pieces = {clothoid(0, k, clothoid_length), arc(k, length),
                    clothoid(k, 0, clothoid_length)};
      const double patch_length = std::min(rng.in(f.patch_length_m), 0.8 * length);
      const double at = rng.uniform() * (length - patch_length);
      out.has_patch = true;
      out.patch_start_m = clothoid_length + at;
      out.patch_end_m = out.patch_start_m + patch_length;
      out.patch_mu = std::min(rng.in(f.patch_mu), out.mu);
      std::snprintf(text, sizeof text, "%s R %.1f m, mu %.2f, %s patch mu %.2f over %.0f m",
                    sign > 0 ? "left" : "right", radius, out.mu,
                    f.type == FamilyType::kMappedWetPatch ? "mapped" : "unmapped", out.patch_mu,
                    patch_length);
      out.description = text;
      break;
    }
    case FamilyType::kCrest:
    case FamilyType::kGrade:
      break;
  }
  return out;
}

// The whole road: approach straight, the feature, exit straight; the patch mapped or not.
std::string road_yaml(const std::string& name, const Feature& feature, double approach_m,
                      double exit_m, double speed_limit_mps, bool map_patch) {
  std::ostringstream y;
  y << "# Generated by score (harness/score); replay with launch_scripts/run_batch.sh.\n";
  y << "name: " << name << "\n";
  y << "description: \"" << feature.description << "\"\n";
  y << "start: {x_m: 0.0, y_m: 0.0, heading_deg: 0.0}\n";
  y << "defaults: {width_m: 3.5, mu_x: " << num(feature.mu) << ", mu_y: " << num(feature.mu)
    << ", speed_limit_mps: " << num(speed_limit_mps) << "}\n";
  y << "segments:\n";
  std::vector<Piece> pieces = {line(approach_m)};
  pieces.insert(pieces.end(), feature.pieces.begin(), feature.pieces.end());
  pieces.push_back(line(exit_m));
  for (const Piece& p : pieces) {
    y << "  - {type: ";
    if (p.kind == Piece::kLine) {
      y << "line, length_m: " << num(p.length_m);
    } else if (p.kind == Piece::kArc) {
      y << "arc, curvature_1pm: " << num(p.k0) << ", length_m: " << num(p.length_m);
    } else {
      y << "clothoid, length_m: " << num(p.length_m) << ", curvature_start_1pm: " << num(p.k0)
        << ", curvature_end_1pm: " << num(p.k1);
    }
    if (p.bank0 != 0.0 || p.bank1 != 0.0) {
      if (p.bank0 == p.bank1) {
        y << ", bank_deg: " << num(p.bank0);
      } else {
        y << ", bank_start_deg: " << num(p.bank0) << ", bank_end_deg: " << num(p.bank1);
      }
    }
    y << "}\n";
  }
  if (feature.has_patch && map_patch) {
    y << "adhesion_patches:\n  - {s_start_m: " << num(approach_m + feature.patch_start_m)
      << ", s_end_m: " << num(approach_m + feature.patch_end_m)
      << ", mu_x: " << num(feature.patch_mu) << ", mu_y: " << num(feature.patch_mu) << "}\n";
  }
  return y.str();
}

road::Road parse(const std::string& yaml, const std::string& name) {
  try {
    return road::parse_road_yaml(yaml, name + "/road.yaml");
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("generated road does not load: ") + e.what());
  }
}

struct SafePoint {
  double s_m;
  double safe_mps;
};

// The steady safe speed at utilization `target` every 0.5 m over [s0, s1]; mu from the road, or
// overridden by the truth's patches.
std::vector<SafePoint> scan(const risk::RiskVehicle& vehicle, const road::Road& road, double s0,
                            double s1, const std::vector<AdhesionPatch>& truth,
                            double target = 1.0) {
  std::vector<SafePoint> out;
  double guess = 20.0;
  const auto steps = static_cast<long>(std::floor((s1 - s0) / kScanStep_m + 1e-9));
  for (long k = 0; k <= steps; ++k) {
    const double s = s0 + static_cast<double>(k) * kScanStep_m;
    const road::CurvePoint c = road.lane(s);
    const road::RoadSurface surface = road.surface(s);
    risk::HorizonPoint p{
        s, c.curvature_1pm, c.dcurvature_ds_1pm2, surface.bank_rad, surface.mu_x, surface.mu_y};
    for (const AdhesionPatch& patch : truth) {
      if (s >= patch.s_start_m && s < patch.s_end_m) {
        p.mu_x = patch.mu_x;
        p.mu_y = patch.mu_y;
      }
    }
    double v = risk::safe_speed_mps(vehicle, p, 0.0, target, guess);
    if (!std::isfinite(v)) v = risk::kMaxSafeSpeed_mps;
    guess = std::max(v, 1.0);
    out.push_back({s, v});
  }
  return out;
}

double min_safe(const std::vector<SafePoint>& points) {
  double m = std::numeric_limits<double>::infinity();
  for (const SafePoint& p : points) m = std::min(m, p.safe_mps);
  return m;
}

Hazard find_hazard(const std::vector<SafePoint>& points, double speed, double start_s,
                   const SavabilityLimits& limits) {
  Hazard h;
  h.envelope_at_start_mps = std::numeric_limits<double>::infinity();
  const double a = limits.deceleration_mps2;
  const double tr = limits.reaction_time_s;
  for (const SafePoint& p : points) {
    // u t_r + (u^2 - v^2) / (2 a) = d, solved for u >= 0.
    const double d = std::max(0.0, p.s_m - start_s);
    const double c = d + p.safe_mps * p.safe_mps / (2.0 * a);
    const double u = a * (-tr + std::sqrt(tr * tr + 2.0 * c / a));
    h.envelope_at_start_mps = std::min(h.envelope_at_start_mps, u);
    if (p.safe_mps >= speed) continue;
    if (!h.found) {
      h.found = true;
      h.start_s_m = p.s_m;
      h.min_safe_speed_mps = p.safe_mps;
    }
    h.end_s_m = p.s_m;
    h.min_safe_speed_mps = std::min(h.min_safe_speed_mps, p.safe_mps);
  }
  return h;
}

std::string ratio_tag(double ratio) {
  char b[16];
  std::snprintf(b, sizeof b, "%.2f", ratio);
  return b;
}

// The scenario's true_adhesion key (the plant's adhesion differs from the map's).
std::string true_adhesion_yaml(const std::vector<AdhesionPatch>& patches) {
  std::ostringstream y;
  y << "true_adhesion:\n  scale: 1.0\n  patches:\n";
  for (const AdhesionPatch& p : patches) {
    y << "    - {s_start_m: " << num(p.s_start_m) << ", s_end_m: " << num(p.s_end_m)
      << ", mu_x: " << num(p.mu_x) << ", mu_y: " << num(p.mu_y) << "}\n";
  }
  return y.str();
}

}  // namespace

std::uint64_t Random::next() {
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double Random::uniform() {
  return static_cast<double>(next() >> 11) * 0x1.0p-53;
}

double Random::in(const Range& r) {
  return r.min + (r.max - r.min) * uniform();
}

double Random::log_in(const Range& r) {
  if (r.min <= 0.0 || r.max <= r.min) return in(r);
  return r.min * std::exp(std::log(r.max / r.min) * uniform());
}

Generation generate_rides(const Suite& suite) {
  Generation g;
  struct LoadedVehicle {
    const NamedFile* file;
    std::unique_ptr<risk::RiskVehicle> risk;
  };
  std::vector<LoadedVehicle> vehicles;
  for (const NamedFile& v : suite.vehicles) {
    vehicles.push_back(
        {&v, std::make_unique<risk::RiskVehicle>(model::load_vehicle_parameters(v.file))});
  }
  std::vector<NamedFile> riders = suite.riders;
  for (NamedFile& r : riders) {
    if (!std::filesystem::exists(r.file)) {
      g.notes.push_back("rider " + r.name + ": " + r.file + " does not exist yet; using " +
                        r.fallback_file);
      r.file = r.fallback_file;
    }
  }
  const RideTiming& t = suite.timing;

  for (std::size_t fi = 0; fi < suite.families.size(); ++fi) {
    const Family& family = suite.families[fi];
    Generation::FamilyNote note{family.name, to_string(family.type), 0, 0, family.skip_reason};
    if (!family.skip_reason.empty()) {
      g.families.push_back(note);
      continue;
    }
    // Each family draws from its own stream: adding a family leaves the others' rides alone.
    Random rng(mix(suite.seed, fi + 1));
    for (int variant = 0; variant < family.roads; ++variant) {
      const Feature feature = draw_feature(family, rng);
      const double lead = 50.0;
      const double feature_length = feature.length_m();
      // Limiting speeds on the map, per vehicle: a probe road with a short lead.
      const std::string probe_name = family.name + "_" + std::to_string(variant);
      const bool unmapped = family.type == FamilyType::kUnmappedWetPatch;
      const road::Road probe =
          parse(road_yaml(probe_name, feature, lead, 50.0, 100.0, !unmapped), probe_name);
      std::vector<double> limit(vehicles.size());
      double slowest = std::numeric_limits<double>::infinity();
      for (std::size_t vi = 0; vi < vehicles.size(); ++vi) {
        limit[vi] = min_safe(scan(*vehicles[vi].risk, probe, lead, lead + feature_length, {}));
        slowest = std::min(slowest, limit[vi]);
      }
      // The posted limit: the slowest vehicle's limiting speed, rounded down to 10 km/h.
      const double limit_kph = std::clamp(std::floor(slowest * 3.6 / 10.0) * 10.0, 20.0, 130.0);
      const double speed_limit = limit_kph / 3.6;

      for (std::size_t vi = 0; vi < vehicles.size(); ++vi) {
        for (double ratio : suite.speed_ratios) {
          const double speed = ratio * limit[vi];
          if (speed * 3.6 > t.max_speed_kph || speed * 3.6 < t.min_speed_kph) {
            note.dropped_speed += static_cast<int>(riders.size());
            continue;
          }
          const double approach = std::max(t.min_approach_m, speed * t.approach_time_s);
          // Long enough to pass the feature at a braked speed, never longer than the cap.
          const double slow = std::max(0.6 * std::min(speed, limit[vi]), 3.0);
          const double duration =
              std::min(t.max_duration_s, approach / speed + feature_length / slow + t.exit_time_s);
          const double exit =
              std::max(speed * t.exit_time_s, speed * duration - approach - feature_length) + 20.0;
          const std::string road_name = family.name + "_" + std::to_string(variant) + "_" +
                                        vehicles[vi].file->name + "_" + ratio_tag(ratio);
          const std::string road_text =
              road_yaml(road_name, feature, approach, exit, speed_limit, !unmapped);
          const road::Road road = parse(road_text, road_name);
          std::vector<AdhesionPatch> truth;
          if (unmapped && feature.has_patch) {
            truth.push_back({approach + feature.patch_start_m, approach + feature.patch_end_m,
                             feature.patch_mu, feature.patch_mu});
          }
          const double f0 = approach;
          const double f1 = approach + feature_length;
          const auto map_points = scan(*vehicles[vi].risk, road, f0, f1, {});
          const Hazard map_hazard = find_hazard(map_points, speed, 0.0, suite.savability);
          const Hazard true_hazard =
              truth.empty() ? map_hazard
                            : find_hazard(scan(*vehicles[vi].risk, road, f0, f1, truth), speed, 0.0,
                                          suite.savability);
          // The slowest speed advice built on the map asks for over the true hazard: its safe
          // speed at the advice's utilization, and the ride's own speed where the map shows no
          // hazard.
          double map_advice = speed;
          if (true_hazard.found) {
            for (const SafePoint& p : scan(*vehicles[vi].risk, road, true_hazard.start_s_m,
                                           true_hazard.end_s_m, {},
                                           suite.savability.advice_utilization)) {
              map_advice = std::min(map_advice, p.safe_mps);
            }
          }
          for (const NamedFile& rider : riders) {
            RideSpec r;
            r.index = g.rides.size();
            r.family = family.name;
            r.family_type = family.type;
            r.road_variant = variant;
            r.vehicle = vehicles[vi].file->name;
            r.vehicle_file = vehicles[vi].file->file;
            r.rider = rider.name;
            r.rider_file = rider.file;
            r.speed_ratio = ratio;
            r.limit_speed_mps = limit[vi];
            r.speed_mps = speed;
            r.speed_limit_mps = speed_limit;
            r.feature_start_s_m = f0;
            r.feature_end_s_m = f1;
            r.duration_s = duration;
            r.map_hazard = map_hazard;
            r.true_hazard = true_hazard;
            r.map_advice_speed_mps = map_advice;
            r.true_patches = truth;
            r.id = road_name + "_" + rider.name;
            r.road_yaml = road_text;
            std::ostringstream s;
            s << "# Generated by score (harness/score): " << family.name << " road " << variant
              << ", " << r.vehicle << " at " << ratio_tag(ratio) << " x its limiting speed "
              << num(limit[vi]) << " m/s, rider " << rider.name << ".\n";
            s << "name: " << r.id << "\n";
            s << "description: \"" << feature.description << "\"\n";
            s << "vehicle: " << r.vehicle_file << "\n";
            s << "road: road.yaml\n";
            s << "rider: " << r.rider_file << "\n";
            s << "initial: {s_m: 0.0, speed_mps: " << num(speed) << "}\n";
            s << "speed_profile:\n  along: distance\n  points: [{s_m: 0.0, speed_mps: "
              << num(speed) << "}]\n";
            s << "duration_s: " << num(duration) << "\n";
            s << "output_rate_hz: " << num(t.output_rate_hz) << "\n";
            if (!truth.empty()) s << true_adhesion_yaml(truth);
            r.scenario_yaml = s.str();
            r.open_loop_key = road_name + "|" + rider.file;
            g.rides.push_back(std::move(r));
            ++note.rides;
          }
        }
      }
    }
    g.families.push_back(note);
  }
  return g;
}

}  // namespace leanguard::score
