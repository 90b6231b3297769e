#!/usr/bin/env bash
# The quick start's first command: installs what mbm needs, builds it, and runs the main job
# on built-in data only (the built-in Panda in the built-in box scene).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
mbm="${MBM_BUILD_DIR:-$root/build}/app/mbm"
scenes="$root/assets/scenes"
echo "== mbm check: start and goal of the built-in box problem"
"$mbm" check --robot panda --scene "$scenes/box.yaml" --request "$scenes/box_request.yaml"
echo "== mbm check: 10000 random arm states in the built-in box scene"
"$mbm" check --robot panda --scene "$scenes/box.yaml" --random 10000 --seed 1
