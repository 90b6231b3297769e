#!/usr/bin/env bash
# Runs every libFuzzer harness (tests/fuzz/fuzz_*.cpp) for SECONDS each, on corpora seeded from
# tests/data, the built-in configs, assets and datasets. Needs a build configured with
#   CC=clang CXX=clang++ cmake -S . -B build-asan -DMBM_SANITIZE=ON -DMBM_FUZZ=ON ...
# (scripts/sanitize.sh makes one). Usage:
#   scripts/fuzz.sh SECONDS [BUILD_DIR] [HARNESS...]
# Corpora grow in BUILD_DIR/fuzz/corpus/NAME (kept between runs); a crash, a sanitizer report or
# an exception other than InputError is written to BUILD_DIR/fuzz/findings/NAME/ and makes the
# script fail. It prints each harness's executions, and writes BUILD_DIR/fuzz/summary.txt.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:?usage: scripts/fuzz.sh SECONDS [BUILD_DIR] [HARNESS...]}"
build="${2:-$root/build-asan}"
shift $(( $# >= 2 ? 2 : 1 ))
harnesses=("$@")
if [ ${#harnesses[@]} -eq 0 ]; then
  for f in "$build"/tests/fuzz/fuzz_*; do [ -x "$f" ] && harnesses+=("$(basename "$f" | sed 's/^fuzz_//')"); done
fi
if [ ${#harnesses[@]} -eq 0 ]; then
  echo "fuzz.sh: no harnesses in $build/tests/fuzz (configure with -DMBM_FUZZ=ON, clang)" >&2
  exit 2
fi

# Seeds per harness: the real files of that format.
seeds() {
  case "$1" in
    scene) ls "$root"/tests/data/scene/*scene*.yaml "$root"/assets/scenes/*.yaml "$root"/configs/scenes/*/scene*.yaml \
             "$root"/datasets/*/scene0001.yaml ;;
    request) ls "$root"/tests/data/scene/*request*.yaml "$root"/datasets/*/request0001.yaml ;;
    robot_description) ls "$root"/assets/robots/*/*.yaml | grep -v -e spheres -e joint_limits -e kinematics ;;
    urdf) for r in "$root"/assets/robots/*/; do n="$(basename "$r")"; echo "$r$n.urdf|$r$n.srdf"; done ;;
    problem_config) ls "$root"/configs/problems/*.yaml "$root"/datasets/*/config.yaml ;;
    variation) ls "$root"/configs/scenes/*/variation*.yaml ;;
    queries) ls "$root"/configs/scenes/*/*queries*.yaml ;;
    sensors) ls "$root"/configs/scenes/*/sensors*.yaml ;;
    ompl_planning) ls "$root"/configs/ompl/*.yaml ;;
    trajectory) ls "$root"/datasets/*/path0001.yaml ;;
    results) echo "db" ;;
    octomap) echo "octomap" ;;
    pcd) echo "pcd" ;;
  esac
}

out="$build/fuzz"
mkdir -p "$out"

# A sensed scene of the built-in box (mbm sense): its tree (as the octomap harness takes it: a
# flag byte, then the zlib-compressed binary stream) and its point cloud, into corpus $1.
sensed_seed() {
  local tmp hex
  tmp="$(mktemp -d)"
  mkdir "$tmp/d"
  cp "$root"/datasets/box_panda/{config.yaml,scene0001.yaml,request0001.yaml} "$tmp/d/"
  if "$build/app/mbm" sense "$tmp/d" --pointcloud >/dev/null 2>&1; then
    case "$(basename "$1")" in
      octomap)
        hex="$(sed -n 's/^ *data: *\([0-9A-Fa-f]*\)$/\1/p' "$tmp/d/scene_sensed0001.yaml" | head -1)"
        { printf '\003'; printf '%s' "$hex" | perl -ne 'print pack("H*", $_)'; } > "$1/seed_sensed_box" ;;
      pcd) cp "$tmp/d/scene_pcd0001.pcd" "$1/seed_sensed_box" ;;
    esac
  fi
  rm -rf "$tmp"
}

