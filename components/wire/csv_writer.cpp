#include "components/wire/csv_writer.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace leanguard::wire {

CsvWriter::CsvWriter(const std::string& path) : file_(std::fopen(path.c_str(), "w")) {
  if (!file_) throw std::runtime_error(path + ": cannot write: " + std::strerror(errno));
}

void CsvWriter::put(double value) {
  std::fprintf(file_.get(), "%.17g", value);
}

void CsvWriter::put(bool value) {
  std::fputs(value ? "1" : "0", file_.get());
}

void CsvWriter::put(std::string_view value) {
  // Strings on the wire are names and free text; quote only when CSV needs it.
  const bool quote = value.find_first_of(",\"\n") != std::string_view::npos;
  if (!quote) {
    std::fwrite(value.data(), 1, value.size(), file_.get());
    return;
  }
  std::fputc('"', file_.get());
  for (char c : value) {
    if (c == '"') std::fputc('"', file_.get());
    std::fputc(c, file_.get());
  }
  std::fputc('"', file_.get());
}

}  // namespace leanguard::wire
