"""What the Python package costs over the C++ library (issue 12): a benchmark, not a test.

(a) one uvms.forward_dynamics(model, data, state, u) call on the paper's robot from Python, median
    per call, against the C++ figure for the same function (BM_ForwardDynamics of uvms_bench, run
    by this script); u as a float64 NumPy array (no copy) and as a Python list (converted);
(b) case 1 through uvms.run("case1") against the CLI's in-process time (the "N s of computing"
    of `uvms run case1 --quiet`), medians of interleaved runs;
(c) the per-tick overhead of a controller written in Python: case 1 with a Python controller that
    calls the built-in one against the built-in one alone, the difference over the ticks.

    python bench/python_bench.py [--build DIR] [--runs N] [--repeats N]

Targets of the issue: (a) ≤ 1.5 µs per call on this machine; (b) within 10 % of the C++ runner.
The machine's load moves every figure (bench/README.md): the script prints the load average.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time
import timeit
from pathlib import Path

import numpy as np

import uvms

ROOT = Path(__file__).resolve().parent.parent
NSTATES = 64  # as bench/plant_fixture.hpp: random states cycled


def machine() -> str:
    cpu = "unknown"
    with open("/proc/cpuinfo") as f:
        for line in f:
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    load = " ".join(f"{x:.2f}" for x in os.getloadavg())
    return (f"{cpu}, nproc {os.cpu_count()}, load average {load}; "
            f"Python {sys.version.split()[0]}, uvms {uvms.__version__}, NumPy {np.__version__}")


# --- (a) forward dynamics --------------------------------------------------------------------


def random_states(model: uvms.Model, n: int) -> list[tuple[uvms.State, np.ndarray]]:
    """States and inputs drawn as bench/plant_fixture.hpp draws them (another generator)."""
    rng = np.random.default_rng(42)
    out = []
    for _ in range(n):
        s = uvms.State(model)
        s.r0 = 0.5 * rng.uniform(-1, 1, 3)
        q = np.concatenate([[1.0], 0.2 * rng.uniform(-1, 1, 3)])
        s.q0 = q / np.linalg.norm(q)
        s.phi = 3.0 * rng.uniform(-1, 1, model.njoints)
        scale = np.where(np.arange(model.nv) < 6, 0.2, 1.0)
        s.zeta = scale * rng.uniform(-1, 1, model.nv)
        u = np.where(np.arange(model.nv) < 6, 10.0, 1.0) * rng.uniform(-1, 1, model.nv)
        out.append((s, u))
    return out


def per_call_us(stmt, number: int, repeats: int) -> float:
    """Median over `repeats` of the mean time of one call in a loop of `number`, µs."""
    times = timeit.repeat(stmt, number=number, repeat=repeats)
    return statistics.median(times) / number * 1e6


def cpp_forward_dynamics_us(build: Path, repetitions: int) -> float:
    """BM_ForwardDynamics's median real time per call, µs."""
    out = subprocess.run(
        [str(build / "bench" / "uvms_bench"), "--benchmark_filter=^BM_ForwardDynamics$",
         f"--benchmark_repetitions={repetitions}", "--benchmark_report_aggregates_only=true",
         "--benchmark_format=json"],
        check=True, capture_output=True, text=True).stdout
    for b in json.loads(out)["benchmarks"]:
        if b.get("aggregate_name") == "median":
            scale = {"ns": 1e-3, "us": 1.0, "ms": 1e3}[b["time_unit"]]
            return b["real_time"] * scale
    raise RuntimeError("uvms_bench printed no median for BM_ForwardDynamics")


