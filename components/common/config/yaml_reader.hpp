#pragma once
// Schema-checked reading of LeanGuard's YAML files (vehicles, roads, scenarios, thresholds).
// A YamlMap hands out typed, range-checked values and remembers which keys were read, so that
// finish() can reject unknown keys (a typo must never silently fall back to a default). A key
// given twice in one mapping is refused at parse time, whatever its depth. Every failure is a
// ConfigError located at the offending node.

#include <yaml-cpp/yaml.h>

#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "components/common/config/config_error.hpp"

namespace leanguard::config {

// Accepted interval for a number; open or closed at each end.
struct Bounds {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_inclusive = true;
  bool max_inclusive = true;

  static Bounds positive() { return {0.0, std::numeric_limits<double>::infinity(), false, true}; }
  static Bounds non_negative() {
    return {0.0, std::numeric_limits<double>::infinity(), true, true};
  }
  static Bounds closed(double lo, double hi) { return {lo, hi, true, true}; }
  bool contains(double value) const;
  std::string describe() const;
};

class YamlMap {
 public:
  // Parses a whole file whose top level must be a mapping; the file passes read_config_file()
  // first (regular, bounded size).
  static YamlMap load_file(const std::string& path);
  // Parses text as if it were the named file (tests, embedded defaults).
  static YamlMap load_string(const std::string& text, const std::string& file_name);

  YamlMap(const YAML::Node& node, std::string file, std::string key_path);

  bool has(std::string_view key) const;
  // The key holds a mapping (for a value that may be given inline or as a file name).
  bool is_mapping(std::string_view key) const;

  double required_double(std::string_view key, Bounds bounds = {});
  double optional_double(std::string_view key, double fallback, Bounds bounds = {});
  long long required_int(std::string_view key, long long min, long long max);
  long long optional_int(std::string_view key, long long fallback, long long min, long long max);
  bool optional_bool(std::string_view key, bool fallback);
  std::string required_string(std::string_view key);
  std::string optional_string(std::string_view key, std::string fallback);
  // A string that must be one of `allowed`.
  std::string required_choice(std::string_view key, const std::vector<std::string>& allowed);
  std::string optional_choice(std::string_view key, std::string fallback,
                              const std::vector<std::string>& allowed);
  std::vector<double> required_double_list(std::string_view key, Bounds bounds = {});
  // A list of scalars read as strings (ids); absent: empty.
  std::vector<std::string> optional_string_list(std::string_view key);

  // The file `value` names (given as `key`'s value), relative to this file's folder unless it
  // is absolute, so that a folder of configs moves as a whole; normalised. Fails at `key` when
  // config_file_problem() refuses the file ("cannot open file (no such file): PATH").
  std::string resolve_file(std::string_view key, const std::string& value) const;
  // resolve_file of the key's own string value.
  std::string required_file(std::string_view key);

  YamlMap required_map(std::string_view key);
  std::optional<YamlMap> optional_map(std::string_view key);
  std::vector<YamlMap> required_map_list(std::string_view key);
  std::vector<YamlMap> optional_map_list(std::string_view key);

  // Rejects every key of this mapping that no accessor asked for.
  void finish() const;

  // Errors located at this mapping, or at one of its keys.
  [[noreturn]] void fail(const std::string& reason) const;
  [[noreturn]] void fail_at(std::string_view key, const std::string& reason) const;
  // The error fail_at would throw, to be thrown later (a value whose problem shows only once
  // another file is read, such as a route's road ids against the map).
  ConfigError error_at(std::string_view key, const std::string& reason) const;

  const std::string& file() const { return file_; }
  const std::string& key_path() const { return key_path_; }
  int line() const;
  int column() const;

 private:
  YAML::Node child(std::string_view key) const;
  std::string full_key(std::string_view key) const;
  double as_double(const YAML::Node& node, std::string_view key, Bounds bounds) const;
  std::string as_string(const YAML::Node& node, std::string_view key) const;
  [[noreturn]] void fail_node(const YAML::Node& node, std::string_view key,
                              const std::string& reason) const;

  YAML::Node node_;
  std::string file_;
  std::string key_path_;
  std::vector<std::string> read_keys_;
};

}  // namespace leanguard::config
