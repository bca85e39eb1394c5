#pragma once
// One CSV file of one wire type: a header row from the type's field visitor, then one row per
// sample. Doubles are written with 17 significant digits (%.17g), enough to read back the
// exact bits, so recorded runs can be compared byte for byte with the batch runner's.
// A row is formatted with std::to_chars (locale-free; the same text as printf's %.17g) into a
// buffer and written with one fwrite: the recorder formats every sample of every topic in the
// DDS receive thread, next to the pipeline it must not slow down.

#include <charconv>
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>

namespace leanguard::wire {

class CsvWriter {
 public:
  // Opens (truncates) the file; throws std::runtime_error naming it when it cannot.
  explicit CsvWriter(const std::string& path);

  template <class Visit>
  void write_header_once(Visit&& visit) {
    if (header_written_) return;
    header_written_ = true;
    bool first = true;
    visit([&](const std::string& name, const auto&) {
      if (!first) std::fputc(',', file_.get());
      first = false;
      std::fputs(name.c_str(), file_.get());
    });
    std::fputc('\n', file_.get());
  }

  template <class Visit>
  void write_row(Visit&& visit) {
    row_.clear();
    visit([&](const std::string&, const auto& value) {
      put(value);
      row_.push_back(',');
    });
    if (!row_.empty()) row_.back() = '\n';
    std::fwrite(row_.data(), 1, row_.size(), file_.get());
    ++rows_;
  }

  std::size_t rows() const { return rows_; }
  void flush() { std::fflush(file_.get()); }

 private:
  void put(double value);
  void put(bool value);
  void put(std::string_view value);
  template <class Integer, std::enable_if_t<std::is_integral_v<Integer>, int> = 0>
  void put(Integer value) {
    char text[24];
    const auto end = std::to_chars(text, text + sizeof text, value).ptr;
    row_.append(text, end);
  }

  struct Closer {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  std::unique_ptr<std::FILE, Closer> file_;
  std::string row_;
  bool header_written_ = false;
  std::size_t rows_ = 0;
};

}  // namespace leanguard::wire
