#!/usr/bin/env bash
# Collision-check cost and valid-state share of each built-in robot against its real mesh
# counterpart in ../shared (docs/PERFORMANCE.md, issue 5): the same scene, the same random
# states of the same group (`mbm check --random`). Prints a Markdown table.
#   scripts/builtin-vs-real.sh [STATES]        (default 10000; needs ../shared or $MBM_SHARED)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
shared="${MBM_SHARED:-$root/../shared}"
mbm="${MBM:-$root/build/app/mbm}"
states="${1:-10000}"
export MBM_PACKAGE_PATH="$shared/packages"
configs="$shared/packages/motion_bench_maker/configs/robots"

# robot | real description | scene | group
cases=(
  "panda|$configs/panda.yaml|$shared/problems/box_panda/scene0001.yaml|panda_arm"
  "fetch|$configs/fetch.yaml|$shared/problems/box_fetch/scene0001.yaml|arm_with_torso"
  "ur5|$shared/robots/ur5.yaml|$shared/problems/box_ur5/scene0001.yaml|manipulator"
  "baxter|$shared/robots/baxter.yaml|$shared/problems/bookshelf_tall_both_arms_easy_baxter/scene0001.yaml|both_arms"
  "shadowhand|$configs/shadowhand.yaml|$root/datasets/kitchen_shadowhand/scene0001.yaml|all_fingers"
)

check() {  # robot scene group -> "mean median valid", or nothing when mbm check fails
  local out
  out=$("$mbm" check --robot "$1" --scene "$2" --random "$states" --group "$3" --seed 2 --json 2>/dev/null) || return 0
  python3 -c 'import json,sys; d=json.loads(sys.argv[1]); print(round(d["mean_ns"]), round(d["median_ns"]), d["valid"])' "$out"
}

echo "| robot | scene | group | real meshes (mean / median ns) | built-in (mean / median ns) | speed-up (mean) | valid real / built-in (of $states) |"
echo "|---|---|---|---:|---:|---:|---:|"
for c in "${cases[@]}"; do
  IFS='|' read -r name real scene group <<<"$c"
  if [ ! -e "$scene" ] || [ ! -e "$real" ]; then
    echo "| $name | (missing: $scene or $real) | | | | | |"
    continue
  fi
  read -r rm rmed rv < <(check "$real" "$scene" "$group") || true
  read -r bm bmed bv < <(check "$name" "$scene" "$group") || true
  if [ -z "${rm:-}" ] || [ -z "${bm:-}" ]; then
    echo "| $name | ${scene#"$shared/"} | $group | (mbm check failed: run it by hand) | | | |"
    continue
  fi
  speedup=$(python3 -c "print(f'{$rm / $bm:.1f}×')")
  scene="${scene#"$shared/"}"
  scene="${scene#"$root/"}"
  echo "| $name | $scene | $group | $rm / $rmed | $bm / $bmed | $speedup | $rv / $bv |"
done
