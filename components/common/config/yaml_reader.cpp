#include "components/common/config/yaml_reader.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <utility>

#include "components/common/config/config_file.hpp"

namespace leanguard::config {
namespace {

std::string format_number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string node_kind(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "null";
    case YAML::NodeType::Scalar:
      return "a scalar";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a mapping";
    default:
      return "undefined";
  }
}

// yaml-cpp keeps only the first of two equal keys in a mapping, silently, so a second value
// given further down a file would be ignored. This pass over the parser's events (which, unlike
// a walk of the loaded tree, does not expand aliases) refuses any mapping, at any depth, that
// repeats a key, naming the repeated key's position and the first one's line.
class DuplicateKeyCheck final : public YAML::EventHandler {
 public:
  explicit DuplicateKeyCheck(const std::string& file) : file_(file) {}

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override {
    const std::string null_key = "null";
    node_starts(mark, &null_key);
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node_starts(mark, nullptr); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string& value) override {
    node_starts(mark, &value);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    open(false, node_starts(mark, nullptr));
  }
  void OnSequenceEnd() override { frames_.pop_back(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    open(true, node_starts(mark, nullptr));
  }
  void OnMapEnd() override { frames_.pop_back(); }

 private:
  struct Frame {
    bool is_map = false;
    std::string key_path;  // of this mapping or list, as YamlMap names it
    bool expect_key = true;
    std::string current_key;
    std::size_t next_index = 0;
    std::map<std::string, int> key_lines;
  };

  // A node begins inside the innermost open collection; `key` is its text when it is a scalar
  // (or null).
  // Returns the key path of that node.
  std::string node_starts(const YAML::Mark& mark, const std::string* key) {
    if (frames_.empty()) return "";
    Frame& parent = frames_.back();
    if (!parent.is_map) {
      return parent.key_path + "[" + std::to_string(parent.next_index++) + "]";
    }
    if (!parent.expect_key) {
      parent.expect_key = true;
      return join(parent.key_path, parent.current_key);
    }
    parent.expect_key = false;
    parent.current_key = key ? *key : "";
    if (!key) return parent.key_path;  // an alias or a collection used as a key
    const int line = mark.line + 1;
    const auto [first, inserted] = parent.key_lines.emplace(*key, line);
    if (!inserted) {
      throw ConfigError(
          file_, line, mark.column + 1, join(parent.key_path, *key),
          "duplicate key (first given at line " + std::to_string(first->second) + ")");
    }
    return parent.key_path;
  }

  void open(bool is_map, std::string key_path) {
    Frame& frame = frames_.emplace_back();
    frame.is_map = is_map;
    frame.key_path = std::move(key_path);
  }

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

  const std::string& file_;
  std::vector<Frame> frames_;
};

}  // namespace

bool Bounds::contains(double value) const {
  const bool above_min = min_inclusive ? value >= min : value > min;
  const bool below_max = max_inclusive ? value <= max : value < max;
  return above_min && below_max;
}

std::string Bounds::describe() const {
  std::string text = min_inclusive ? "[" : "(";
  text += std::isinf(min) ? "-inf" : format_number(min);
  text += ", ";
  text += std::isinf(max) ? "inf" : format_number(max);
  text += max_inclusive ? "]" : ")";
  return text;
}

YamlMap YamlMap::load_file(const std::string& path) {
  return load_string(read_config_file(path), path);
}

YamlMap YamlMap::load_string(const std::string& text, const std::string& file_name) {
  YAML::Node root;
  try {
    std::istringstream events(text);
    YAML::Parser parser(events);
    DuplicateKeyCheck check(file_name);
    parser.HandleNextDocument(check);
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(file_name, e.mark.line + 1, e.mark.column + 1, "",
                      "YAML syntax error: " + e.msg);
  }
  if (!root.IsMap()) {
    throw ConfigError(file_name, 1, 1, "",
                      "the top level must be a mapping, found " + node_kind(root));
  }
  return YamlMap(root, file_name, "");
}

YamlMap::YamlMap(const YAML::Node& node, std::string file, std::string key_path)
    : node_(node), file_(std::move(file)), key_path_(std::move(key_path)) {}

int YamlMap::line() const {
  return node_.Mark().is_null() ? 0 : node_.Mark().line + 1;
}
int YamlMap::column() const {
  return node_.Mark().is_null() ? 0 : node_.Mark().column + 1;
}

std::string YamlMap::full_key(std::string_view key) const {
  return key_path_.empty() ? std::string(key) : key_path_ + "." + std::string(key);
}

bool YamlMap::has(std::string_view key) const {
  return static_cast<bool>(node_[std::string(key)]);
}

bool YamlMap::is_mapping(std::string_view key) const {
  return has(key) && child(key).IsMap();
}

YAML::Node YamlMap::child(std::string_view key) const {
  return node_[std::string(key)];
}

void YamlMap::fail(const std::string& reason) const {
  throw ConfigError(file_, line(), column(), key_path_, reason);
}

std::string YamlMap::resolve_file(std::string_view key, const std::string& value) const {
  std::filesystem::path path(value);
  if (path.is_relative()) path = std::filesystem::path(file_).parent_path() / path;
  std::string resolved = path.lexically_normal().string();
  if (auto problem = config_file_problem(resolved)) fail_at(key, *problem + ": " + resolved);
  return resolved;
}

std::string YamlMap::required_file(std::string_view key) {
  return resolve_file(key, required_string(key));
}

void YamlMap::fail_at(std::string_view key, const std::string& reason) const {
  throw error_at(key, reason);
}

ConfigError YamlMap::error_at(std::string_view key, const std::string& reason) const {
  const YAML::Node node = child(key);
  if (node && !node.Mark().is_null())
    return ConfigError(file_, node.Mark().line + 1, node.Mark().column + 1, full_key(key), reason);
  return ConfigError(file_, line(), column(), full_key(key), reason);
}

void YamlMap::fail_node(const YAML::Node& node, std::string_view key,
                        const std::string& reason) const {
  const auto mark = node.Mark();
  if (mark.is_null()) throw ConfigError(file_, line(), column(), full_key(key), reason);
  throw ConfigError(file_, mark.line + 1, mark.column + 1, full_key(key), reason);
}

double YamlMap::as_double(const YAML::Node& node, std::string_view key, Bounds bounds) const {
  if (!node.IsScalar()) fail_node(node, key, "expected a number, found " + node_kind(node));
  double value = 0.0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    fail_node(node, key, "expected a number, found '" + node.Scalar() + "'");
  }
  if (!std::isfinite(value)) fail_node(node, key, "must be finite, found " + node.Scalar());
  if (!bounds.contains(value)) {
    fail_node(node, key, "value " + node.Scalar() + " is outside " + bounds.describe());
  }
  return value;
}

