"""Batch collision checks from Python against the same checks in C++ (issue 20's target: >= 90 %
of the C++ checks per second for batches of 1 000 states). The built-in Panda in
datasets/box_panda/scene0001, random states around the start. Usage:
  PYTHONPATH=build/python /usr/bin/python3 bench/python_checks.py"""
import os
import platform
import time

import numpy as np

import mbm

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
p = mbm.load_dataset(os.path.join(root, "datasets", "box_panda"))[0]
rng = np.random.default_rng(1)
batches = [p.start + rng.uniform(-1.5, 1.5, size=(1000, 7)) for _ in range(20)]
repeats = 20
best_py, best_cpp = float("inf"), float("inf")
for _ in range(5):
    t0 = time.perf_counter()
    for b in batches:
        for _ in range(repeats):
            p.check(b)
    best_py = min(best_py, time.perf_counter() - t0)
    best_cpp = min(best_cpp, sum(p._time_checks(b, repeats) for b in batches))
n = 1000 * len(batches) * repeats
print("states per second: Python %.0f, C++ %.0f; Python / C++ = %.1f %%" % (n / best_py, n / best_cpp, 100 * best_cpp / best_py))
print("machine: %s, %d cores; %s" % (platform.processor() or platform.machine(), os.cpu_count(), time.strftime("%Y-%m-%d")))
