#pragma once
// Shared helpers of the road tests: where the data lives, and catching a ConfigError.

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "components/common/config/config_error.hpp"

namespace leanguard::road::testing {

inline std::string source_path(const std::string& relative) {
  return std::string(LEANGUARD_TEST_SOURCE_DIR) + "/" + relative;
}

inline config::ConfigError config_error_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const config::ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a ConfigError";
  return config::ConfigError("", 0, 0, "", "");
}

}  // namespace leanguard::road::testing
