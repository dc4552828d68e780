#!/usr/bin/env python3
"""Whole-process cost of a closed-loop run as the number of arms grows (issue 16, deliverable 4).

Builds the paper's robot with 1, 2 and 4 of its three-joint arms (models/paper_uvms.yaml: the
right arm alone; both, as given; both plus a copy of each mounted 0.20 m higher, on the vehicle's
top face), runs case 1's scenario on each with `uvms run` (40 s simulated, the scenario's step and
integrator, RAC with the default gains repeated per arm), and reports per model the wall and user
CPU time per simulated second (hyperfine, no shell between) and the peak resident memory (GNU
time's maximum resident set size).

Each robot is kept in the paper's trim, so that the runs stay in the same regime: the vehicle's
displaced volume changes by each added or removed arm's net weight (10.16 kg against 5.757 L
displaced: 4.403 L per arm), so that the robot stays neutrally buoyant, and its centre of
buoyancy moves in x and y until gravity and buoyancy give no moment at the initial configuration
(from the trim moment `uvms model check` prints; one correction is exact, the moment being linear
in the offset). Nothing else of the paper's robot changes.

Usage: bench/arms_scaling.py [--uvms build/uvms] [--runs 10] [--set KEY=VALUE ...]
(`--set` is passed to `uvms run`, e.g. `--set integrator=etdrk4 --set step=0.025`.)
"""
import argparse
import json
import re
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
ARM_NET_VOLUME = (5.90 + 2.86 + 1.40) / 1000.0 - (7.3042029e-4 + 2.3954644e-3 + 2.6310838e-3)


def arm_blocks(model_text):
    """The model text before the arms, the right and the left arm blocks, and the rest."""
    start = model_text.index("\narms:\n") + len("\narms:\n")
    end = model_text.index("\n# The configuration at which")
    arms = model_text[start:end]
    left_at = arms.index("  - name: left\n")
    return model_text[:start], arms[:left_at], arms[left_at:], model_text[end:]


def raised(block, old, new):
    """A copy of an arm block under new names, its mount 0.20 m higher (z is down in Σ_0)."""
    block = re.sub(rf"\b{old}", new, block)
    return block.replace("xyz: [0.435, 0.15, 0.10]", "xyz: [0.435, 0.15, -0.10]").replace(
        "xyz: [0.435, -0.15, 0.10]", "xyz: [0.435, -0.15, -0.10]")


def model_with_arms(n):
    head, right, left, tail = arm_blocks((ROOT / "models" / "paper_uvms.yaml").read_text())
    arms = {1: [right], 2: [right, left],
            4: [right, left, raised(right, "right", "upper_right"),
                raised(left, "left", "upper_left")]}[n]
    volume = 0.11332606302 + (n - 2) * ARM_NET_VOLUME
    head = head.replace("volume: 0.11332606302", f"volume: {volume:.11f}")
    head = head.replace("name: paper_uvms", f"name: paper_uvms_{n}_arms")
    angles = {1: "[0.0, -100.0, 100.0]", 2: "[0.0, -100.0, 100.0, 0.0, 100.0, -100.0]",
              4: "[0.0, -100.0, 100.0, 0.0, 100.0, -100.0, 0.0, -100.0, 100.0, 0.0, 100.0, "
                 "-100.0]"}[n]
    tail = re.sub(r"joint_angles_deg: \[[^\]]*\]", f"joint_angles_deg: {angles}", tail)
    return head + "".join(arms) + tail, angles


