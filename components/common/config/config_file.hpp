#pragma once
// The one gate every configuration file passes before it is parsed (YAML and OpenDRIVE): it must
// be a regular file of bounded size. A directory, a device such as /dev/zero or a FIFO would
// otherwise give a misleading parse error, block forever or grow memory without bound.

#include <cstdint>
#include <optional>
#include <string>

namespace leanguard::config {

// The largest configuration file read. The biggest shipped one (DDS profiles, road networks) is
// a few tens of KiB; 4 MiB leaves two orders of magnitude for real files while keeping a
// mistaken path (a log, a trace, a device) from being read into memory and parsed.
inline constexpr std::uintmax_t kMaxConfigFileBytes = 4u * 1024u * 1024u;

// Why `path` cannot be read as a configuration file ("cannot open file (no such file)", "not a
// regular file (a directory)", "too large ..."), or nothing when it can. Never opens the file.
std::optional<std::string> config_file_problem(const std::string& path);

// The whole text of a configuration file; a ConfigError naming the file when
// config_file_problem() refuses it, or when it cannot be read within the bound.
std::string read_config_file(const std::string& path);

}  // namespace leanguard::config
