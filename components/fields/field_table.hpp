#pragma once
// The machinery of the field tables (docs/architecture.md, "Field tables"): one table per wire
// type lists every field of the IDL type in IDL order, once, and the generic functions here walk
// it to convert between the generated type and the cores' plain struct, to validate a sample, to
// compare two samples bit for bit, and (components/wire) to write and read CSV and trace cells.
//
// A row (Field) holds:
//   name   the IDL member's name, which is also its CSV column (nested members are flattened:
//          header.source_stamp.sim_time_s is "source_sim_time_s");
//   core   where the value lives in the core struct: a path of member pointers, or kWireOnly
//          when no core carries it (e.g. the publisher's wall-clock stamps);
//   wire   a generic accessor, wire(message), that returns the generated type's member: a copy
//          for a const message, a reference for a mutable one. It is a template, so this header
//          and the tables need none of the generated headers: the pure libraries use the tables
//          on their structs, and the IDL-aware code instantiates the accessors;
//   check  what the value must satisfy on an accepted sample (finite, a range, an enumerator);
//   trace  its cell in trace.csv, if any (components/wire/trace_columns.hpp).
// A Sequence row holds a bounded sequence of nested structs with a table of its own.

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>

namespace leanguard::fields {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

// What one value must satisfy for its sample to be accepted. Applies to numbers and enums
// (their underlying value); bools and strings are never checked.
struct Check {
  bool active = false;
  double min = -kInfinity;
  double max = kInfinity;
  // +infinity passes (a documented unbounded answer of the risk library); NaN never does.
  bool infinity_allowed = false;

  constexpr Check or_infinity() const {
    Check c = *this;
    c.infinity_allowed = true;
    return c;
  }
};

constexpr Check unchecked() {
  return {};
}
// Finite, any value.
constexpr Check finite() {
  return {true};
}
// Finite and |value| <= max_abs.
constexpr Check magnitude(double max_abs) {
  return {true, -max_abs, max_abs};
}
// Finite and in [min, max].
constexpr Check between(double min, double max) {
  return {true, min, max};
}
// One of an IDL enum's `count` enumerators (0 .. count - 1).
constexpr Check enumerator_of(int count) {
  return {true, 0.0, static_cast<double>(count - 1)};
}

// Whether two doubles have the same bits (-0.0 differs from 0.0, a NaN equals itself): how
// samples are compared wherever the project promises bit-identical results.
constexpr bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

enum class Problem { kNone, kNonFinite, kOutOfRange };

// The first field of a sample that fails its check, its value (a sequence's size) and the
// check it failed.
struct Invalid {
  const char* field = nullptr;  // nullptr: the sample is valid
  Problem problem = Problem::kNone;
  double value = 0.0;
  Check check{};
  explicit operator bool() const { return field != nullptr; }
};

// Marks a row that no core struct carries.
struct WireOnly {};
inline constexpr WireOnly kWireOnly{};

// A path of member pointers from a core struct to one value (one pointer for a plain member).
template <class... Members>
struct Path {
  std::tuple<Members...> members;

  template <class Object>
  constexpr auto& of(Object& object) const {
    return std::apply(
        [&](auto... m) -> auto& { return reach(object, m...); }, members);
  }

 private:
  template <class Object, class First, class... Rest>
  static constexpr auto& reach(Object& object, First first, Rest... rest) {
    if constexpr (sizeof...(Rest) == 0) {
      return object.*first;
    } else {
      return reach(object.*first, rest...);
    }
  }
};

template <class... Members>
constexpr Path<Members...> path(Members... members) {
  return {std::tuple<Members...>(members...)};
}

// No cell in trace.csv.
struct NoTrace {};

// A cell of trace.csv: its position among its block's columns, its column name, and when it
// holds the value (When(message) true) rather than being left empty.
template <class When>
struct TraceCell {
  int slot = 0;
  std::string_view column;
  When when;
};

// The value's cell is never empty.
inline constexpr auto kAlways = [](const auto&) { return true; };

template <class Core, class Wire, class Trace = NoTrace>
struct Field {
  std::string_view name;
  Core core;
  Wire wire;
  Check check;
  bool read_back = true;  // false: written to the wire from the core, never read from it
  Trace trace{};
  // A nested struct's rows carry its member's name as a prefix: column prefix + "_" + name.
  std::string_view prefix{};

