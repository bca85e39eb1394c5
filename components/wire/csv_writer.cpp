#include "components/wire/csv_writer.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace leanguard::wire {

CsvWriter::CsvWriter(const std::string& path) : file_(std::fopen(path.c_str(), "w")) {
  if (!file_) throw std::runtime_error(path + ": cannot write: " + std::strerror(errno));
  row_.reserve(4096);
}

void CsvWriter::put(double value) {
  char text[32];  // %.17g needs at most 24 ("-1.2345678901234567e-308")
  const auto end =
      std::to_chars(text, text + sizeof text, value, std::chars_format::general, 17).ptr;
  row_.append(text, end);
}

void CsvWriter::put(bool value) {
  row_.push_back(value ? '1' : '0');
}

void CsvWriter::put(std::string_view value) {
  // Strings on the wire are names and free text; quote only when CSV needs it.
  const bool quote = value.find_first_of(",\"\n") != std::string_view::npos;
  if (!quote) {
    row_.append(value);
    return;
  }
  row_.push_back('"');
  for (char c : value) {
    if (c == '"') row_.push_back('"');
    row_.push_back(c);
  }
  row_.push_back('"');
}

}  // namespace leanguard::wire
