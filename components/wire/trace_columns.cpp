#include "components/wire/trace_columns.hpp"

#include <cstdio>
#include <stdexcept>

#include "components/wire/wire_fields.hpp"

namespace leanguard::wire {
namespace {

// A table's trace cells in slot order: the names, and the cells of one sample.
template <class Table>
std::size_t traced_count(const Table& table) {
  std::size_t n = 0;
  fields::for_each_field(table, [&](const auto& row) {
    if constexpr (std::remove_cvref_t<decltype(row)>::in_trace) ++n;
  });
  return n;
}

template <class Table>
std::vector<std::string> traced_names(const Table& table) {
  std::vector<std::string> names(traced_count(table));
  fields::for_each_field(table, [&](const auto& row) {
    if constexpr (std::remove_cvref_t<decltype(row)>::in_trace) {
      const auto slot = static_cast<std::size_t>(row.trace.slot);
      if (slot >= names.size() || !names[slot].empty())
        throw std::logic_error("trace slots of " + std::string(row.name) + " are not 0 .. n-1");
      names[slot] = row.trace.column;
    }
  });
  return names;
}

template <class T>
std::string cell_text(const T& value) {
  if constexpr (std::is_enum_v<T>) {
    return std::string(to_string(value));
  } else {
    return format_double(static_cast<double>(value));
  }
}

template <class Table, class Message>
std::vector<std::string> traced_cells(const Table& table, const Message& m) {
  std::vector<std::string> cells(traced_count(table));
  fields::for_each_field(table, [&](const auto& row) {
    if constexpr (std::remove_cvref_t<decltype(row)>::in_trace) {
      if (row.trace.when(m))
        cells[static_cast<std::size_t>(row.trace.slot)] = cell_text(row.wire(m));
    }
  });
  return cells;
}

}  // namespace

std::string format_double(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

const std::vector<std::string>& risk_column_names() {
  static const std::vector<std::string> names = traced_names(fields::kRiskAssessmentFields);
  return names;
}

std::vector<std::string> risk_cells(const msg::RiskAssessment& a) {
  return traced_cells(fields::kRiskAssessmentFields, a);
}

const std::vector<std::string>& warning_column_names() {
  static const std::vector<std::string> names = traced_names(fields::kRiderWarningFields);
  return names;
}

std::vector<std::string> warning_cells(const msg::RiderWarning& w) {
  return traced_cells(fields::kRiderWarningFields, w);
}

}  // namespace leanguard::wire
