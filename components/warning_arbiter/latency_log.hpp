#pragma once
// warning_arbiter --latency-log: one row per decision, kept in memory for the whole run and
// written once at the end, so that logging adds no I/O (and no allocation) to the path it
// measures (docs/latency.md).
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace leanguard::warning_arbiter {

struct LatencyRow {
  std::uint32_t vehicle_id;
  std::uint64_t source_seq;
  std::int64_t latency_ns;           // from the VehicleState's publication
  std::int64_t risk_to_decision_ns;  // from the RiskAssessment's publication (the last hop)
};

class LatencyLog {
 public:
  // Opens (truncates) the file now, so that a path that cannot be written ends the node
  // before the run rather than losing the run's figures at its end; throws dds::SetupError.
  LatencyLog(const std::string& path, std::size_t capacity);
  void record(std::uint32_t vehicle_id, std::uint64_t source_seq, std::int64_t latency_ns,
              std::int64_t risk_to_decision_ns) {
    if (rows_.size() == rows_.capacity()) {
      ++overflow_;  // never grow: a reallocation would land in the measured path
      return;
    }
    rows_.push_back({vehicle_id, source_seq, latency_ns, risk_to_decision_ns});
  }
  // False (after logging why) when the file could not be written completely.
  bool write();

 private:
  struct Closer {
    void operator()(std::FILE* f) const {
      if (f) std::fclose(f);
    }
  };
  std::string path_;
  std::unique_ptr<std::FILE, Closer> file_;
  std::vector<LatencyRow> rows_;
  std::uint64_t overflow_ = 0;
};

}  // namespace leanguard::warning_arbiter