def trimmed(uvms, model_file):
    """Moves the vehicle's centre of buoyancy in x, y until the trim moment vanishes (the moment
    is printed to four digits, so each correction gains about four)."""
    for _ in range(5):
        check = subprocess.run([uvms, "model", "check", str(model_file)], check=True,
                               capture_output=True, text=True).stdout
        if "trimmed               yes" in check:
            return
        moment = re.search(r"trim moment +\[([^\]]*)\]", check).group(1)
        mx, my, _ = (float(v) for v in moment.split(","))
        text = model_file.read_text()
        volume = float(re.search(r"  volume: ([0-9.e-]+)", text).group(1))
        buoyancy = 1000.0 * 9.81 * volume  # N, upward: a CoB offset d gives d × (0, 0, −B)
        cob = re.search(r"center_of_buoyancy: \[([^\]]*)\]   # Σ_0", text)
        x, y, z = (float(v) for v in cob.group(1).split(","))
        x, y = x - my / buoyancy, y + mx / buoyancy
        model_file.write_text(text[:cob.start(1)] + f"{x:.15f}, {y:.15f}, {z}" + text[cob.end(1):])
    raise SystemExit(f"{model_file}: could not trim the robot:\n{check}")


def scenario_for(model_file, angles, n):
    text = (ROOT / "scenarios" / "case1.yaml").read_text()
    text = re.sub(r"^model: .*$", f"model: {model_file}", text, flags=re.M)
    text = re.sub(r"joint_angles_deg: \[[^\]]*\]", f"joint_angles_deg: {angles}", text)
    right = "    right: [-0.2, -0.5, -0.3]\n"
    left = "    left: [-0.2, 0.1, -0.2]\n"
    displacement = {1: right, 2: right + left,
                    4: right + left + right.replace("right", "upper_right") +
                    left.replace("left", "upper_left")}[n]
    text = text.replace(right + left, displacement)
    # the paper's gains are per arm: the defaults repeat them for any number of arms
    text = re.sub(r"    gamma: .*\n|    lambda: .*\n|    task_weights: .*\n", "", text)
    return text


def measure(uvms, scenario, out, runs, sets):
    command = [uvms, "run", str(scenario), "--quiet", "--out", str(out)] + sets
    subprocess.run(command, check=True, capture_output=True)  # once, to fail early
    summary = json.loads((out / "summary.json").read_text())
    export = out.parent / (out.name + "_hyperfine.json")
    subprocess.run(["hyperfine", "-N", "--warmup", "1", "--runs", str(runs), "--export-json",
                    str(export), " ".join(command)], check=True, capture_output=True)
    result = json.loads(export.read_text())["results"][0]
    timed = subprocess.run(["/usr/bin/time", "-v"] + command, check=True, capture_output=True,
                           text=True)
    rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", timed.stderr).group(1))
    return summary, result, rss


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--uvms", default=str(ROOT / "build" / "uvms"))
    parser.add_argument("--runs", type=int, default=10)
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    args = parser.parse_args()
    sets = [x for kv in args.set for x in ("--set", kv)]
    with tempfile.TemporaryDirectory(prefix="uvms_arms_") as tmp:
        tmp = Path(tmp)
        print(f"{'arms':>4} {'DOF':>4} {'wall/sim s':>11} {'± σ':>8} {'user/sim s':>11} "
              f"{'peak RSS':>9}  outcome")
        for n in (1, 2, 4):
            model_text, angles = model_with_arms(n)
            model_file = tmp / f"arms_{n}.yaml"
            model_file.write_text(model_text)
            trimmed(args.uvms, model_file)
            scenario = tmp / f"case1_{n}_arms.yaml"
            scenario.write_text(scenario_for(model_file.name, angles, n))
            summary, result, rss = measure(args.uvms, scenario, tmp / f"out_{n}", args.runs, sets)
            duration = float(summary.get("duration", 40.0))
            dof = 6 + 3 * n
            print(f"{n:>4} {dof:>4} {1e3 * result['mean'] / duration:>8.2f} ms "
                  f"{1e3 * result['stddev'] / duration:>5.2f} ms "
                  f"{1e3 * result['user'] / duration:>8.2f} ms {rss / 1024:>6.1f} MB  "
                  f"{summary['status']['outcome']}", flush=True)


if __name__ == "__main__":
    sys.exit(main())