  static constexpr bool in_core = !std::is_same_v<Core, WireOnly>;
  static constexpr bool is_sequence = false;
  static constexpr bool in_trace = !std::is_same_v<Trace, NoTrace>;

  // The cell of trace.csv at `slot` of its block, empty unless when(message).
  template <class When = decltype(kAlways)>
  constexpr Field<Core, Wire, TraceCell<When>> traced(int slot, std::string_view column,
                                                      When when = kAlways) const {
    return {name, core, wire, check, read_back, {slot, column, when}, prefix};
  }
  // The wire gets the core's value, but a sample's own value is never read into the core (the
  // publish stamp's simulation time is the source's, by the convention of every node).
  constexpr Field to_wire_only() const {
    Field f = *this;
    f.read_back = false;
    return f;
  }
};

template <class Core, class Wire>
constexpr Field<Core, Wire> field(std::string_view name, Core core, Wire wire,
                                  Check check = unchecked()) {
  return {name, core, wire, check};
}
template <class Object, class T, class Wire>
constexpr auto field(std::string_view name, T Object::*member, Wire wire,
                     Check check = unchecked()) {
  return field(name, path(member), wire, check);
}

// A bounded sequence of nested structs (RoadHorizon's samples): the core's container, the
// wire's, the element's table and the IDL bound.
template <class Core, class Wire, class Table>
struct Sequence {
  std::string_view name;
  Core core;
  Wire wire;
  Table element;
  std::size_t max_size = 0;

