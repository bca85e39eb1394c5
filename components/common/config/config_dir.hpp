#pragma once
// Where a LeanGuard process finds the shipped configs (node parameters, DDS profiles, vehicles,
// roads, scenarios) when no flag names a file. The one lookup every node and tool uses.

#include <string>

namespace leanguard::config {

// The shipped config folder, in this order (a flag naming a file always wins over all of them):
//  1. $LEANGUARD_CONFIG_DIR when set and not empty (a deployment's own configs, the tests);
//  2. <folder of the running executable>/LEANGUARD_CONFIG_DIR_FROM_BIN, which is
//     <prefix>/share/leanguard for an installed binary (<prefix>/bin/../share/leanguard). The
//     build tree mirrors that layout with a link build/share/leanguard -> the source tree's
//     config/, so only a binary running from a build tree ever reads the source tree, and no
//     path of the build machine is compiled into a binary.
// Not checked for existence: a missing file is reported by whoever opens it, with its path.
std::string config_dir();

}  // namespace leanguard::config
