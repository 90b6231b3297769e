#!/usr/bin/env bash
# The quick start's first command: installs what mbm needs, builds it, and runs `mbm demo`,
# which uses built-in data only: it generates 10 problems of the built-in Panda in the built-in
# box scene, benchmarks three planners on them, reports the results (an HTML page with plots)
# and prints where they are.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
mbm="${MBM_BUILD_DIR:-$root/build}/app/mbm"
out="${MBM_DEMO_DIR:-$root/build/demo}"
"$mbm" demo --out "$out"
echo "== more: $mbm suite list; $mbm suite generate --robots panda --samples 10 --out datasets (README.md)"
echo "== a picture: $mbm render datasets/box_panda --problem 1 --out box.png; the editor: $mbm editor configs/problems/box_panda.yaml"
