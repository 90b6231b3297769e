#!/usr/bin/env bash
# The quick start's second command (and what CI runs): installs what mbm needs, builds it
# with warnings as errors, and runs every test. Tests that need ../shared (the real robots
# and the original's problems) skip with a message when it is absent.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh" -DMBM_WERROR=ON -DMBM_BUILD_TESTS=ON
cd "${MBM_BUILD_DIR:-$root/build}"
ctest --output-on-failure -j "${MBM_JOBS:-2}" --timeout 900
