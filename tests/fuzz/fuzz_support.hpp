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
#include <string>

#include "components/common/config/config_error.hpp"

namespace leanguard::fuzz {

inline std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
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