std::string YamlMap::as_string(const YAML::Node& node, std::string_view key) const {
  if (!node.IsScalar()) fail_node(node, key, "expected a string, found " + node_kind(node));
  return node.Scalar();
}

double YamlMap::required_double(std::string_view key, Bounds bounds) {
  read_keys_.emplace_back(key);
  const YAML::Node node = child(key);
  if (!node) fail_at(key, "required key is missing");
  return as_double(node, key, bounds);
}

double YamlMap::optional_double(std::string_view key, double fallback, Bounds bounds) {
  read_keys_.emplace_back(key);
  const YAML::Node node = child(key);
  return node ? as_double(node, key, bounds) : fallback;
}

long long YamlMap::required_int(std::string_view key, long long min, long long max) {
  read_keys_.emplace_back(key);
  const YAML::Node node = child(key);
  if (!node) fail_at(key, "required key is missing");
  if (!node.IsScalar()) fail_node(node, key, "expected an integer, found " + node_kind(node));
  long long value = 0;
  try {
    value = node.as<long long>();
  } catch (const YAML::Exception&) {
    fail_node(node, key, "expected an integer, found '" + node.Scalar() + "'");
  }
  if (value < min || value > max) {
    fail_node(node, key,
              "value " + node.Scalar() + " is outside [" + std::to_string(min) + ", " +
                  std::to_string(max) + "]");
  }
  return value;
}

long long YamlMap::optional_int(std::string_view key, long long fallback, long long min,
                                long long max) {
  if (!has(key)) {
    read_keys_.emplace_back(key);
    return fallback;
  }
  return required_int(key, min, max);
}

bool YamlMap::optional_bool(std::string_view key, bool fallback) {
  read_keys_.emplace_back(key);
  const YAML::Node node = child(key);
  if (!node) return fallback;
  if (!node.IsScalar()) fail_node(node, key, "expected true or false, found " + node_kind(node));
  try {
    return node.as<bool>();
  } catch (const YAML::Exception&) {
    fail_node(node, key, "expected true or false, found '" + node.Scalar() + "'");
  }
}

