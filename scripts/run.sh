#!/usr/bin/env bash
# The quick start's first command: installs what mbm needs, builds it, and runs the main job
# on built-in data only: generates a dataset of the built-in Panda in the built-in box scene,
# checks it, and benchmarks three planners on it.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
mbm="${MBM_BUILD_DIR:-$root/build}/app/mbm"
out="${MBM_DEMO_DIR:-$root/build/demo}"
rm -rf "$out"
echo "== mbm generate: 20 problems of the built-in box problem config"
"$mbm" generate "$root/configs/problems/box_panda.yaml" --out "$out/box_panda" --samples 20 --seed 1
echo "== mbm check: every start and goal of the dataset"
"$mbm" check --robot panda --dataset "$out/box_panda"
echo "== mbm benchmark: three planners, 3 runs per problem"
"$mbm" benchmark "$out/box_panda" --planners RRTConnectkConfigDefault,BiESTkConfigDefault,KPIECEkConfigDefault \
  --runs 3 --timeout 5 --out "$out/box_panda_results"
echo "== results: $out/box_panda_results (results.db opens in PlannerArena; logs/ for ompl_benchmark_statistics)"