def bench_forward_dynamics(build: Path, repeats: int) -> dict[str, float]:
    model = uvms.load_model("paper_uvms")
    data = uvms.Data(model)
    pairs = random_states(model, NSTATES)
    state, u = pairs[0]
    u_list = u.tolist()
    fd = uvms.forward_dynamics
    number = 20000

    def fixed():
        fd(model, data, state, u)

    def as_list():
        fd(model, data, state, u_list)

    def cycled():
        for s, v in pairs:
            fd(model, data, s, v)

    def empty():
        pass

    cpp_before = cpp_forward_dynamics_us(build, 10)
    r = {
        "fixed": per_call_us(fixed, number, repeats),
        "list": per_call_us(as_list, number, repeats),
        "cycled": per_call_us(cycled, number // NSTATES, repeats) / NSTATES,
        "loop": per_call_us(empty, number, repeats),  # a Python call of an empty function
    }
    cpp_after = cpp_forward_dynamics_us(build, 10)
    r["cpp"] = statistics.median([cpp_before, cpp_after])
    r["cpp_spread"] = abs(cpp_after - cpp_before)
    return r


# --- (b) case 1 against the CLI --------------------------------------------------------------


def cli_seconds(build: Path, out: str) -> float:
    """The CLI's own time for case 1: its last line, "…; N s of computing, …"."""
    text = subprocess.run([str(build / "uvms"), "run", "case1", "--quiet", "--out", out],
                          check=True, capture_output=True, text=True).stdout
    m = re.search(r"([0-9.]+) s of computing", text.strip().splitlines()[-1])
    if m is None:
        raise RuntimeError(f"uvms run printed no computing time: {text[-200:]!r}")
    return float(m.group(1))


def timed(f) -> float:
    t0 = time.perf_counter()
    f()
    return time.perf_counter() - t0


def bench_case1(build: Path, runs: int) -> dict[str, float]:
    scenario = uvms.load_scenario("case1")
    cli, by_name, preloaded, loading = [], [], [], []
    with tempfile.TemporaryDirectory() as out:
        uvms.run(scenario)  # warm up
        cli_seconds(build, out)
        for _ in range(runs):  # interleaved, so that a change of the machine's load hits all
            cli.append(cli_seconds(build, out))
            by_name.append(timed(lambda: uvms.run("case1")))
            preloaded.append(timed(lambda: uvms.run(scenario)))
            loading.append(timed(lambda: uvms.load_scenario("case1")))
    return {"cli": statistics.median(cli), "by_name": statistics.median(by_name),
            "preloaded": statistics.median(preloaded), "loading": statistics.median(loading),
            "cli_min": min(cli), "by_name_min": min(by_name)}


# --- (c) a Python controller's tick ----------------------------------------------------------


class Wrapper(uvms.Controller):
    """The scenario's built-in controller, called from a Python tick."""

    def reset(self, scenario: uvms.Scenario) -> None:
        super().reset(scenario)
        self.inner = scenario.make_controller()
        self.ticks = 0

    def tick(self, k: int, t: float, m: uvms.Measurement) -> uvms.ControlCommand:
        self.ticks += 1
        return self.inner.tick(k, t, m)


def bench_python_tick(runs: int) -> dict[str, float]:
    scenario = uvms.load_scenario("case1")
    reference = np.array(uvms.run(scenario).array)
    w = Wrapper()
    wrapped_log = np.array(uvms.run(scenario, w).array)
    if not np.array_equal(reference, wrapped_log, equal_nan=True):
        raise RuntimeError("the wrapped built-in controller did not reproduce the built-in run")
    builtin, wrapped, diffs = [], [], []
    for _ in range(runs):
        a = timed(lambda: uvms.run(scenario))
        b = timed(lambda: uvms.run(scenario, Wrapper()))
        builtin.append(a)
        wrapped.append(b)
        diffs.append(b - a)
    return {"ticks": w.ticks, "builtin": statistics.median(builtin),
            "wrapped": statistics.median(wrapped), "diff": statistics.median(diffs)}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", type=Path, default=ROOT / "build",
                        help="the CMake build with uvms and bench/uvms_bench (default: build/)")
    parser.add_argument("--runs", type=int, default=15, help="runs of case 1 per figure")
    parser.add_argument("--repeats", type=int, default=41, help="timeit repeats per call figure")
    args = parser.parse_args(argv)

    print("machine:", machine())
    fd = bench_forward_dynamics(args.build, args.repeats)
    c1 = bench_case1(args.build, args.runs)
    pt = bench_python_tick(args.runs)
    print("machine after:", machine())

    rows = [
        ("forward_dynamics, C++ (BM_ForwardDynamics, median)", f"{fd['cpp']:.3f} µs",
         f"the two runs {fd['cpp_spread']:.3f} µs apart"),
        ("forward_dynamics from Python, u a NumPy array", f"{fd['fixed']:.3f} µs",
         f"overhead {fd['fixed'] - fd['cpp']:+.3f} µs; target ≤ 1.5 µs per call"),
        ("  the same over 64 states in turn", f"{fd['cycled']:.3f} µs",
         f"overhead {fd['cycled'] - fd['cpp']:+.3f} µs"),
        ("  u a Python list (converted each call)", f"{fd['list']:.3f} µs",
         f"the conversion {fd['list'] - fd['fixed']:+.3f} µs"),
        ("  (an empty Python function, for scale)", f"{fd['loop']:.3f} µs", ""),
        ("case 1, uvms run (CLI, its computing time)", f"{c1['cli'] * 1e3:.1f} ms",
         f"min {c1['cli_min'] * 1e3:.1f} ms"),
        ('case 1, uvms.run("case1")', f"{c1['by_name'] * 1e3:.1f} ms",
         f"ratio {c1['by_name'] / c1['cli']:.3f} to the CLI (target ≤ 1.10)"),
        ("case 1, uvms.run(scenario), loaded before", f"{c1['preloaded'] * 1e3:.1f} ms",
         f"ratio {c1['preloaded'] / c1['cli']:.3f}"),
        ('  of which uvms.load_scenario("case1")', f"{c1['loading'] * 1e3:.1f} ms", ""),
        ("case 1, built-in controller", f"{pt['builtin'] * 1e3:.1f} ms", ""),
        ("case 1, the same called from a Python tick", f"{pt['wrapped'] * 1e3:.1f} ms",
         f"{pt['diff'] / pt['ticks'] * 1e6:.2f} µs per tick ({pt['ticks']} ticks)"),
    ]
    w0 = max(len(r[0]) for r in rows)
    w1 = max(len(r[1]) for r in rows)
    print()
    for name, value, note in rows:
        print(f"{name:<{w0}}  {value:>{w1}}  {note}")
    print(f"\nmedians: timeit {args.repeats} repeats (a); {args.runs} interleaved runs (b, c)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
