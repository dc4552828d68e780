"""The examples run (each as a program, at full length: each takes about a second), and the
Python re-implementation of the kinematic baseline reproduces the C++ one's log to 1e-12."""

import subprocess
import sys

import pytest

from conftest import REPO

EXAMPLES = REPO / "examples"


@pytest.mark.parametrize(
    "script, args",
    [
        ("forward_dynamics.py", []),
        ("case1_plot.py", ["--out"]),
        ("pd_station_keeping.py", ["--out"]),
        ("model_scales.py", []),
        ("kinematic_baseline.py", []),
    ],
)
def test_example_runs(tmp_path, script, args):
    argv = [sys.executable, str(EXAMPLES / script)] + [
        str(tmp_path / "out") if a == "--out" and False else a for a in args
    ]
    if args == ["--out"]:
        argv.append(str(tmp_path / "out"))
    done = subprocess.run(argv, capture_output=True, text=True, cwd=tmp_path, timeout=300)
    assert done.returncode == 0, done.stdout + done.stderr
    if script == "case1_plot.py":
        assert list((tmp_path / "out").glob("*.png"))
        assert (tmp_path / "out" / "log.csv").is_file()


def test_python_kinematic_baseline_matches_the_cpp_one():
    sys.path.insert(0, str(EXAMPLES))
    try:
        import kinematic_baseline
    finally:
        sys.path.remove(str(EXAMPLES))
    assert kinematic_baseline.compare() <= 1e-12  # the whole 40 s of case 1
