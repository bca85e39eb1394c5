#pragma once
// What every fuzz target holds the code under test to (docs/testing.md, "Fuzzing"). A file
// loader either accepts its input or refuses it with a config::ConfigError that names the file
// and a line and says what is wrong (docs/system.md, "Configuration and bad input"); any other
// exception, a crash, a sanitizer report, a hang or unbounded memory is a finding. A wire
// sample is deserialized as Fast DDS does, then converted and checked as the node that reads it
// does: accepted or dropped (a counter), never anything else (wire_fuzz_support.hpp).

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>

#include "components/common/config/config_error.hpp"

namespace leanguard::fuzz {

inline std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// For a loader that reads a path and resolves the names in it against the file's folder: the
// path `tree`/`own_folder`/fuzz.yaml under the working directory, in a tree whose `linked`
// folders link to those of `config_dir` (the shipped configs), so that the shipped files'
// relative names resolve and mutated ones reach other files, folders and devices as a user's
// typo would.
inline std::filesystem::path config_tree_file(const char* tree, const char* own_folder,
                                              std::initializer_list<const char*> linked,
                                              const std::filesystem::path& config_dir) {
  namespace fs = std::filesystem;
  const fs::path root = fs::current_path() / tree;
  fs::create_directories(root / own_folder);
  for (const char* folder : linked) {
    const fs::path link = root / folder;
    if (!fs::exists(fs::symlink_status(link)))
      fs::create_directory_symlink(config_dir / folder, link);
  }
  return root / own_folder / "fuzz.yaml";
}

inline void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

[[noreturn]] inline void finding(const std::string& what) {
  std::fprintf(stderr, "FINDING: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

inline bool blank(const std::string& text) {
  return text.find_first_not_of(" \t\r\n") == std::string::npos;
}

// Runs `load` on `text`; the only acceptable failure is a located ConfigError (a blank input
// has no line to name).
template <class Load>
void expect_accepted_or_located(const std::string& text, Load&& load) {
  try {
    load();
  } catch (const config::ConfigError& e) {
    if (e.file().empty()) finding(std::string("refusal names no file: ") + e.what());
    if (e.line() < 1 && !blank(text)) finding(std::string("refusal names no line: ") + e.what());
    if (e.reason().empty()) finding(std::string("refusal gives no reason: ") + e.what());
  } catch (const std::exception& e) {
    finding(std::string("a loader threw something other than ConfigError: ") + e.what());
  }
}

}  // namespace leanguard::fuzz
