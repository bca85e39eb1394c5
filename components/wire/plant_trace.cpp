#include "components/wire/plant_trace.hpp"

#include <cstdio>

namespace leanguard::wire {
namespace {

std::vector<std::string> names(bool extra) {
  std::vector<std::string> out;
  for (const TraceColumn& c : kTraceColumnTable) {
    if (c.extra == extra) out.emplace_back(c.name);
  }
  return out;
}

}  // namespace

const std::vector<std::string> kTraceColumns = names(false);
const std::vector<std::string> kExtraTraceColumns = names(true);

void write_trace_row(std::ostream& out, const TraceRow& r) {
  char buffer[40];
  bool first = true;
  for (const TraceColumn& c : kTraceColumnTable) {
    if (!first) out << ',';
    first = false;
    if (c.value == nullptr) {
      out << r.event;
      continue;
    }
    std::snprintf(buffer, sizeof buffer, "%.17g", r.*c.value);
    out << buffer;
  }
  out << '\n';
}

}  // namespace leanguard::wire
