// The field tables (components/fields) against an independent source, the IDL files themselves:
//   - every table lists exactly the fields its IDL type declares, in IDL order, under the
//     flattened names the recorder writes (a struct member's fields prefixed with the member's
//     name, "_stamp" dropped: header.source_stamp.sim_time_s is source_sim_time_s);
//   - wire -> core -> wire and core -> wire -> core keep every bit of random values;
//   - validation rejects a NaN in each field the core reads, each in turn, and names it;
//   - the CSV the recorder writes has the IDL's names as its header and reads back bit for bit.
#include <gtest/gtest.h>

#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "components/fields/field_table.hpp"
#include "components/wire/csv_reader.hpp"
#include "components/wire/csv_writer.hpp"
#include "components/wire/plant_trace.hpp"
#include "components/wire/wire_fields.hpp"

namespace leanguard {
namespace {

// ---- The IDL, read as text ----

struct IdlMember {
  std::string type;  // the declared type, e.g. "double", "Stamp", "sequence<HorizonSample, N>"
  std::string name;
};

using IdlStructs = std::map<std::string, std::vector<IdlMember>>;

// Every struct of every idl/*.idl file: its members in declaration order.
const IdlStructs& idl_structs() {
  static const IdlStructs structs = [] {
    IdlStructs out;
    const std::filesystem::path dir = std::string(LEANGUARD_TEST_SOURCE_DIR) + "/idl";
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      if (entry.path().extension() != ".idl") continue;
      std::ifstream in(entry.path());
      std::string text, line;
      while (std::getline(in, line)) text += line.substr(0, line.find("//")) + "\n";
      const std::regex struct_re(R"(struct\s+(\w+)\s*\{([^}]*)\})");
      for (std::sregex_iterator it(text.begin(), text.end(), struct_re), end; it != end; ++it) {
        std::vector<IdlMember>& members = out[(*it)[1]];
        std::stringstream body((*it)[2].str());
        std::string declaration;
        while (std::getline(body, declaration, ';')) {
          declaration = std::regex_replace(declaration, std::regex(R"(@key|\s+)"), " ");
          const std::smatch m = [&] {
            std::smatch r;
            std::regex_match(declaration, r, std::regex(R"(\s*(.*\S)\s+(\w+)\s*)"));
            return r;
          }();
          if (!m.empty()) members.push_back({m[1], m[2]});
        }
      }
    }
    return out;
  }();
  return structs;
}

// The recorder's flat members of a struct, with their IDL types: a member of struct type
// contributes its own members, prefixed with the member's name ("header" and a "_stamp" suffix
// dropped). A sequence stays one member (its elements have a table of their own).
std::vector<IdlMember> flat_members(const std::string& type, const std::string& prefix = "") {
  std::vector<IdlMember> out;
  for (const IdlMember& m : idl_structs().at(type)) {
    if (idl_structs().count(m.type)) {
      std::string p =
          m.name == "header" ? "" : std::regex_replace(m.name, std::regex("_stamp$"), "");
      if (!prefix.empty()) p = p.empty() ? prefix : prefix + "_" + p;
      for (const IdlMember& n : flat_members(m.type, p)) out.push_back(n);
    } else {
      out.push_back({m.type, prefix.empty() ? m.name : prefix + "_" + m.name});
    }
  }
  return out;
}

std::vector<std::string> flat_names(const std::string& type) {
  std::vector<std::string> out;
  for (const IdlMember& m : flat_members(type)) out.push_back(m.name);
  return out;
}

// The flat names of the struct's members the IDL declares as double.
std::set<std::string> double_names(const std::string& type) {
  std::set<std::string> out;
  for (const IdlMember& m : flat_members(type)) {
    if (m.type == "double") out.insert(m.name);
  }
  return out;
}

// A table's names: its flat rows' columns, a sequence by its own name.
template <class Table>
std::vector<std::string> table_names(const Table& table) {
  std::vector<std::string> out;
  fields::for_each_field(table, [&](const auto& row) { out.push_back(wire::column_name(row)); });
  return out;
}

template <class Row>
constexpr bool is_sequence_row() {
  return std::remove_cvref_t<Row>::is_sequence;
}

TEST(FieldTables, ParsedTheIdl) {
  // The parse itself, on facts stated in docs/architecture.md: eight wire types plus the shared
  // and nested structs.
  for (const char* type : {"VehicleState", "RoadPosition", "RoadHorizon", "RiskAssessment",
                           "RiderWarning", "PlantTruth", "RiderCommand", "ComponentHealth", "Stamp",
                           "SampleHeader", "HorizonSample", "TyreTruth"}) {
    ASSERT_TRUE(idl_structs().count(type)) << type;
  }
  EXPECT_EQ(idl_structs().at("Stamp").size(), 3u);
  EXPECT_EQ(idl_structs().at("SampleHeader").size(), 4u);
  EXPECT_EQ(flat_names("SampleHeader").front(), "source_seq");
  // VehicleState by hand from its IDL file: the key, the header's 8 cells, 13 quantities.
  EXPECT_EQ(flat_names("VehicleState").size(), 22u);
  EXPECT_EQ(flat_names("VehicleState")[2], "source_incarnation");
  EXPECT_EQ(flat_names("VehicleState")[3], "source_sim_time_s");
  EXPECT_EQ(flat_names("PlantTruth")[9], "front_vertical_load_n");
}

TEST(FieldTables, CoverEveryIdlFieldInOrder) {
  const auto names = [](const auto& m) { return table_names(wire::fields_of(m)); };
  EXPECT_EQ(names(msg::VehicleState{}), flat_names("VehicleState"));
  EXPECT_EQ(names(msg::RoadPosition{}), flat_names("RoadPosition"));
  EXPECT_EQ(names(msg::RoadHorizon{}), flat_names("RoadHorizon"));
  EXPECT_EQ(names(msg::HorizonSample{}), flat_names("HorizonSample"));
  EXPECT_EQ(names(msg::RiskAssessment{}), flat_names("RiskAssessment"));
  EXPECT_EQ(names(msg::RiderWarning{}), flat_names("RiderWarning"));
  EXPECT_EQ(names(msg::PlantTruth{}), flat_names("PlantTruth"));
  EXPECT_EQ(names(msg::RiderCommand{}), flat_names("RiderCommand"));
  EXPECT_EQ(names(msg::ComponentHealth{}), flat_names("ComponentHealth"));
}

// ---- Random samples ----

// How many enumerators an IDL enum has: wire::to_string names the first one past them UNKNOWN.
template <class E>
std::uint64_t enumerators() {
  std::uint64_t n = 0;
  while (wire::to_string(static_cast<E>(n)) != "UNKNOWN") ++n;
  return n;
}

class Random {
 public:
  explicit Random(std::uint64_t seed) : rng_(seed) {}

