// The YAML reader's contract: typed values, located errors (file:line:col: key: reason),
// unknown keys rejected. Expected locations are counted by hand from the literal documents.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "components/common/config/yaml_reader.hpp"
#include "tests/unit/config/error_of.hpp"

using leanguard::config::Bounds;
using leanguard::config::ConfigError;
using leanguard::config::YamlMap;
using leanguard::config::testing::error_of;

namespace {}  // namespace

TEST(YamlReader, ReadsTypedValues) {
  auto doc = YamlMap::load_string(
      "mass_kg: 225.5\nname: sport\ncount: 3\nwet: true\n"
      "list: [1, 2.5]\nsub: {a: 1}\n",
      "v.yaml");
  EXPECT_DOUBLE_EQ(doc.required_double("mass_kg", Bounds::positive()), 225.5);
  EXPECT_EQ(doc.required_string("name"), "sport");
  EXPECT_EQ(doc.required_int("count", 0, 10), 3);
  EXPECT_TRUE(doc.optional_bool("wet", false));
  EXPECT_EQ(doc.required_double_list("list"), (std::vector<double>{1.0, 2.5}));
  auto sub = doc.required_map("sub");
  EXPECT_DOUBLE_EQ(sub.required_double("a"), 1.0);
  EXPECT_DOUBLE_EQ(doc.optional_double("absent", 7.0), 7.0);
  EXPECT_NO_THROW(sub.finish());
  EXPECT_NO_THROW(doc.finish());
}

TEST(YamlReader, OutOfRangeNamesLineColumnAndKey) {
  auto doc = YamlMap::load_string("vehicle:\n  mass_kg: -3\n", "v.yaml");
  auto vehicle = doc.required_map("vehicle");
  const auto e = error_of([&] { vehicle.required_double("mass_kg", Bounds::positive()); });
  EXPECT_EQ(e.file(), "v.yaml");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.column(), 12);
  EXPECT_EQ(e.key(), "vehicle.mass_kg");
  EXPECT_NE(std::string(e.what()).find("v.yaml:2:12: vehicle.mass_kg: "), std::string::npos)
      << e.what();
}

TEST(YamlReader, UnknownKeyIsRejectedWithItsLocation) {
  auto doc = YamlMap::load_string("mass_kg: 1\nmas_kg: 2\n", "v.yaml");
  doc.required_double("mass_kg");
  const auto e = error_of([&] { doc.finish(); });
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.column(), 1);
  EXPECT_EQ(e.key(), "mas_kg");
  EXPECT_EQ(e.reason(), "unknown key");
}

TEST(YamlReader, MissingKeyWrongTypeAndNonFinite) {
  auto doc = YamlMap::load_string("a: hello\nb: .nan\nc: [1]\n", "x.yaml");
  EXPECT_EQ(error_of([&] { doc.required_double("missing"); }).reason(), "required key is missing");
  EXPECT_EQ(error_of([&] { doc.required_double("a"); }).line(), 1);
  EXPECT_EQ(error_of([&] { doc.required_double("b"); }).line(), 2);
  EXPECT_EQ(error_of([&] { doc.required_double("c"); }).line(), 3);
  EXPECT_EQ(error_of([&] { doc.required_choice("a", {"x", "y"}); }).key(), "a");
}

TEST(YamlReader, SyntaxErrorAndMissingFile) {
  const auto syntax = error_of([] { YamlMap::load_string("a: [1, 2\nb: 3\n", "bad.yaml"); });
  EXPECT_EQ(syntax.file(), "bad.yaml");
  EXPECT_GT(syntax.line(), 0);
  const auto missing = error_of([] { YamlMap::load_file("/nonexistent/leanguard.yaml"); });
  EXPECT_EQ(missing.file(), "/nonexistent/leanguard.yaml");
  EXPECT_EQ(missing.reason(), "cannot open file (no such file)");
  EXPECT_THROW(YamlMap::load_string("- 1\n- 2\n", "list.yaml"), ConfigError);
}

TEST(YamlReader, BoundsOpenAndClosedEnds) {
  EXPECT_FALSE(Bounds::positive().contains(0.0));
  EXPECT_TRUE(Bounds::non_negative().contains(0.0));
  EXPECT_TRUE(Bounds::closed(-1, 1).contains(1.0));
  EXPECT_FALSE(Bounds::closed(-1, 1).contains(std::nextafter(1.0, 2.0)));
}

// A key given twice is refused at the second occurrence, naming the first one's line, in every
// mapping whatever its depth (yaml-cpp alone would keep the first value silently).
TEST(YamlReader, DuplicateKeyAtTopLevel) {
  const auto e = error_of([] { YamlMap::load_string("a: 1\nb: 2\na: 3\n", "d.yaml"); });
  EXPECT_EQ(e.file(), "d.yaml");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.column(), 1);
  EXPECT_EQ(e.key(), "a");
  EXPECT_EQ(e.reason(), "duplicate key (first given at line 1)");
  EXPECT_NE(std::string(e.what()).find("d.yaml:3:1: a: duplicate key"), std::string::npos)
      << e.what();
}

TEST(YamlReader, DuplicateKeyNested) {
  const auto e = error_of([] {
    YamlMap::load_string("outer:\n  x: 1\n  inner:\n    y: 2\n    z: 3\n    y: 4\n", "d.yaml");
  });
  EXPECT_EQ(e.line(), 6);
  EXPECT_EQ(e.column(), 5);
  EXPECT_EQ(e.key(), "outer.inner.y");
  EXPECT_EQ(e.reason(), "duplicate key (first given at line 4)");
}

TEST(YamlReader, DuplicateKeyInASequenceOfMaps) {
  const auto block = error_of([] {
    YamlMap::load_string("points:\n  - {t_s: 0, v: 1}\n  - t_s: 1\n    v: 2\n    t_s: 3\n",
                         "d.yaml");
  });
  EXPECT_EQ(block.line(), 5);
  EXPECT_EQ(block.column(), 5);
  EXPECT_EQ(block.key(), "points[1].t_s");
  EXPECT_EQ(block.reason(), "duplicate key (first given at line 3)");
  // Flow style, and a quoted key equal to a plain one.
  const auto flow = error_of([] { YamlMap::load_string("a: [{x: 1, \"x\": 2}]\n", "f.yaml"); });
  EXPECT_EQ(flow.line(), 1);
  EXPECT_EQ(flow.column(), 12);
  EXPECT_EQ(flow.key(), "a[0].x");
}

TEST(YamlReader, EqualKeysInDifferentMappingsAreNotDuplicates) {
  EXPECT_NO_THROW(YamlMap::load_string("a: {x: 1}\nb: {x: 2}\nl: [{x: 1}, {x: 2}]\n", "ok.yaml"));
  // An alias repeats a mapping's content, not its keys inside one mapping.
  auto doc = YamlMap::load_string("base: &b {x: 1}\nother: *b\n", "ok.yaml");
  EXPECT_DOUBLE_EQ(doc.required_map("other").required_double("x"), 1.0);
  // A key equal to a value elsewhere in the mapping is no duplicate either.
  EXPECT_NO_THROW(YamlMap::load_string("a: b\nb: a\n", "ok.yaml"));
}