std::string YamlMap::required_string(std::string_view key) {
  read_keys_.emplace_back(key);
  const YAML::Node node = child(key);
  if (!node) fail_at(key, "required key is missing");
  return as_string(node, key);
}

std::string YamlMap::optional_string(std::string_view key, std::string fallback) {
  read_keys_.emplace_back(key);
  const YAML::Node node = child(key);
  return node ? as_string(node, key) : std::move(fallback);
}

std::string YamlMap::required_choice(std::string_view key,
                                     const std::vector<std::string>& allowed) {
  std::string value = required_string(key);
  if (std::find(allowed.begin(), allowed.end(), value) == allowed.end()) {
    std::string list;
    for (const auto& option : allowed) list += (list.empty() ? "" : ", ") + option;
    fail_node(child(key), key, "'" + value + "' is not one of: " + list);
  }
  return value;
}

std::string YamlMap::optional_choice(std::string_view key, std::string fallback,
                                     const std::vector<std::string>& allowed) {
  if (!has(key)) {
    read_keys_.emplace_back(key);
    return fallback;
  }
  return required_choice(key, allowed);
}

std::vector<double> YamlMap::required_double_list(std::string_view key, Bounds bounds) {
  read_keys_.emplace_back(key);
  const YAML::Node node = child(key);
  if (!node) fail_at(key, "required key is missing");
  if (!node.IsSequence())
    fail_node(node, key, "expected a list of numbers, found " + node_kind(node));
  std::vector<double> values;
  values.reserve(node.size());
  for (std::size_t i = 0; i < node.size(); ++i) {
    values.push_back(as_double(node[i], std::string(key) + "[" + std::to_string(i) + "]", bounds));
  }
  return values;
}

std::vector<std::string> YamlMap::optional_string_list(std::string_view key) {
  read_keys_.emplace_back(key);
  const YAML::Node node = child(key);
  if (!node) return {};
  if (!node.IsSequence())
    fail_node(node, key, "expected a list of strings, found " + node_kind(node));
  std::vector<std::string> values;
  values.reserve(node.size());
  for (std::size_t i = 0; i < node.size(); ++i) {
    values.push_back(as_string(node[i], std::string(key) + "[" + std::to_string(i) + "]"));
  }
  return values;
}

YamlMap YamlMap::required_map(std::string_view key) {
  read_keys_.emplace_back(key);
  const YAML::Node node = child(key);
  if (!node) fail_at(key, "required key is missing");
  if (!node.IsMap()) fail_node(node, key, "expected a mapping, found " + node_kind(node));
  return YamlMap(node, file_, full_key(key));
}

std::optional<YamlMap> YamlMap::optional_map(std::string_view key) {
  if (!has(key)) {
    read_keys_.emplace_back(key);
    return std::nullopt;
  }
  return required_map(key);
}

std::vector<YamlMap> YamlMap::required_map_list(std::string_view key) {
  read_keys_.emplace_back(key);
  const YAML::Node node = child(key);
  if (!node) fail_at(key, "required key is missing");
  if (!node.IsSequence()) fail_node(node, key, "expected a list, found " + node_kind(node));
  std::vector<YamlMap> items;
  items.reserve(node.size());
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string item_key = full_key(key) + "[" + std::to_string(i) + "]";
    if (!node[i].IsMap()) {
      const auto mark = node[i].Mark();
      throw ConfigError(file_, mark.line + 1, mark.column + 1, item_key,
                        "expected a mapping, found " + node_kind(node[i]));
    }
    items.emplace_back(node[i], file_, item_key);
  }
  return items;
}

std::vector<YamlMap> YamlMap::optional_map_list(std::string_view key) {
  if (!has(key)) {
    read_keys_.emplace_back(key);
    return {};
  }
  return required_map_list(key);
}

void YamlMap::finish() const {
  for (const auto& entry : node_) {
    const std::string key = entry.first.Scalar();
    if (std::find(read_keys_.begin(), read_keys_.end(), key) == read_keys_.end()) {
      const auto mark = entry.first.Mark();
      throw ConfigError(file_, mark.line + 1, mark.column + 1, full_key(key), "unknown key");
    }
  }
}

}  // namespace leanguard::config
