#!/bin/bash
# The issue-17 comparison (docs/FIDELITY.md): the original MotionBenchMaker's own datasets (the
# Panda's by default) against datasets mbm generates from the same configs, both profiled by one
# tool.
#
#   scripts/fidelity.sh ORIGINALS OUT [SEED] [COMPAT]
#
# ORIGINALS: a folder of the original's datasets, ORIGINALS/<config>_<robot>/{sceneNNNN,requestNNNN}.yaml
#   (VAMP ships them: resources/<robot>/problems.tar.bz2 of github.com/KavrakiLab/vamp, 100 problems
#   each; extract it and pass its problems/ folder). ROBOT (default panda; ur5, fetch) picks the
#   robot: the original's configs/problems/<config>_<robot>.yaml and configs/robots/<robot>.yaml;
#   ROBOT_FILE names another description for both sides (the UR5's names a xacro: pass
#   ../shared/robots/ur5.yaml, its flattened files).
# OUT: where the generated datasets, the profiles and summary.txt go.
# SEED (default 1), COMPAT (default original; mbm or original-code).
# Needs MBM_PACKAGE_PATH to resolve the original's configs (package://motion_bench_maker/...),
# e.g. ../shared/packages; MBM (default build/app/mbm) is the binary; CONFIGS narrows the list;
# GENERATE_ARGS are passed on to mbm generate (e.g. --no-sensed: the objects alone, without the
# sensing --compat original does as the original did). Verification: the compat mode's own time
# (60 s, twice, as the original) for --compat original and original-code, else 10 s; TIMEOUT
# sets another. A dataset or profile already in OUT is
# kept (generation continues it, profiling reuses its runs): remove OUT's profile folder to
# measure again.
set -euo pipefail
[ $# -ge 2 ] || { sed -n 2,23p "$0"; exit 2; }
originals=$1 out=$2 seed=${3:-1} compat=${4:-original}
here=$(cd "$(dirname "$0")/.." && pwd)
mbm=${MBM:-$here/build/app/mbm}
: "${MBM_PACKAGE_PATH:?set MBM_PACKAGE_PATH (e.g. ../shared/packages) to resolve the configs of the original}"
configs=${CONFIGS:-bookshelf_small bookshelf_tall bookshelf_thin box cage table_pick table_under_pick}
pkg=${MBM_PACKAGE_PATH%%:*}
name=${ROBOT:-panda}
robot=${ROBOT_FILE:-$pkg/motion_bench_maker/configs/robots/$name.yaml}
robot_arg=()
[ -z "${ROBOT_FILE:-}" ] || robot_arg=(--robot "$ROBOT_FILE")
timeout_arg=()
case "$compat" in original*) [ -z "${TIMEOUT:-}" ] || timeout_arg=(--timeout "$TIMEOUT") ;; *) timeout_arg=(--timeout "${TIMEOUT:-10}") ;; esac
tag=$compat-s$seed
[ "$name" = panda ] || tag=$name-$tag  # the Panda's folders keep their names
mkdir -p "$out/profile-$tag"
for c in $configs; do
  [ -d "$originals/${c}_$name" ] || { echo "fidelity.sh: $originals/${c}_$name: no such dataset" >&2; exit 2; }
  d=$out/$tag/${c}_$name
  mkdir -p "$(dirname "$d")"
  echo "== $c: generate (--compat $compat --seed $seed), then profile against the original's"
  "$mbm" generate "$pkg/motion_bench_maker/configs/problems/${c}_$name.yaml" --out "$d" --samples 100 \
    --seed "$seed" "${timeout_arg[@]}" --compat "$compat" "${robot_arg[@]}" ${GENERATE_ARGS:-} > "$d.log" 2>&1
  "$mbm" profile "$d" --reference "$originals/${c}_$name" --reference-robot "$robot" --planner RRTConnect \
    --runs 3 --timeout 10 --out "$out/profile-$tag/$c" > "$out/profile-$tag/$c.txt" 2>&1
done
/usr/bin/env python3 - "$out/profile-$tag" $configs <<'EOF' | tee "$out/summary-$tag.txt"
import json, os, sqlite3, sys
root, configs = sys.argv[1], sys.argv[2:]
print("%-17s %23s %23s %23s %13s" % ("config", "distance mbm/orig", "median time mbm/orig", "mean time mbm/orig", "timeouts"))
def timeouts(db):
    return sqlite3.connect(db).execute("select sum(status != 6) from runs").fetchone()[0] or 0
for c in configs:
    p = json.load(open(os.path.join(root, c, "profile.json")))
    d, r = p["datasets"][0], p["reference"]
    m = [x for x in d["measures"] if x["name"] == "start-goal distance"][0]
    dd, rd = d["difficulty"], r["difficulty"]
    print("%-17s %6.2f / %4.2f (%5.3f) %6.3f / %5.3f ms (%4.2fx) %7.1f / %5.1f ms (%5.2fx) %5d / %d" % (
        c, m["median"], m["reference_median"], m["median"] / m["reference_median"],
        dd["time_median"] * 1e3, rd["time_median"] * 1e3, dd["time_median"] / rd["time_median"],
        dd["time_mean"] * 1e3, rd["time_mean"] * 1e3, dd["time_mean"] / rd["time_mean"],
        timeouts(dd["source"]), timeouts(rd["source"])))
EOF
