#include "components/warning_arbiter/latency_log.hpp"

#include <spdlog/spdlog.h>

#include <cerrno>
#include <cstring>

#include "components/common/dds/setup_error.hpp"

namespace leanguard::warning_arbiter {

LatencyLog::LatencyLog(const std::string& path, std::size_t capacity) : path_(path) {
  file_.reset(std::fopen(path.c_str(), "w"));
  if (!file_) {
    throw dds::SetupError("--latency-log: cannot write " + path + ": " + std::strerror(errno));
  }
  rows_.reserve(capacity);
}

bool LatencyLog::write() {
  std::FILE* f = file_.get();
  bool ok = std::fputs("vehicle_id,source_seq,latency_ns,risk_to_decision_ns\n", f) >= 0;
  for (const LatencyRow& r : rows_) {
    ok = ok && std::fprintf(f, "%u,%llu,%lld,%lld\n", r.vehicle_id,
                            static_cast<unsigned long long>(r.source_seq),
                            static_cast<long long>(r.latency_ns),
                            static_cast<long long>(r.risk_to_decision_ns)) > 0;
  }
  ok = std::fclose(file_.release()) == 0 && ok;
  if (!ok) {
    spdlog::error("--latency-log: writing {} failed", path_);
    return false;
  }
  spdlog::info("latency log: {} decisions written to {}{}", rows_.size(), path_,
               overflow_ ? fmt::format(" ({} more not logged: --latency-log-capacity {} full)",
                                       overflow_, rows_.capacity())
                         : std::string());
  return true;
}

}  // namespace leanguard::warning_arbiter
