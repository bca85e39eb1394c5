#pragma once
// A LeanGuard topic written as CSV through its wire type's field table, the recorder's columns:
// names carry their units, doubles keep every bit (%.17g). Shared by the recorder (one file per
// topic) and leanguard_echo (one topic to standard output).

#include <cstddef>
#include <filesystem>
#include <type_traits>

#include "components/common/dds/endpoints.hpp"
#include "components/wire/csv_writer.hpp"
#include "components/wire/wire_fields.hpp"

namespace leanguard {

// One topic to CSV: its reader and its file, the header written before any sample; a
// RoadHorizon gives one row per horizon sample. take(max) writes at most max of the samples it
// takes and returns how many it wrote.
template <class T>
class TopicCsv {
 public:
  TopicCsv(dds::Participant& participant, health::HealthCounters& counters,
           const std::filesystem::path& file)
      : reader_(participant, &counters), csv_(file.string()) {
    T prototype;
    if constexpr (std::is_same_v<T, msg::RoadHorizon>) {
      prototype.samples().resize(1);
      csv_.write_header_once([&](auto&& v) { wire::visit_fields(prototype, 0, v); });
    } else {
      csv_.write_header_once([&](auto&& v) { wire::visit_fields(prototype, v); });
    }
  }

  void attach(dds::EventLoop& loop) {
    loop.on_data(reader_, [this] { take(); });
  }

  std::size_t take(std::size_t max = static_cast<std::size_t>(-1)) {
    std::size_t taken = 0;
    reader_.take_each([&](const T& sample, const auto&) {
      if (taken == max) return;
      ++taken;
      if constexpr (std::is_same_v<T, msg::RoadHorizon>) {
        for (std::size_t i = 0; i < sample.samples().size(); ++i) {
          csv_.write_row([&](auto&& v) { wire::visit_fields(sample, i, v); });
        }
      } else {
        csv_.write_row([&](auto&& v) { wire::visit_fields(sample, v); });
      }
    });
    return taken;
  }

  void flush() { csv_.flush(); }
  dds::Reader<T>& reader() { return reader_; }
  std::size_t rows() const { return csv_.rows(); }

 private:
  dds::Reader<T> reader_;
  wire::CsvWriter csv_;
};

}  // namespace leanguard
