"""Campaign throughput (issue 13): a benchmark, not a test.

1000 runs of case 1 at its defaults (campaigns/robustness/case1_rac_defaults.yaml: seeds 1-1000),
each into a fresh folder, by three routes in one session, interleaved over `--repeats` rounds so
that the machine's drift hits every route alike:

(a) `uvms sweep` as a whole process (`--jobs N`, every core by default);
(b) in-process: uvms.campaign.run(path, jobs=N), the same C++ thread pool (the loop alone, the
    process already started);
(c) Dask: uvms.campaign.run(path, client=...) on a LocalCluster of N worker processes of one
    thread each, started once before the rounds (its start-up is reported apart).

Each route's folder is checked against (a)'s: the same runs.csv byte for byte. Targets of the
issue: (b) at most 15 s on this machine's 2 cores; (c) within 1.25 x of (b).

    python bench/campaign_bench.py [--build DIR] [--campaign FILE] [--repeats N] [--jobs N]
"""

from __future__ import annotations

import argparse
import filecmp
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import uvms

ROOT = Path(__file__).resolve().parent.parent


def machine() -> str:
    cpu = "unknown"
    with open("/proc/cpuinfo") as f:
        for line in f:
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    load = " ".join(f"{x:.2f}" for x in os.getloadavg())
    return f"{cpu}, nproc {os.cpu_count()}, load average {load}; Python {sys.version.split()[0]}"


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--build", default=str(ROOT / "build"), help="the CMake build with uvms")
    p.add_argument("--campaign", default=str(ROOT / "campaigns/robustness/case1_rac_defaults.yaml"))
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    a = p.parse_args()
    from distributed import Client, LocalCluster

    cli = Path(a.build) / "uvms"
    campaign = uvms.campaign.load(a.campaign)
    print(f"# {machine()}")
    print(f"# {campaign.name}: {campaign.runs} runs of {campaign.scenario}, {a.jobs} jobs / workers")
    t0 = time.perf_counter()
    cluster = LocalCluster(n_workers=a.jobs, threads_per_worker=1, processes=True,
                           dashboard_address=None)
    client = Client(cluster)
    # the workers import uvms once, before the timing
    client.run(lambda: __import__("uvms.campaign"))
    print(f"# LocalCluster of {a.jobs} workers started in {time.perf_counter() - t0:.1f} s "
          "(not in the figures below)")
    times: dict[str, list[float]] = {"sweep": [], "threads": [], "dask": []}
    with tempfile.TemporaryDirectory() as tmp:
        for r in range(a.repeats):
            dirs = {k: Path(tmp) / f"{k}{r}" for k in times}
            t = time.perf_counter()
            subprocess.run([str(cli), "sweep", a.campaign, "--out", str(dirs["sweep"]), "--jobs",
                            str(a.jobs), "--quiet"], check=True, stdout=subprocess.DEVNULL)
            times["sweep"].append(time.perf_counter() - t)
            t = time.perf_counter()
            uvms.campaign.run(a.campaign, out=dirs["threads"], jobs=a.jobs)
            times["threads"].append(time.perf_counter() - t)
            t = time.perf_counter()
            uvms.campaign.run(a.campaign, out=dirs["dask"], client=client)
            times["dask"].append(time.perf_counter() - t)
            for k in ("threads", "dask"):
                if not filecmp.cmp(dirs["sweep"] / "runs.csv", dirs[k] / "runs.csv", shallow=False):
                    print(f"error: {k}'s runs.csv differs from uvms sweep's", file=sys.stderr)
                    return 1
            print(f"round {r + 1}: " + ", ".join(f"{k} {v[-1]:.2f} s" for k, v in times.items()),
                  flush=True)
            for d in dirs.values():
                shutil.rmtree(d)
    client.close()
    cluster.close()
    med = {k: statistics.median(v) for k, v in times.items()}
    n = campaign.runs
    print(f"# medians over {a.repeats} rounds, {n} runs each:")
    print(f"(a) uvms sweep, whole process   {med['sweep']:7.2f} s  {1e3 * med['sweep'] / n:6.2f} ms/run")
    print(f"(b) in-process, {a.jobs} threads      {med['threads']:7.2f} s  "
          f"{1e3 * med['threads'] / n:6.2f} ms/run   target <= 15 s")
    print(f"(c) Dask, {a.jobs} worker processes  {med['dask']:7.2f} s  "
          f"{1e3 * med['dask'] / n:6.2f} ms/run   {med['dask'] / med['threads']:.2f} x (b), "
          "target <= 1.25 x")
    return 0


if __name__ == "__main__":
    sys.exit(main())
