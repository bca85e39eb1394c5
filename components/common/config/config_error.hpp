#pragma once
// One bad input, located: every file LeanGuard reads reports problems as
// "file:line:col: key: what is wrong" so that a user can jump straight to it. Nodes turn this
// error into exit code 2 before anything starts.

#include <stdexcept>
#include <string>

namespace leanguard::config {

class ConfigError : public std::runtime_error {
 public:
  // line and column are 1-based; 0 means "not known" (for example a file that cannot be opened).
  ConfigError(std::string file, int line, int column, std::string key, std::string reason);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& key() const { return key_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string key_;
  std::string reason_;
};

// "file:line:col: key: reason", leaving out the parts that are not known.
std::string format_location(const std::string& file, int line, int column, const std::string& key,
                            const std::string& reason);

}  // namespace leanguard::config
