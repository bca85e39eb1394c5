#include "components/wire/csv_reader.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace leanguard::wire {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream stream(line);
  while (std::getline(stream, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

}  // namespace

std::size_t CsvTable::column(const std::string& name) const {
  const auto it = index.find(name);
  if (it == index.end()) throw std::runtime_error(path + ": no column '" + name + "'");
  return it->second;
}

CsvTable read_csv(const std::string& path) {
  // A FIFO would block the read and a device such as /dev/zero never end it.
  std::error_code error;
  if (std::filesystem::exists(path, error) && !std::filesystem::is_regular_file(path, error)) {
    throw std::runtime_error(path + ": not a regular file");
  }
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  CsvTable t;
  t.path = path;
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ": empty (no header)");
  t.names = split(line);
  for (std::size_t i = 0; i < t.names.size(); ++i) t.index[t.names[i]] = i;
  std::size_t number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    auto cells = split(line);
    if (cells.size() != t.names.size()) {
      throw std::runtime_error(path + ":" + std::to_string(number) + ": " +
                               std::to_string(cells.size()) + " cells, header has " +
                               std::to_string(t.names.size()));
    }
    t.rows.push_back(std::move(cells));
    t.lines.push_back(number);
  }
  return t;
}

double parse_double(const std::string& text, const std::string& what) {
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  // ERANGE also flags an exact subnormal (underflow); only an overflow loses the value.
  if (text.empty() || end != text.c_str() + text.size() || (errno == ERANGE && std::isinf(value))) {
    throw std::runtime_error(what + ": '" + text + "' is not a number");
  }
  return value;
}

std::int64_t parse_int(const std::string& text, const std::string& what) {
  errno = 0;
  char* end = nullptr;
  const long long value = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE) {
    throw std::runtime_error(what + ": '" + text + "' is not an integer");
  }
  return static_cast<std::int64_t>(value);
}

std::uint64_t parse_uint(const std::string& text, const std::string& what) {
  errno = 0;
  char* end = nullptr;
  const unsigned long long value = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || text[0] == '-' || end != text.c_str() + text.size() || errno == ERANGE) {
    throw std::runtime_error(what + ": '" + text + "' is not an unsigned integer");
  }
  return static_cast<std::uint64_t>(value);
}

}  // namespace leanguard::wire
