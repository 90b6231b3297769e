#!/usr/bin/env python3
"""Pools scripts/fidelity.sh runs of several seeds (docs/FIDELITY.md).

    scripts/fidelity-pool.py OUT SEED [SEED ...]   [TAG=original ROBOT=panda in the environment]

OUT is fidelity.sh's output folder; it reads OUT/profile-<tag>-s<SEED>/<config>/profile.json and
the runs' results.db. Per config: the start-goal distance median over every seed's problems,
the planning-time median and mean over every run, the runs without a solution, each against
the original's (whose 100 problems every profile planned again: its runs are pooled too), with
the ratio and, for the mean, the original's 95 % bootstrap interval over its problems (how much
its one dataset pins its mean down). Standard library only.
"""
import json
import os
import random
import sqlite3
import statistics
import sys


def runs(db):
    """Per problem (experiment name), its runs' times (s); unsolved runs count their time too."""
    con = sqlite3.connect(db)
    out = {}
    for name, t, status in con.execute(
            "select e.name, r.time, r.status from runs r join experiments e on r.experimentid = e.id"):
        out.setdefault(name, []).append((t, status))
    return out


def main():
    if len(sys.argv) < 3:
        print(__doc__.strip())
        sys.exit(2)
    root, seeds = sys.argv[1], sys.argv[2:]
    tag = os.environ.get("TAG", "original")
    robot = os.environ.get("ROBOT", "panda")
    prefix = tag if robot == "panda" else robot + "-" + tag
    configs = os.environ.get("CONFIGS", "bookshelf_small bookshelf_tall bookshelf_thin box cage table_pick "
                             "table_under_pick").split()
    rng = random.Random(1)
    print("%-17s %5s %22s %26s %34s %9s" % ("config", "seeds", "distance mbm / orig", "median time mbm / orig",
                                             "mean time mbm / orig [orig 95 %]", "timeouts"))
    for c in configs:
        dist, ref_dist = [], None
        times, ref_times = [], {}
        unsolved = ref_unsolved = 0
        used = 0
        for s in seeds:
            f = os.path.join(root, "profile-%s-s%s" % (prefix, s), c, "profile.json")
            if not os.path.exists(f):
                continue
            used += 1
            p = json.load(open(f))
            d, r = p["datasets"][0], p["reference"]
            dist += [x["joint_distance"] for x in d["per_problem"] if x.get("has_goal", True)]
            if ref_dist is None:
                ref_dist = [x["joint_distance"] for x in r["per_problem"] if x.get("has_goal", True)]
            for name, rs in runs(d["difficulty"]["source"]).items():
                times += [t for t, _ in rs]
                unsolved += sum(1 for _, st in rs if st != 6)
            for name, rs in runs(r["difficulty"]["source"]).items():
                ref_times.setdefault(name, []).extend(t for t, _ in rs)
                ref_unsolved += sum(1 for _, st in rs if st != 6)
        if not used:
            continue
        flat = [t for rs in ref_times.values() for t in rs]
        md, rmd = statistics.median(dist), statistics.median(ref_dist)
        mt, rmt = statistics.median(times), statistics.median(flat)
        mm, rmm = statistics.fmean(times), statistics.fmean(flat)
        # The original's mean over a resample of its problems (each with all its runs).
        per = list(ref_times.values())
        boots = []
        for _ in range(2000):
            pick = [per[rng.randrange(len(per))] for _ in per]
            boots.append(statistics.fmean(t for rs in pick for t in rs))
        boots.sort()
        lo, hi = boots[int(0.025 * len(boots))], boots[int(0.975 * len(boots)) - 1]
        print("%-17s %5d %7.2f / %4.2f (%5.3f) %7.3f / %6.3f ms (%4.2fx) %6.1f / %5.1f ms (%4.2fx) [%.1f, %.1f] %4d / %d"
              % (c, used, md, rmd, md / rmd, mt * 1e3, rmt * 1e3, mt / rmt, mm * 1e3, rmm * 1e3, mm / rmm,
                 lo * 1e3, hi * 1e3, unsolved, ref_unsolved))


if __name__ == "__main__":
    main()
