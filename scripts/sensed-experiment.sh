#!/usr/bin/env bash
# The paper's geometric-versus-sensed experiment (Chamzas et al., RA-L 2022, "Sensed
# representation"): RRTConnect, BiEST and BKPIECE on the geometric and the sensed versions of
# the same problems, for box, bookshelf_small, cage and table_pick with three built-in robots.
# Per dataset: `mbm generate --sensed` (problems valid in both versions, as the original
# makes them), `mbm benchmark` twice (sceneNNNN.yaml, then --sensed), and the cost of one
# collision check in the first problem's scene, geometric and sensed (`mbm check --random`). Writes
# OUT/table.md (success rate and median time side by side, check costs) and prints it.
# Everything is resumable: run the same command again after an interruption.
#
#   scripts/sensed-experiment.sh [--out DIR] [--robots panda,fetch,ur5]
#       [--scenes box,bookshelf_small,cage,table_pick] [--samples N] [--runs R]
#       [--timeout T] [--max-tries M] [-j J]
#
# MBM names the mbm binary (default: build/app/mbm, else mbm on the PATH). Needs sqlite3.
set -euo pipefail

out=experiments/sensed
robots=panda,fetch,ur5
scenes=box,bookshelf_small,cage,table_pick
samples=10
runs=10
timeout=10
max_tries=2000
jobs=$(nproc)
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out=$2; shift 2 ;;
    --robots) robots=$2; shift 2 ;;
    --scenes) scenes=$2; shift 2 ;;
    --samples) samples=$2; shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    --timeout) timeout=$2; shift 2 ;;
    --max-tries) max_tries=$2; shift 2 ;;
    -j) jobs=$2; shift 2 ;;
    -h|--help) sed -n '2,16p' "$0"; exit 0 ;;
    *) echo "sensed-experiment: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done

here=$(cd "$(dirname "$0")/.." && pwd)
mbm=${MBM:-}
if [ -z "$mbm" ]; then
  if [ -x "$here/build/app/mbm" ]; then mbm=$here/build/app/mbm; else mbm=$(command -v mbm || true); fi
fi
[ -n "$mbm" ] && [ -x "$mbm" ] || { echo "sensed-experiment: no mbm binary (build it, or set MBM)" >&2; exit 2; }
command -v sqlite3 >/dev/null || { echo "sensed-experiment: needs sqlite3 (scripts/install-deps.sh)" >&2; exit 2; }
planners=RRTConnect,BiEST,BKPIECE
mkdir -p "$out"

# median of the numbers on stdin (one per line)
median() { sort -g | awk '{v[NR]=$1} END {if (NR==0) print "-"; else if (NR%2) print v[(NR+1)/2]; else print (v[NR/2]+v[NR/2+1])/2}'; }

# benchmark DIR KIND [--sensed]: resumable into DIR/KIND
bench() {
  local dir=$1 kind=$2; shift 2
  local resume=""
  [ -f "$dir/$kind/results.db" ] && resume=--resume
  "$mbm" benchmark "$dir" "$@" --planners "$planners" --runs "$runs" --timeout "$timeout" -j "$jobs" \
    --out "$dir/$kind" $resume >/dev/null
}

# per planner of DB: "success% median_time"
stats() {
  local db=$1 planner=$2
  local rate times
  rate=$(sqlite3 -batch -noheader "$db" "SELECT printf('%.0f', 100.0 * AVG(r.solved)) FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id WHERE p.name LIKE '%$planner%'")
  times=$(sqlite3 -batch -noheader "$db" "SELECT r.time FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id WHERE p.name LIKE '%$planner%'" | median)
  printf '%s%% | %.1f' "$rate" "$(awk -v t="$times" 'BEGIN {print 1000 * t}')"
}

check_ns() {  # mean ns of one full check at random states in a scene
  "$mbm" check --robot "$1" --scene "$2" --random 2000 --seed 1 --json | sed -n 's/.*"mean_ns": \([0-9.e+]*\).*/\1/p'
}

rows=""
checks=""
IFS=, read -ra robot_list <<<"$robots"
IFS=, read -ra scene_list <<<"$scenes"
for scene in "${scene_list[@]}"; do
  for robot in "${robot_list[@]}"; do
    name=${scene}_${robot}
    config=$here/configs/problems/$name.yaml
    [ -f "$config" ] || { echo "sensed-experiment: no built-in config $config" >&2; exit 2; }
    dir=$out/$name
    # Generation once (problems given up on would be given up on again: same seeds).
    if [ ! -f "$dir/.generated-$samples" ]; then
      echo "== $name: generating $samples sensed problems" >&2
      "$mbm" generate "$config" --sensed --samples "$samples" --seed 1 -j "$jobs" --max-tries "$max_tries" \
        --out "$dir" >/dev/null || echo "   (some problems could not be made in $max_tries attempts each)" >&2
      touch "$dir/.generated-$samples"
    fi
    made=$(ls "$dir" | grep -c '^scene_sensed[0-9]*\.yaml$' || true)
    [ "$made" -gt 0 ] || { echo "   no problems; skipped" >&2; continue; }
    echo "   $made problems; benchmarking geometric and sensed" >&2
    bench "$dir" geometric
    bench "$dir" sensed --sensed
    for p in RRTConnect BiEST BKPIECE; do
      rows+="| $name | $made | $p | $(stats "$dir/geometric/results.db" "$p") | $(stats "$dir/sensed/results.db" "$p") |"$'\n'
    done
    first=$(ls "$dir" | grep '^scene_sensed[0-9]*\.yaml$' | sort | head -1 | sed 's/scene_sensed\([0-9]*\)\.yaml/\1/')
    g=$(check_ns "$robot" "$dir/scene$first.yaml")
    s=$(check_ns "$robot" "$dir/scene_sensed$first.yaml")
    checks+=$(awk -v n="$name" -v g="$g" -v s="$s" 'BEGIN {printf "| %s | %.1f | %.1f | %.2f× |", n, g / 1000, s / 1000, s / g}')$'\n'
  done
done

table=$out/table.md
{
  echo "# Geometric vs sensed: $planners, $runs runs of ${timeout} s per problem and planner"
  echo
  echo "Made by \`scripts/sensed-experiment.sh --samples $samples --runs $runs --timeout $timeout\` on $(hostname), $(date -u +%Y-%m-%d), $(nproc) cores."
  echo "Success: runs that found a valid path; median time over all runs (timeouts count at the limit), milliseconds."
  echo
  echo "| dataset | problems | planner | geometric success | geometric median (ms) | sensed success | sensed median (ms) |"
  echo "|---|---|---|---|---|---|---|"
  printf '%s' "$rows"
  echo
  echo "One collision check (forward kinematics and the full check, mean over 2000 random states) in the first problem's scene:"
  echo
  echo "| dataset | geometric (µs) | sensed (µs) | sensed / geometric |"
  echo "|---|---|---|---|"
  printf '%s' "$checks"
} >"$table.tmp"
mv "$table.tmp" "$table"
cat "$table"