  // Any finite double: every exponent, both signs, subnormals and -0.
  double any_double() {
    for (;;) {
      const double v = std::bit_cast<double>(rng_());
      if (std::isfinite(v)) return v;
    }
  }

  // Fills every field of a generated sample through its table (enums among their IDL values,
  // sequences with a few elements).
  template <class Table, class Message>
  void fill(const Table& table, Message& m) {
    fields::for_each_field(table, [&](const auto& row) {
      if constexpr (is_sequence_row<decltype(row)>()) {
        auto& items = row.wire(m);
        items.resize(1 + rng_() % 5);
        for (auto& item : items) fill(row.element, item);
      } else {
        auto& value = row.wire(m);
        using T = std::remove_cvref_t<decltype(value)>;
        if constexpr (std::is_same_v<T, bool>) {
          value = (rng_() & 1) != 0;
        } else if constexpr (std::is_enum_v<T>) {
          value = static_cast<T>(rng_() % enumerators<T>());
        } else if constexpr (std::is_floating_point_v<T>) {
          value = any_double();
        } else if constexpr (std::is_integral_v<T>) {
          value = static_cast<T>(rng_());
        }
      }
    });
  }

 private:
  std::mt19937_64 rng_;
};

// Whether the row's value travels wire -> core (the others are the writer's or the publisher's).
template <class Row>
bool read_into_core(const Row& row) {
  return std::remove_cvref_t<Row>::in_core && row.read_back;
}

template <class Core, class Message>
void expect_round_trips(std::uint64_t seed) {
  Random random(seed);
  const auto& table = wire::fields_of(Message{});
  for (int trial = 0; trial < 200; ++trial) {
    Message in;
    random.fill(table, in);
    // wire -> core -> wire: what the core reads comes back to the bit; the publish stamp's
    // simulation time is the source's by convention.
    const Core core = wire::from_message<Core>(in);
    Message out;
    wire::to_message(core, out);
    std::set<std::string_view> not_read;
    fields::for_each_field(table, [&](const auto& row) {
      if (!read_into_core(row)) not_read.insert(row.name);
    });
    const char* differs = fields::first_wire_difference(
        table, in, out, [&](std::string_view name) { return not_read.count(name) > 0; });
    ASSERT_EQ(differs, nullptr) << differs << " (trial " << trial << ")";
    EXPECT_TRUE(fields::same_bits(out.header().publish_stamp().sim_time_s(),
                                  in.header().source_stamp().sim_time_s()));
    // core -> wire -> core.
    Message again;
    wire::to_message(core, again);
    const Core back = wire::from_message<Core>(again);
    const char* core_differs = fields::first_difference(table, core, back);
    ASSERT_EQ(core_differs, nullptr) << core_differs;
  }
}

TEST(FieldTables, WireToCoreToWireKeepsEveryBit) {
  expect_round_trips<fields::VehicleState, msg::VehicleState>(1);
  expect_round_trips<fields::RoadPosition, msg::RoadPosition>(2);
  expect_round_trips<fields::RoadHorizon, msg::RoadHorizon>(3);
  expect_round_trips<fields::RiskAssessment, msg::RiskAssessment>(4);
  expect_round_trips<fields::RiderWarning, msg::RiderWarning>(5);
  expect_round_trips<fields::RiderCommand, msg::RiderCommand>(6);
}

TEST(FieldTables, EveryCoreReadFieldIsCarriedByExactlyOneRow) {
  // Distinct values in every field of the wire sample, converted: each core value equals the
  // one wire field its row names, so no two rows share a core member (the round trip would
  // lose one) and no row reads another's field.
  Random random(7);
  msg::RiskAssessment in;
  random.fill(fields::kRiskAssessmentFields, in);
  const auto core = wire::from_message<fields::RiskAssessment>(in);
  int compared = 0;
  fields::for_each_field(fields::kRiskAssessmentFields, [&](const auto& row) {
    if constexpr (std::remove_cvref_t<decltype(row)>::in_core) {
      if (!row.read_back) return;
      const auto wire_value = row.wire(in);
      const auto core_value = row.core.of(core);
      if constexpr (std::is_floating_point_v<decltype(wire_value)>) {
        EXPECT_TRUE(fields::same_bits(wire_value, core_value)) << row.name;
      } else {
        EXPECT_EQ(static_cast<std::int64_t>(wire_value), static_cast<std::int64_t>(core_value))
            << row.name;
      }
      ++compared;
    }
  });
  EXPECT_EQ(compared, static_cast<int>(flat_names("RiskAssessment").size()) - 3)
      << "every field but the publish stamp's three";
}

// ---- Validation ----

// Sets each double the core reads to NaN in turn, on an otherwise valid sample: each must be
// rejected as non-finite, naming that field. Returns the names rejected (each once).
template <class Table, class Core>
std::map<std::string, int> nan_rejections(const Table& table, const Core& valid) {
  std::map<std::string, int> rejected;
  EXPECT_FALSE(fields::find_invalid(table, valid)) << fields::find_invalid(table, valid).field;
  fields::for_each_field(table, [&](const auto& row) {
    if constexpr (std::remove_cvref_t<decltype(row)>::in_core &&
                  !is_sequence_row<decltype(row)>()) {
      using T = std::remove_cvref_t<decltype(row.core.of(valid))>;
      if constexpr (std::is_floating_point_v<T>) {
        if (!row.read_back) return;
        Core bad = valid;
        row.core.of(bad) = std::numeric_limits<double>::quiet_NaN();
        const fields::Invalid invalid = fields::find_invalid(table, bad);
        ASSERT_TRUE(invalid) << row.name << " = NaN was accepted";
        EXPECT_EQ(invalid.problem, fields::Problem::kNonFinite) << row.name;
        EXPECT_STREQ(invalid.field, std::string(row.name).c_str());
        ++rejected[std::string(row.name)];
      }
    }
  });
  return rejected;
}

// Every double of the IDL type but the publish stamp's simulation time (the source's, never read
// from a sample), each rejected once.
std::map<std::string, int> every_double_once(const std::string& type) {
  std::map<std::string, int> out;
  for (const std::string& n : double_names(type)) {
    if (n != "publish_sim_time_s") out[n] = 1;
  }
  return out;
}

TEST(FieldTables, ValidationRejectsANanInEachFieldInTurn) {
  EXPECT_EQ(nan_rejections(fields::kVehicleStateFields, fields::VehicleState{}),
            every_double_once("VehicleState"));
  EXPECT_EQ(nan_rejections(fields::kRoadPositionFields, fields::RoadPosition{}),
            every_double_once("RoadPosition"));
  fields::RoadHorizon horizon;
  horizon.horizon_seq = 1;
  EXPECT_EQ(nan_rejections(fields::kRoadHorizonFields, horizon), every_double_once("RoadHorizon"));
  EXPECT_EQ(nan_rejections(fields::kHorizonSampleFields, fields::HorizonSample{}),
            every_double_once("HorizonSample"));
  EXPECT_EQ(nan_rejections(fields::kRiskAssessmentFields, fields::RiskAssessment{}),
            every_double_once("RiskAssessment"));
  EXPECT_EQ(nan_rejections(fields::kRiderWarningFields, fields::RiderWarning{}),
            every_double_once("RiderWarning"));
  fields::RiderCommand command;
  command.valid_for_s = 1.0;
  EXPECT_EQ(nan_rejections(fields::kRiderCommandFields, command),
            every_double_once("RiderCommand"));
}

TEST(FieldTables, AHorizonSampleWithANanRejectsItsHorizon) {
  fields::RoadHorizon h;
  h.horizon_seq = 1;
  h.samples.resize(10);
  ASSERT_FALSE(fields::find_invalid(fields::kRoadHorizonFields, h));
  h.samples[7].mu_y_map = std::numeric_limits<double>::quiet_NaN();
  const fields::Invalid invalid = fields::find_invalid(fields::kRoadHorizonFields, h);
  ASSERT_TRUE(invalid);
  EXPECT_STREQ(invalid.field, "mu_y_map");
  EXPECT_EQ(invalid.problem, fields::Problem::kNonFinite);
  h.samples[7].mu_y_map = 0.5;
  h.samples.resize(fields::kLimits.max_horizon_samples + 1);
  EXPECT_STREQ(fields::find_invalid(fields::kRoadHorizonFields, h).field, "samples");
}

TEST(FieldTables, OnlyTheDocumentedUnboundedAnswersMayBeInfinite) {
  // docs/risk_estimator.md: exceed_time_s, safe_speed_mps and required_decel_mps2 may be +inf
  // from a producer that does not cap them; nothing may be -inf.
  const std::set<std::string> unbounded = {"exceed_time_s", "safe_speed_mps",
                                           "required_decel_mps2"};
  fields::RiskAssessment probe;
  fields::for_each_field(fields::kRiskAssessmentFields, [&](const auto& row) {
    if constexpr (std::remove_cvref_t<decltype(row)>::in_core) {
      using T = std::remove_cvref_t<decltype(row.core.of(probe))>;
      if constexpr (std::is_floating_point_v<T>) {
        if (!row.read_back) return;
        fields::RiskAssessment a;
        row.core.of(a) = std::numeric_limits<double>::infinity();
        const bool accepted = !fields::find_invalid(fields::kRiskAssessmentFields, a);
        EXPECT_EQ(accepted, unbounded.count(std::string(row.name)) > 0) << row.name;
        row.core.of(a) = -std::numeric_limits<double>::infinity();
        EXPECT_TRUE(fields::find_invalid(fields::kRiskAssessmentFields, a)) << row.name;
      }
    }
  });
}

TEST(FieldTables, EnumsOutsideTheIdlAreRejected) {
  fields::RiskAssessment a;
  a.horizon_status = static_cast<fields::HorizonStatus>(4);
  EXPECT_STREQ(fields::find_invalid(fields::kRiskAssessmentFields, a).field, "horizon_status");
  fields::RiderWarning w;
  w.level = static_cast<fields::WarningLevel>(5);
  EXPECT_STREQ(fields::find_invalid(fields::kRiderWarningFields, w).field, "level");
}

// ---- CSV ----

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("leanguard_fields_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

template <class Message>
void expect_csv_round_trip(const std::string& type, std::uint64_t seed) {
  Random random(seed);
  std::vector<Message> samples(50);
  for (auto& m : samples) random.fill(wire::fields_of(m), m);
  const std::string path = temp_path(type + ".csv");
  {
    wire::CsvWriter csv(path);
    csv.write_header_once([&](auto&& v) { wire::visit_fields(samples[0], v); });
    for (const auto& m : samples) csv.write_row([&](auto&& v) { wire::visit_fields(m, v); });
  }
  const wire::CsvTable table = wire::read_csv(path);
  EXPECT_EQ(table.names, flat_names(type));
  ASSERT_EQ(table.rows.size(), samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Message back = wire::read_sample<Message>(wire::CsvRow(table, i));
    const char* differs = wire::first_difference(back, samples[i]);
    ASSERT_EQ(differs, nullptr) << type << " row " << i << ": " << differs;
  }
  std::filesystem::remove(path);
}

TEST(FieldTables, CsvHeaderIsTheIdlNamesAndRowsReadBackBitForBit) {
  expect_csv_round_trip<msg::VehicleState>("VehicleState", 11);
  expect_csv_round_trip<msg::RoadPosition>("RoadPosition", 12);
  expect_csv_round_trip<msg::RiskAssessment>("RiskAssessment", 13);
  expect_csv_round_trip<msg::RiderWarning>("RiderWarning", 14);
  expect_csv_round_trip<msg::PlantTruth>("PlantTruth", 15);
  expect_csv_round_trip<msg::RiderCommand>("RiderCommand", 16);
}

TEST(FieldTables, HorizonRowsCarryTheHorizonThenTheSample) {
  Random random(17);
  msg::RoadHorizon h;
  random.fill(fields::kRoadHorizonFields, h);
  std::vector<std::string> names;
  wire::visit_fields(h, 0, [&](const std::string& name, const auto&) { names.push_back(name); });
  std::vector<std::string> expected = flat_names("RoadHorizon");
  expected.pop_back();  // the samples, one row each
  expected.push_back("sample");
  expected.push_back("s_m");
  for (const std::string& n : flat_names("HorizonSample")) expected.push_back(n);
  EXPECT_EQ(names, expected);
}

TEST(FieldTables, TraceSourcesAreRecordedColumns) {
  // Every column trace_merge takes from a recorded file is a column of that file's type.
  const auto has = [](const std::vector<std::string>& names, std::string_view n) {
    return std::find(names.begin(), names.end(), n) != names.end();
  };
  std::set<std::string_view> seen;
  bool extras = false;
  for (const wire::TraceColumn& c : wire::kTraceColumnTable) {
    EXPECT_TRUE(seen.insert(c.name).second) << c.name << " twice";
    if (extras) {
      EXPECT_TRUE(c.extra) << c.name << ": a leading column after the extras";
    }
    extras = extras || c.extra;
    switch (c.from) {
      case wire::Recorded::kVehicleState:
        EXPECT_TRUE(has(flat_names("VehicleState"), c.recorded)) << c.name;
        break;
      case wire::Recorded::kRoadPosition:
        EXPECT_TRUE(has(flat_names("RoadPosition"), c.recorded)) << c.name;
        break;
      case wire::Recorded::kPlantTruth:
        EXPECT_TRUE(has(flat_names("PlantTruth"), c.recorded)) << c.name;
        break;
      case wire::Recorded::kNothing:
        EXPECT_TRUE(c.recorded.empty()) << c.name;
        break;
    }
  }
}

}  // namespace
}  // namespace leanguard
