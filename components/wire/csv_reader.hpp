#pragma once
// Reads back what CsvWriter wrote: a recorded CSV by column name, and a wire sample from one of
// its rows through the type's field table (components/fields), every field parsed and then
// formatted again and compared with the recorded text, so the round trip is exact or it fails
// naming file:row: column.

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <vector>

#include "components/wire/trace_columns.hpp"
#include "components/wire/wire_fields.hpp"

namespace leanguard::wire {

// One recorded CSV: header and rows of cells (the recorder quotes no cell of the numeric topics).
struct CsvTable {
  std::string path;
  std::vector<std::string> names;
  std::unordered_map<std::string, std::size_t> index;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::size_t> lines;  // each row's line number in the file (blank lines skipped)

  // Throws std::runtime_error naming the file when there is no such column.
  std::size_t column(const std::string& name) const;
};

// Throws std::runtime_error naming the file (and line) when it cannot be read, is not a regular
// file, has no header or has a row of another width (a recorder killed mid-write leaves a short
// last line).
CsvTable read_csv(const std::string& path);

// Cell parsers; `what` names the place in the error.
double parse_double(const std::string& text, const std::string& what);
std::int64_t parse_int(const std::string& text, const std::string& what);
std::uint64_t parse_uint(const std::string& text, const std::string& what);

// One row of a table, read by column name, with the place named in every error.
class CsvRow {
 public:
  CsvRow(const CsvTable& table, std::size_t row) : table_(table), row_(row) {}
  const std::string& cell(const std::string& name) const {
    return table_.rows[row_][table_.column(name)];
  }
  // "file:line: column", the place errors name.
  std::string where(const std::string& name) const {
    return table_.path + ":" + std::to_string(line()) + ": " + name;
  }
  std::size_t line() const { return table_.lines.empty() ? row_ + 2 : table_.lines[row_]; }
  double d(const std::string& name) const { return parse_double(cell(name), where(name)); }
  std::uint64_t u(const std::string& name) const { return parse_uint(cell(name), where(name)); }

  // The cell as a value of T (a number, a bool written 0/1, an IDL enum by its name).
  template <class T>
  T as(const std::string& name) const {
    const std::string& text = cell(name);
    if constexpr (std::is_same_v<T, bool>) {
      if (text != "0" && text != "1") throw std::runtime_error(where(name) + ": not 0/1");
      return text == "1";
    } else if constexpr (std::is_enum_v<T>) {
      // The IDL's enumerators run 0, 1, ...; to_string names the first one past them UNKNOWN.
      for (int i = 0;; ++i) {
        const std::string_view known = to_string(static_cast<T>(i));
        if (known == "UNKNOWN") break;
        if (known == text) return static_cast<T>(i);
      }
      throw std::runtime_error(where(name) + ": '" + text + "' is not a known enum name");
    } else if constexpr (std::is_floating_point_v<T>) {
      return static_cast<T>(d(name));
    } else if constexpr (std::is_signed_v<T>) {
      return static_cast<T>(parse_int(text, where(name)));
    } else {
      const std::uint64_t value = u(name);
      if (value > std::numeric_limits<T>::max())
        throw std::runtime_error(where(name) + ": out of range");
      return static_cast<T>(value);
    }
  }

 private:
  const CsvTable& table_;
  std::size_t row_;
};

// The recorder's text of one value (csv_writer.cpp), for the round-trip check.
template <class T>
std::string recorded_text(const T& value) {
  if constexpr (std::is_same_v<T, bool>) {
    return value ? "1" : "0";
  } else if constexpr (std::is_floating_point_v<T>) {
    return format_double(static_cast<double>(value));
  } else if constexpr (std::is_integral_v<T>) {
    return std::to_string(value);
  } else {
    return std::string(value);
  }
}

// A sample of a numeric topic (no bounded strings) from one row of a table with other column
// names (a trace.csv's): `column_of(name)` is the row's column that carries the type's column
// `name`, empty for one the row does not carry (its field keeps its default). Every field read
// is checked to format back to the text it was read from.
template <class Message, class ColumnOf>
Message read_sample(const CsvRow& r, ColumnOf&& column_of) {
  Message m;
  const auto& table = fields_of(m);
  const std::vector<std::string>& names = column_names(table);
  std::size_t i = 0;
  fields::for_each_field(table, [&](const auto& row) {
    if constexpr (!std::remove_cvref_t<decltype(row)>::is_sequence) {
      const std::string column = column_of(names[i++]);
      if (column.empty()) return;
      auto& value = row.wire(m);
      value = r.as<std::remove_cvref_t<decltype(value)>>(column);
    }
  });
  visit_fields(m, [&](const std::string& name, const auto& value) {
    const std::string column = column_of(name);
    if (column.empty()) return;
    if (recorded_text(value) != r.cell(column)) {
      throw std::runtime_error(r.where(column) + ": parsed back as '" + recorded_text(value) +
                               "', recorded '" + r.cell(column) + "'");
    }
  });
  return m;
}

// A sample of a numeric topic from one recorded row (the recorder's columns): every field of its
// table, then checked to format back to the recorded text.
template <class Message>
Message read_sample(const CsvRow& r) {
  return read_sample<Message>(r, [](const std::string& name) { return name; });
}

}  // namespace leanguard::wire
