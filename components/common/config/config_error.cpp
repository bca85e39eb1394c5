#include "components/common/config/config_error.hpp"

#include <utility>

namespace leanguard::config {

std::string format_location(const std::string& file, int line, int column, const std::string& key,
                            const std::string& reason) {
  std::string text = file;
  if (line > 0) {
    text += ":" + std::to_string(line);
    if (column > 0) text += ":" + std::to_string(column);
  }
  text += ": ";
  if (!key.empty()) text += key + ": ";
  text += reason;
  return text;
}

ConfigError::ConfigError(std::string file, int line, int column, std::string key,
                         std::string reason)
    : std::runtime_error(format_location(file, line, column, key, reason)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      key_(std::move(key)),
      reason_(std::move(reason)) {}

}  // namespace leanguard::config
