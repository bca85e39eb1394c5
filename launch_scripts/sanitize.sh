#!/usr/bin/env bash
# The unit tests (ctest -L unit) built with AddressSanitizer and UndefinedBehaviorSanitizer
# (launch_scripts/lib/checked_build.sh): a memory error, a leak or undefined behaviour fails
# the test it happens in. Extra arguments go to ctest (for example: -R config).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib/checked_build.sh"

lg_checked_build unit_tests
cd "$LG_CHECKED_BUILD_DIR"
ctest -j2 --output-on-failure --timeout 900 -L unit "$@"