  static constexpr bool in_core = !std::is_same_v<Core, WireOnly>;
  static constexpr bool is_sequence = true;
  static constexpr bool in_trace = false;
  static constexpr bool read_back = true;
  static constexpr std::string_view prefix{};
};

template <class Object, class T, class Wire, class Table>
constexpr auto sequence(std::string_view name, T Object::*member, Wire wire, Table element,
                        std::size_t max_size) {
  return Sequence<Path<T Object::*>, Wire, Table>{name, path(member), wire, element, max_size};
}

// The generated type's member reached through an outer accessor (a nested struct's member).
template <class Outer, class Inner>
struct Composed {
  Outer outer;
  Inner inner;
  template <class Message>
  constexpr decltype(auto) operator()(Message& m) const {
    return inner(outer(m));
  }
};

// The rows of a nested struct's table (no core carries them), reached through `outer` and named
// prefix_name: PlantTruth's front and rear TyreTruth.
template <class Outer, class Table>
constexpr auto nested(std::string_view prefix, Outer outer, const Table& inner) {
  return std::apply(
      [&](const auto&... row) {
        return std::tuple{Field<WireOnly, Composed<Outer, std::remove_cvref_t<decltype(row.wire)>>>{
            row.name, kWireOnly, {outer, row.wire}, row.check, true, {}, prefix}...};
      },
      inner);
}

// Calls f(row) for each row of a table, in order.
template <class Table, class F>
constexpr void for_each_field(const Table& table, F&& f) {
  std::apply([&](const auto&... row) { (f(row), ...); }, table);
}

// Like for_each_field, but stops at the first row for which f returns true; returns whether one
// did.
template <class Table, class F>
constexpr bool any_field(const Table& table, F&& f) {
  return std::apply([&](const auto&... row) { return (f(row) || ...); }, table);
}

// The number of rows.
template <class Table>
constexpr std::size_t field_count(const Table&) {
  return std::tuple_size_v<Table>;
}

namespace detail {

template <class T>
using Bare = std::remove_cvref_t<T>;

// Assigns across the representations of one value: the same type, integer widths, and an enum
// to the other side's enum of the same order.
template <class To, class From>
constexpr To convert(const From& value) {
  if constexpr (std::is_same_v<To, From>) {
    return value;
  } else {
    return static_cast<To>(value);
  }
}

template <class T>
constexpr bool bit_equal(const T& a, const T& b) {
  if constexpr (std::is_floating_point_v<T>) {
    return same_bits(static_cast<double>(a), static_cast<double>(b));
  } else {
    return a == b;
  }
}

template <class T>
constexpr bool checkable() {
  return std::is_arithmetic_v<T> && !std::is_same_v<T, bool>;
}

template <class T>
constexpr double as_double(const T& value) {
  if constexpr (std::is_enum_v<T>) {
    return static_cast<double>(static_cast<std::underlying_type_t<T>>(value));
  } else if constexpr (std::is_arithmetic_v<T>) {
    return static_cast<double>(value);
  } else {
    return 0.0;
  }
}

template <class T>
Problem problem_of(const T& value, const Check& check) {
  if constexpr (std::is_enum_v<T>) {
    const auto v = static_cast<double>(static_cast<std::underlying_type_t<T>>(value));
    return v < check.min || v > check.max ? Problem::kOutOfRange : Problem::kNone;
  } else if constexpr (std::is_floating_point_v<T>) {
    const double v = value;
    if (std::isnan(v)) return Problem::kNonFinite;
    if (std::isinf(v))
      return check.infinity_allowed && v > 0.0 ? Problem::kNone : Problem::kNonFinite;
    return v < check.min || v > check.max ? Problem::kOutOfRange : Problem::kNone;
  } else if constexpr (checkable<T>()) {
    const auto v = static_cast<double>(value);
    return v < check.min || v > check.max ? Problem::kOutOfRange : Problem::kNone;
  } else {
    return Problem::kNone;
  }
}

}  // namespace detail

// The core struct's values onto the wire type (every row with a core path, sequences resized).
template <class Table, class Core, class Message>
void to_wire(const Table& table, const Core& core, Message& out) {
  for_each_field(table, [&](const auto& row) {
    using Row = detail::Bare<decltype(row)>;
    if constexpr (Row::in_core) {
      if constexpr (Row::is_sequence) {
        const auto& from = row.core.of(core);
        auto& to = row.wire(out);
        to.resize(from.size());
        for (std::size_t i = 0; i < from.size(); ++i) to_wire(row.element, from[i], to[i]);
      } else {
        auto& to = row.wire(out);
        to = detail::convert<detail::Bare<decltype(to)>>(row.core.of(core));
      }
    }
  });
}

// The wire type's values into the core struct (rows read back; the core's other members are
// left as they are).
template <class Table, class Message, class Core>
void from_wire(const Table& table, const Message& in, Core& out) {
  for_each_field(table, [&](const auto& row) {
    using Row = detail::Bare<decltype(row)>;
    if constexpr (Row::in_core) {
      if (!row.read_back) return;
      if constexpr (Row::is_sequence) {
        const auto& from = row.wire(in);
        auto& to = row.core.of(out);
        to.resize(from.size());
        for (std::size_t i = 0; i < from.size(); ++i) from_wire(row.element, from[i], to[i]);
      } else {
        auto& to = row.core.of(out);
        to = detail::convert<detail::Bare<decltype(to)>>(row.wire(in));
      }
    }
  });
}

// The first core value that fails its check: every value's finiteness first (a NaN anywhere
// makes the whole sample suspect), then the ranges; sequences by their size, then element by
// element. Only what the core reads back from the wire is checked.
template <class Table, class Core>
Invalid find_invalid(const Table& table, const Core& core) {
  Invalid found;
  for (const Problem pass : {Problem::kNonFinite, Problem::kOutOfRange}) {
    any_field(table, [&](const auto& row) {
      using Row = detail::Bare<decltype(row)>;
      if constexpr (Row::in_core) {
        if (!row.read_back) return false;
        if constexpr (Row::is_sequence) {
          const auto& items = row.core.of(core);
          if (pass == Problem::kOutOfRange && items.size() > row.max_size) {
            found = {row.name.data(), Problem::kOutOfRange, static_cast<double>(items.size()),
                     between(0.0, static_cast<double>(row.max_size))};
            return true;
          }
          for (const auto& item : items) {
            const Invalid inner = find_invalid(row.element, item);
            if (inner && (inner.problem == pass || pass == Problem::kOutOfRange)) {
              found = inner;
              return true;
            }
          }
        } else {
          if (!row.check.active) return false;
          const auto& value = row.core.of(core);
          const Problem p = detail::problem_of(value, row.check);
          if (p == pass) {
            found = {row.name.data(), p, detail::as_double(value), row.check};
            return true;
          }
        }
      }
      return false;
    });
    if (found) return found;
  }
  return found;
}

// "field: not finite" or "field: value outside [min, max]", for a log line.
inline std::string describe(const Invalid& invalid) {
  if (!invalid) return {};
  std::string text(invalid.field);
  if (invalid.problem == Problem::kNonFinite) return text + ": not finite";
  return text + ": " + std::to_string(invalid.value) + " outside [" +
         std::to_string(invalid.check.min) + ", " + std::to_string(invalid.check.max) + "]";
}

namespace detail {

// The core side of a row, and the wire side, for the comparisons.
struct CoreSide {
  template <class Row>
  static constexpr bool has = Row::in_core;
  template <class Row, class Object>
  static decltype(auto) of(const Row& row, const Object& o) {
    return row.core.of(o);
  }
};
struct WireSide {
  template <class Row>
  static constexpr bool has = true;
  template <class Row, class Object>
  static decltype(auto) of(const Row& row, const Object& o) {
    return row.wire(o);
  }
};

template <class Side, class Table, class Object, class Ignore>
const char* first_difference_on(const Table& table, const Object& a, const Object& b,
                                Ignore ignore) {
  const char* differs = nullptr;
  any_field(table, [&](const auto& row) {
    using Row = Bare<decltype(row)>;
    if constexpr (Side::template has<Row>) {
      if (ignore(row.name)) return false;
      if constexpr (Row::is_sequence) {
        const auto& x = Side::of(row, a);
        const auto& y = Side::of(row, b);
        if (x.size() != y.size()) {
          differs = row.name.data();
          return true;
        }
        for (std::size_t i = 0; i < x.size(); ++i) {
          if (const char* d = first_difference_on<Side>(row.element, x[i], y[i], ignore)) {
            differs = d;
            return true;
          }
        }
      } else if (const auto x = Side::of(row, a), y = Side::of(row, b); !bit_equal(x, y)) {
        differs = row.name.data();
        return true;
      }
    }
    return false;
  });
  return differs;
}

}  // namespace detail

inline constexpr auto kCompareEveryField = [](std::string_view) { return false; };

// Whether every core value of a and b has the same bits (doubles by their representation, so
// -0.0 differs from 0.0 and a NaN equals itself). Returns the first differing field's name, or
// nullptr when they are the same.
template <class Table, class Core>
const char* first_difference(const Table& table, const Core& a, const Core& b) {
  return detail::first_difference_on<detail::CoreSide>(table, a, b, kCompareEveryField);
}

// The same over the wire type: every row, whether a core carries it or not, except those
// ignore(name) names.
template <class Table, class Message, class Ignore = decltype(kCompareEveryField)>
const char* first_wire_difference(const Table& table, const Message& a, const Message& b,
                                  Ignore ignore = kCompareEveryField) {
  return detail::first_difference_on<detail::WireSide>(table, a, b, ignore);
}

// Whether every floating-point value the core carries is finite (a producer's last guard).
template <class Table, class Core>
bool all_finite(const Table& table, const Core& core) {
  return !any_field(table, [&](const auto& row) {
    using Row = detail::Bare<decltype(row)>;
    if constexpr (Row::in_core && !Row::is_sequence) {
      using T = detail::Bare<decltype(row.core.of(core))>;
      if constexpr (std::is_floating_point_v<T>) return !std::isfinite(row.core.of(core));
    }
    return false;
  });
}

}  // namespace leanguard::fields