# One harness: seed its corpus (first time), fuzz, write $out/$h.summary; non-zero on a finding.
run_one() {
  local h="$1"
  local bin="$build/tests/fuzz/fuzz_$h"
  local corpus="$out/corpus/$h"
  local findings="$out/findings/$h"
  mkdir -p "$corpus" "$findings"
  if [ -z "$(ls -A "$corpus")" ]; then
    local i=0 s tmp
    while read -r s; do
      i=$((i + 1))
      case "$s" in
        *"|"*) { cat "${s%%|*}"; printf '\0'; cat "${s##*|}"; } > "$corpus/seed$i" ;;  # URDF NUL SRDF
        db) # a results database: a one-problem benchmark of the built-in data
          tmp="$(mktemp -d)"
          mkdir "$tmp/d"
          cp "$root/assets/scenes/box.yaml" "$tmp/d/scene0001.yaml"
          cp "$root/assets/scenes/box_request.yaml" "$tmp/d/request0001.yaml"
          "$build/app/mbm" benchmark "$tmp/d" --robot panda --planners RRTConnect --runs 2 --timeout 1 \
            --out "$tmp/b" >/dev/null 2>&1
          cp "$tmp/b/results.db" "$corpus/seed$i"
          if [ -f "$root/../shared/reference/reference.db" ]; then cp "$root/../shared/reference/reference.db" "$corpus/seed_ompl"; fi
          rm -rf "$tmp" ;;
        octomap) # hand-made streams (flag byte, then the stream as a byte list), and a sensed
          # scene's tree (flag byte 3: binary, zlib hex)
          printf '\001\125\125' > "$corpus/seed_binary_leaves"           # root: 8 occupied leaves
          printf '\001\003\000\125\252' > "$corpus/seed_binary_nested" # child 0 inner: 4 occupied, 4 free
          printf '\000\000\000\200\077\000' > "$corpus/seed_full_leaf"  # log-odds 1.0, no children
          printf '\000\000\000\200\077\001\000\000\000\300\000' > "$corpus/seed_full_child"
          sensed_seed "$corpus" ;;
        pcd)
          printf '# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA ascii\n0 0 0\n1 2 3\n-0.5 0.25 1e-3\n' > "$corpus/seed_ascii"
          printf 'VERSION 0.7\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA binary\n\000\000\200\077\000\000\000\100\000\000\100\100\377\000\000\000' > "$corpus/seed_binary"
          sensed_seed "$corpus" ;;
        *) cp "$s" "$corpus/seed$i" ;;
      esac
    done < <(seeds "$h")
  fi
  local log="$out/$h.log" status execs units
  set +e
  # -timeout: one input taking longer is a finding (a hang); -rss_limit_mb: so is a runaway allocation.
  (cd "$findings" && "$bin" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
     -print_final_stats=1 -artifact_prefix="$findings/" "$corpus" > "$log" 2>&1)
  status=$?
  set -e
  execs="$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)"
  units="$(ls "$corpus" | wc -l)"
  if [ $status -ne 0 ] || [ -n "$(ls -A "$findings")" ]; then
    { echo "fuzz_$h: FINDING (exit $status), see $log and $findings"
      grep -m 5 -E "ERROR|SUMMARY|terminate|uncaught|runtime error" "$log" || true; } > "$out/$h.summary"
    return 1
  fi
  echo "fuzz_$h: ${seconds} s, $execs executions, corpus $units inputs, no findings" > "$out/$h.summary"
}

for h in "${harnesses[@]}"; do
  [ -x "$build/tests/fuzz/fuzz_$h" ] || { echo "fuzz.sh: no harness $build/tests/fuzz/fuzz_$h" >&2; exit 2; }
done
# MBM_JOBS harnesses at a time (default 2).
jobs_max="${MBM_JOBS:-2}"
failed=0
for h in "${harnesses[@]}"; do
  while [ "$(jobs -rp | wc -l)" -ge "$jobs_max" ]; do wait -n || failed=1; done
  run_one "$h" &
done
while [ "$(jobs -rp | wc -l)" -gt 0 ]; do wait -n || failed=1; done
summary="$out/summary.txt"
: > "$summary"
for h in "${harnesses[@]}"; do cat "$out/$h.summary" >> "$summary"; done
cat "$summary"
if grep -q FINDING "$summary"; then failed=1; fi
exit $failed
