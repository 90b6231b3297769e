"""The Python module mbm (app/python): loading, batch checks, planning, generation with progress,
benchmarks and results, export, errors as ValueError, and calls from several Python threads at
once (the GIL released). Run by scripts/test.sh: PYTHONPATH=build/python python3 -m pytest tests/python."""
import json
import os
import subprocess
import threading

import numpy as np
import pytest

import mbm

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BOX = os.path.join(ROOT, "datasets", "box_panda")
CONFIG = os.path.join(ROOT, "configs", "problems", "box_panda.yaml")
CLI = os.environ.get("MBM_CLI", os.path.join(ROOT, "build", "app", "mbm"))


def random_states(problem, n, seed=1):
    rng = np.random.default_rng(seed)
    # Around the start, wide enough that many states collide with the box.
    return problem.start + rng.uniform(-1.5, 1.5, size=(n, len(problem.joint_names)))


def test_robot_and_dataset():
    robot = mbm.load_robot("panda")
    assert robot.name == "panda"
    assert "panda_arm" in robot.groups
    assert robot.joint_names("panda_arm")[0] == "panda_joint1"
    problems = mbm.load_dataset(BOX)
    assert [p.name for p in problems] == ["box_panda/0001", "box_panda/0002"]
    p = problems[0]
    assert p.start.shape == (7,) and p.goal.shape == (7,)
    assert p.joint_names == robot.joint_names("panda_arm")


def test_batch_checks_equal_one_state_checks():
    p = mbm.load_dataset(BOX)[0]
    states = random_states(p, 10000)
    batch = p.check(states)
    assert batch.dtype == np.bool_ and batch.shape == (10000,)
    # The CLI's way (isValid, one state at a time) on all 10 000, and one call per state.
    assert np.array_equal(batch, p.check(states, one_at_a_time=True))
    one = np.array([p.check(s)[0] for s in states[:2000]])
    assert np.array_equal(batch[:2000], one)
    assert 0 < batch.sum() < len(batch), "some states free, some colliding"
    assert p.check(p.start)[0] and p.check(p.goal)[0]


def test_checks_agree_with_the_cli():
    """20 states as the start of a request, checked by `mbm check`: its verdict is Python's."""
    p = mbm.load_dataset(BOX)[0]
    states = random_states(p, 20, seed=5)
    verdicts = p.check(states)
    request = open(os.path.join(BOX, "request0001.yaml")).read()
    start_line = [line for line in request.splitlines() if "position:" in line][0]
    names = p.joint_names
    for i, s in enumerate(states):
        # The request's start: the arm's joints set, the fingers as they were.
        values = [float(v) for v in start_line.split("[")[1].split("]")[0].split(",")]
        values[: len(names)] = list(s)
        text = request.replace(start_line, start_line.split("[")[0] + "[" + ", ".join(repr(v) for v in values) + "]")
        path = "/tmp/mbm_py_request_%d_%d.yaml" % (os.getpid(), i)
        with open(path, "w") as f:
            f.write(text)
        r = subprocess.run([CLI, "check", "--robot", "panda", "--scene", os.path.join(BOX, "scene0001.yaml"),
                            "--request", path, "--json"], capture_output=True, text=True)
        os.remove(path)
        assert r.returncode in (0, 1), r.stderr
        start_valid = json.loads(r.stdout)["per_problem"][0]["start_valid"]
        assert start_valid == bool(verdicts[i]), (i, r.stdout)


def test_threads_check_at_once():
    p = mbm.load_dataset(BOX)[0]
    states = random_states(p, 4000, seed=2)
    expected = p.check(states)
    results = [None] * 4

    def work(k):
        results[k] = p.check(states)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for r in results:
        assert np.array_equal(r, expected)


def test_plan():
    p = mbm.load_dataset(BOX)[0]
    r = p.plan("RRTConnect", timeout=10, seed=3)
    assert r["solved"] and r["status"] == "solved"
    path = r["path"]
    assert path.shape[1] == 7 and len(path) >= 2
    assert np.allclose(path[0], p.start) and np.allclose(path[-1], p.goal)
    assert p.check(path).all()


def test_generate_with_progress_benchmark_and_results(tmp_path):
    calls = []
    out = tmp_path / "d"
    s = mbm.generate(CONFIG, str(out), samples=4, seed=2, jobs=2, progress=lambda done, total: calls.append((done, total)))
    assert s["problems"] == 4 and s["failed"] == []
    assert calls and calls[-1] == (4, 4)
    assert (out / "request0004.yaml").exists()
    b = mbm.benchmark(str(out), planners="RRTConnect,BiEST", runs=2, timeout=10, out=str(tmp_path / "b"), jobs=2)
    assert b["runs"] == 4 * 2 * 2
    runs = mbm.read_results(b["database"])
    assert len(runs) == 16
    assert {r["planner"] for r in runs} == {"RRTConnect", "BiEST"}
    assert all(r["solved"] is True for r in runs)
    assert all(isinstance(r["time"], float) for r in runs)


def test_thunder_trained_on_half_a_dataset(tmp_path):
    out = tmp_path / "d"
    mbm.generate(CONFIG, str(out), samples=6, seed=4, jobs=2)
    b = mbm.benchmark(str(out), planners="RRTConnect:experience=thunder", runs=1, timeout=10, out=str(tmp_path / "b"),
                      train="1-3", problems="4-6", jobs=2)
    runs = mbm.read_results(b["database"])
    assert sorted(r["experiment"] for r in runs) == ["d/0004", "d/0005", "d/0006"]
    assert all(r["solved"] and r["experience paths"] > 0 for r in runs)
    assert (tmp_path / "b" / "experience" / "RRTConnect_experience_thunder.trained").read_text() == "d/0001\nd/0002\nd/0003\n"


def test_export(tmp_path):
    out = tmp_path / "box.npz"
    assert mbm.export(BOX, str(out), waypoints=8) == 2
    a = np.load(out)
    assert a["path"].shape == (2, 8, 7)
    p = mbm.load_dataset(BOX)[1]
    assert np.array_equal(a["start"][1], p.start)


def test_bad_input_is_a_value_error():
    with pytest.raises(ValueError, match="neither a file nor a built-in robot"):
        mbm.load_robot("no_such_robot")
    p = mbm.load_dataset(BOX)[0]
    with pytest.raises(ValueError, match="expected 7 joint values per state"):
        p.check(np.zeros((3, 6)))
    with pytest.raises(ValueError, match="no such folder"):
        mbm.load_dataset("/no/such/dataset")
    with pytest.raises(ValueError, match="NoSuchPlanner"):
        p.plan("NoSuchPlanner")
    assert issubclass(mbm.InputError, ValueError)
