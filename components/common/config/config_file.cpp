#include "components/common/config/config_file.hpp"

#include <filesystem>
#include <fstream>

#include "components/common/config/config_error.hpp"

namespace leanguard::config {
namespace {

std::string kind_of(std::filesystem::file_type type) {
  switch (type) {
    case std::filesystem::file_type::directory:
      return "a directory";
    case std::filesystem::file_type::character:
      return "a character device";
    case std::filesystem::file_type::block:
      return "a block device";
    case std::filesystem::file_type::fifo:
      return "a FIFO";
    case std::filesystem::file_type::socket:
      return "a socket";
    default:
      return "of an unknown type";
  }
}

std::string too_large(std::uintmax_t bytes_at_least) {
  return "too large (" + std::to_string(bytes_at_least) +
         " bytes or more; a configuration file has at most " + std::to_string(kMaxConfigFileBytes) +
         ")";
}

}  // namespace

std::optional<std::string> config_file_problem(const std::string& path) {
  std::error_code error;
  // status() follows symbolic links: what counts is the file finally opened.
  const auto status = std::filesystem::status(path, error);
  if (status.type() == std::filesystem::file_type::not_found)
    return "cannot open file (no such file)";
  if (error) return "cannot inspect file (" + error.message() + ")";
  if (status.type() != std::filesystem::file_type::regular) {
    return "not a regular file (" + kind_of(status.type()) + ")";
  }
  const std::uintmax_t bytes = std::filesystem::file_size(path, error);
  if (error) return "cannot inspect file (" + error.message() + ")";
  if (bytes > kMaxConfigFileBytes) return too_large(bytes);
  return std::nullopt;
}

std::string read_config_file(const std::string& path) {
  if (auto problem = config_file_problem(path)) throw ConfigError(path, 0, 0, "", *problem);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, 0, 0, "", "cannot open file");
  // Bounded even here: a regular file may still grow after the check, and some (under /proc)
  // report size 0 whatever they hold.
  std::string text;
  char chunk[64 * 1024];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxConfigFileBytes)
      throw ConfigError(path, 0, 0, "", too_large(text.size()));
  }
  if (in.bad()) throw ConfigError(path, 0, 0, "", "cannot read file");
  return text;
}

}  // namespace leanguard::config
