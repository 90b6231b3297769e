#!/usr/bin/env bash
# The cluster figures of docs/PERFORMANCE.md ("Cluster"): (1) the merge of 100 shards of a
# 10 000-run benchmark (target <= 10 s); (2) on a one-node Slurm of this machine
# (scripts/slurm-cluster.sh, root), a generation in an array of 4 shards, from submission to the
# merge job's end, against one local `mbm generate -j 2` of the same problems. Usage:
#   scripts/cluster-bench.sh [BUILD_DIR]      (default build/)
# Environment: MBM_BENCH_SLURM_CONFIG (default the built-in cage_panda), MBM_BENCH_SLURM_SAMPLES
# (default 40).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
mbm="$(cd "${1:-$root/build}" && pwd)/app/mbm"
tmp="$(mktemp -d)"
trap '"$root/scripts/slurm-cluster.sh" stop "$tmp/cluster" >/dev/null 2>&1 || true; rm -rf "$tmp"' EXIT
now() { date +%s.%N; }
config="$root/configs/problems/box_panda.yaml"

echo "== merge: 100 shards of a 10 000-run benchmark (10 problems x RRTConnect x 1 000 runs)"
"$mbm" generate "$config" --samples 10 --seed 1 --out "$tmp/d" -j 2 >/dev/null 2>&1
t0=$(now)
for i in $(seq 1 100); do
  "$mbm" benchmark "$tmp/d" --planners RRTConnect --runs 1000 --timeout 5 --no-simplify -j 2 --shard "$i/100" \
    --out "$tmp/b/$i" >/dev/null 2>&1
done
t1=$(now)
echo "  the 100 shards ran in $(awk "BEGIN { printf \"%.2f\", $t1 - $t0 }") s"
t0=$(now)
"$mbm" merge "$tmp/merged" "$tmp"/b/* | tail -1
t1=$(now)
echo "  merge wall time: $(awk "BEGIN { printf \"%.2f\", $t1 - $t0 }") s; results.db $(du -h "$tmp/merged/results.db" | cut -f1)"
t0=$(now)
"$mbm" merge "$tmp/merged" "$tmp"/b/* >/dev/null
t1=$(now)
echo "  merge again (idempotent): $(awk "BEGIN { printf \"%.2f\", $t1 - $t0 }") s"

if [ "$(id -u)" = 0 ] && command -v slurmctld >/dev/null 2>&1; then
  sconfig="${MBM_BENCH_SLURM_CONFIG:-$root/configs/problems/cage_panda.yaml}"
  samples="${MBM_BENCH_SLURM_SAMPLES:-40}"
  echo "== Slurm: $samples problems of $(basename "$sconfig"), an array of 4 shards (1 core each) + merge, against a local -j 2 run"
  "$root/scripts/slurm-cluster.sh" start "$tmp/cluster" >/dev/null
  export SLURM_CONF="$tmp/cluster/slurm.conf"
  t0=$(now)
  "$mbm" generate "$sconfig" --samples "$samples" --seed 2 --out "$tmp/local" -j 2 >/dev/null 2>&1
  t1=$(now)
  local_s=$(awk "BEGIN { printf \"%.2f\", $t1 - $t0 }")
  t0=$(now)
  "$mbm" slurm generate "$sconfig" --samples "$samples" --seed 2 --out "$tmp/array" --array 4 --submit >/dev/null
  until "$mbm" slurm status "$tmp/array" >/dev/null 2>&1; do sleep 0.2; done
  t1=$(now)
  array_s=$(awk "BEGIN { printf \"%.2f\", $t1 - $t0 }")
  diff -r "$tmp/local" "$tmp/array" >/dev/null && same=identical || same=DIFFERENT
  echo "  local -j 2: $local_s s; array of 4 + merge: $array_s s (to mbm slurm status done, polled every 0.2 s); datasets $same"
fi
echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores; $(date -u +%F)"
