#pragma once
// The ConfigError an action throws (a test failure when it throws none), for the config tests'
// location and message checks.
#include <gtest/gtest.h>

#include <functional>

#include "components/common/config/config_error.hpp"

namespace leanguard::config::testing {

inline ConfigError error_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a ConfigError";
  return ConfigError("", 0, 0, "", "");
}

}  // namespace leanguard::config::testing
