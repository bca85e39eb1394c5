#pragma once
// A node cannot start as configured (flags, profiles, QoS): the node prints it and exits 2.

#include <stdexcept>
#include <string>

namespace leanguard::dds {

class SetupError : public std::runtime_error {
 public:
  explicit SetupError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace leanguard::dds
