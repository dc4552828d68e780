#!/usr/bin/env python3
"""The paper's case 1 under resolved acceleration control: the band table, the run's files and
a figure of the end-tip position errors and the vehicle attitude error against time.

Writes OUT/log.csv and OUT/summary.json (the files `uvms run case1 --out OUT` writes) and
OUT/case1_errors.png. Needs matplotlib.

Run:  python3 examples/case1_plot.py [--duration 40] [--out examples_out/case1_plot]
"""

import argparse
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

import uvms  # noqa: E402


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=None,
                        help="run length, s (default: the scenario's, 40 s)")
    parser.add_argument("--out", type=Path, default=Path("examples_out/case1_plot"),
                        help="output directory (default examples_out/case1_plot)")
    args = parser.parse_args()

    overrides = {} if args.duration is None else {"duration": args.duration}
    scenario = uvms.load_scenario("case1", overrides)
    result = uvms.run(scenario)
    print(result.table(), end="")

    log_path, summary_path = result.save(str(args.out))
    print(f"wrote {log_path} and {summary_path}")

    # the log's columns by name (read-only NumPy views)
    t = result["t_s"]
    fig, (ax_tips, ax_att) = plt.subplots(2, 1, sharex=True, figsize=(8, 6))
    for arm in ("R", "L"):
        for axis, style in zip("xyz", ("-", "--", ":")):
            column = f"tip{arm}_err_{axis}_m"
            ax_tips.plot(t, 1000.0 * result[column], style, label=f"{arm} {axis}",
                         color="tab:red" if arm == "R" else "tab:blue")
    ax_tips.set_ylabel("end-tip position error (mm)")
    ax_tips.legend(ncol=2, fontsize="small")
    ax_tips.grid(True, alpha=0.3)
    for angle in ("roll", "pitch", "yaw"):
        ax_att.plot(t, result[f"base_err_{angle}_rad"], label=angle)
    ax_att.set_ylabel("vehicle attitude error (rad)")
    ax_att.set_xlabel("t (s)")
    ax_att.legend(fontsize="small")
    ax_att.grid(True, alpha=0.3)
    fig.suptitle(f"{scenario.name}: {scenario.controller.type}, "
                 f"{'all stated bands met' if result.passed else 'not all stated bands met'}")
    fig.tight_layout()
    figure = args.out / "case1_errors.png"
    fig.savefig(figure, dpi=100)
    print(f"wrote {figure}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
