#!/usr/bin/env python3
"""Figures of a campaign folder written by `uvms sweep`: pass rates against the factors.

`uvms plot DIR` calls this script for a campaign folder after it has read and checked the
folder's campaign.json and runs.csv. Every statistic drawn (pass rates, their 95 % Wilson
intervals, the rates per level, bin and cell) is campaign.json's, as `uvms sweep` computed it;
runs.csv gives only the values each run had, for the histograms. This script computes no
statistic of its own: it draws.

campaign_pass_rates: the pass rate of each band and of every band together against each factor
(a panel per factor; bars per band for a campaign without factors). campaign_metrics: the
distribution of each band's metric over the runs, the band marked. campaign_map_<i>: for the
i-th pair of grid factors (campaign.json's grid_maps, from 1), the pass rate of every band per
cell. Figure sizes are fixed (inches at DPI = 100, see SIZES) so that PNG pixel sizes are known;
docs/cli.md lists them. Needs matplotlib (and numpy); nothing else beyond the standard library.
"""

import argparse
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import to_rgb  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.ticker import MaxNLocator, PercentFormatter  # noqa: E402
from matplotlib.transforms import offset_copy  # noqa: E402

# the panel labels and the figure writer (a temporary file, then a rename) are the run figures'
# (uvms_plot.py, beside this script, where uvms plot finds both); imported before this script's
# own rcParams, which then win
from uvms_plot import panel, save  # noqa: E402

DPI = 100
# width, height in inches; × DPI gives the PNG's pixels
SIZES = {
    "campaign_pass_rates": (12.0, 8.0),  # 1200 × 800
    "campaign_metrics": (12.0, 10.0),  # 1200 × 1000
    "campaign_map": (10.0, 8.0),  # 1000 × 800, one per pair of grid factors
}
ALL_COLOR = "k"
BAND_COLORS = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown",
               "tab:pink", "tab:olive", "tab:cyan", "tab:gray"]
MARKERS = ["o", "s", "^", "v", "D", "P", "X", "<", ">", "h"]
PASSED_COLOR = "tab:blue"
FAILED_COLOR = "tab:orange"
UNJUDGED_COLOR = "0.65"
BAND_LINE_COLOR = "tab:red"
HIST_BINS = 30  # a histogram's bins: about this many on a log axis, half as many over the values
LOG_RATIO = 50.0  # a histogram goes to a log x-axis when its values span more than this

plt.rcParams.update({
    "font.size": 10,
    "axes.titlesize": 10.5,
    "axes.labelsize": 10,
    "legend.fontsize": 9,
    "axes.grid": True,
    "grid.alpha": 0.35,
    "lines.linewidth": 1.3,
})


# ---- what campaign.json and runs.csv say -------------------------------------------------------

def band_unit(name):
    """A band's unit: rad for the base attitude, m for positions (as `uvms run` reports them)."""
    return "rad" if "attitude" in name else "m"


def band_title(name):
    """A band's name in words: base_attitude -> base attitude, tipR_position_late -> tip R
    position, late window (the band for t ≥ late_after)."""
    late = name.endswith("_late")
    stem = name[:-len("_late")] if late else name
    if stem.startswith("tip") and stem.endswith("_position") and len(stem) > len("tip_position"):
        words = f"tip {stem[3:-len('_position')]} position"
    else:
        words = stem.replace("_", " ")
    return words + (", late window" if late else "")


def band_label(name, band):
    """The legend entry of a band: its name and its value."""
    return f"{band_title(name)} ≤ {band['band']:g} {band_unit(name)}"


def percent(x):
    """A rate as a percentage with the digits it needs: 100 %, 76.5 %, 0 %."""
    s = f"{100.0 * x:.1f}"
    return (s[:-2] if s.endswith(".0") else s) + " %"


def level_number(text):
    """A grid level's YAML text as a finite number, or None (true, rac, [0, 0, 0])."""
    try:
        x = float(text)
    except ValueError:
        return None
    return x if math.isfinite(x) else None


def campaign_subtitle(stats):
    """The second line of every figure: name, scenario, runs, incompleteness."""
    done, total = stats["runs_done"], stats["runs"]
    runs = f"{done} runs" if stats.get("complete", done == total) else \
        f"{done} of {total} runs (incomplete)"
    return f"campaign {stats['name']} · scenario {stats.get('scenario', '?')} · {runs}"


def read_runs(path, columns):
    """The columns of runs.csv named in `columns`, as lists of its cells (strings), one per run.
    A last line without its newline (a write cut short) is left out, as `uvms sweep` does."""
    cells = {c: [] for c in columns}
    with open(path, newline="") as f:
        header = next(csv.reader([f.readline()]))
        where = {c: header.index(c) for c in columns if c in header}
        for line in f:
            if not line.endswith("\n"):
                break
            row = next(csv.reader([line]))
            if len(row) != len(header):
                continue
            for c, i in where.items():
                cells[c].append(row[i])
    return cells


def finite_numbers(cells):
    """The cells as floats (nan for an empty cell)."""
    return np.array([float(c) if c != "" else math.nan for c in cells], dtype=float)


# ---- pass rates against each factor -------------------------------------------------------------

def series(stats):
    """What the pass-rate panels draw: every band together first, then each band."""
    out = [("all_bands", "every band", ALL_COLOR, "o")]
    for i, (name, band) in enumerate(stats["bands"].items()):
        out.append((name, band_label(name, band), BAND_COLORS[i % len(BAND_COLORS)],
                    MARKERS[(i + 1) % len(MARKERS)]))
    return out


def entry_rate(entry, name):
    """The rate of `name` (all_bands or a band) in a by_factor entry, or None."""
    if name == "all_bands":
        return entry.get("all_bands")
    return entry.get("bands", {}).get(name)


def factor_positions(factor, entries):
    """The x of each entry (a level's value, a level's index, a bin's centre), the x-axis scale
    and the tick labels (categorical levels: not all numbers, not distinct, or a single one)."""
    kind = factor["kind"]
    if kind == "grid":
        values = [level_number(e["level"]) for e in entries]
        numbers = all(v is not None for v in values)
        if len(entries) > 1 and numbers and len(set(values)) == len(values):
            return values, "linear", None
        return list(range(len(entries))), "linear", [e["level"] for e in entries]
    if kind == "log_uniform":
        return [math.sqrt(e["bin"][0] * e["bin"][1]) for e in entries], "log", None
    return [0.5 * (e["bin"][0] + e["bin"][1]) for e in entries], "linear", None


def factor_limits(factor, xs, ticks):
    """The x-axis range: the bounds of a distribution, the levels with a margin."""
    if ticks is not None:
        return -0.5, len(xs) - 0.5
    if factor["kind"] != "grid":
        return tuple(factor["bounds"])
    pad = 0.08 * (max(xs) - min(xs))
    return min(xs) - pad, max(xs) + pad


def axis_fractions(xs, limits, scale):
    """Where each x lies across the axis, 0 at its left end and 1 at its right."""
    lo, hi = limits
    if scale == "log":
        return [(math.log(x) - math.log(lo)) / (math.log(hi) - math.log(lo)) for x in xs]
    return [(x - lo) / (hi - lo) for x in xs]


def factor_description(factor, entries):
    """The panel title's description of a factor: its kind and the runs per level or bin."""
    runs = [e["all_bands"]["runs"] for e in entries]
    if not runs:
        per = ""
    elif min(runs) == max(runs):
        per = f", {runs[0]} runs each"
    else:
        per = f", {min(runs)} to {max(runs)} runs each"
    if factor["kind"] == "grid":
        return f"grid of {len(entries)} level{'s' if len(entries) != 1 else ''}{per}"
    lo, hi = factor["bounds"]
    if factor["kind"] == "normal":
        mean, sd = factor.get("mean", math.nan), factor.get("sd", math.nan)
        what = f"normal (mean {mean:g}, sd {sd:g}) on [{lo:g}, {hi:g}]"
    else:
        what = f"{factor['kind'].replace('_', '-')} on [{lo:g}, {hi:g}]"
    return f"{what}: {len(entries)} bin{'s' if len(entries) != 1 else ''}{per}"


def draw_factor_panel(ax, fig, stats, factor, entries, label, width_pt):
    """One factor's panel; width_pt: about the panel's width in points (for the dodge)."""
    xs, scale, ticks = factor_positions(factor, entries)
    limits = factor_limits(factor, xs, ticks)
    where = sorted(axis_fractions(xs, limits, scale))
    gap = min((b - a for a, b in zip(where, where[1:])), default=1.0)
    draw = series(stats)
    # every band at its x, the bands side by side around it (the first leftmost), over at most
    # half the space to the next x, so that their intervals do not hide one another
    nbands = len(draw) - 1
    offsets = [0] + [k - (nbands + 1) // 2 + (k >= (nbands + 1) // 2) for k in range(nbands)]
    spread = min(5.0, 0.5 * gap * width_pt / max(1, nbands + 1))
    for (name, text, color, marker), slot in zip(draw, offsets):
        pts = [(x, entry_rate(e, name)) for x, e in zip(xs, entries)]
        pts = [(x, r) for x, r in pts if r is not None and r["runs"] > 0]
        if not pts:
            continue
        x = np.array([p[0] for p in pts])
        rate = np.array([p[1]["rate"] for p in pts])
        lo = np.array([p[1]["wilson95"][0] for p in pts])
        hi = np.array([p[1]["wilson95"][1] for p in pts])
        shift = offset_copy(ax.transData, fig=fig, x=slot * spread, y=0, units="points")
        every = name == "all_bands"
        ax.errorbar(x, rate, yerr=[rate - lo, hi - rate], transform=shift, color=color,
                    marker=marker, markersize=6 if every else 4.5, linewidth=2.0 if every else 0.9,
                    alpha=1.0 if every else 0.85, capsize=2.5, elinewidth=1.0,
                    zorder=3 if every else 2, clip_on=False, label=text)
    ax.set_xscale(scale)
    ax.set_xlim(*limits)
    if ticks is not None:
        ax.set_xticks(xs, ticks)
        ax.grid(False, axis="x")
    elif factor["kind"] != "grid":
        ax.grid(False, axis="x")
        for e in entries:  # the bins the rates are counted in
            ax.axvline(e["bin"][0], color="0.85", linewidth=0.8, zorder=0)
        ax.axvline(entries[-1]["bin"][1], color="0.85", linewidth=0.8, zorder=0)
    elif gap * width_pt > 45:  # a tick at each level where their labels fit
        ax.set_xticks(xs, [e["level"] for e in entries])
    else:
        ax.set_xticks(xs, minor=True)
    ax.set_ylim(-0.03, 1.03)
    ax.set_yticks(np.linspace(0.0, 1.0, 6))
    ax.yaxis.set_major_formatter(PercentFormatter(1.0, decimals=0))
    where_x = "bin centres" if factor["kind"] != "grid" else "levels"
    ax.set_xlabel(f"{factor['key']} ({where_x})")
    ax.set_ylabel("pass rate (95 % Wilson interval)")
    ax.set_title(f"{label} {factor['key']}\n{factor_description(factor, entries)}", loc="left")


def draw_band_bars(ax, stats):
    """A campaign without factors: each band's rate (and every band's) as a bar."""
    draw = series(stats)
    rates = [stats["all_bands"]] + [stats["bands"][name] for name, *_ in draw[1:]]
    x = np.arange(len(draw))
    rate = np.array([r["rate"] for r in rates])
    lo = np.array([r["wilson95"][0] for r in rates])
    hi = np.array([r["wilson95"][1] for r in rates])
    ax.bar(x, rate, color=[d[2] for d in draw], alpha=0.8, width=0.6)
    ax.errorbar(x, rate, yerr=[rate - lo, hi - rate], fmt="none", ecolor="k", capsize=5)
    for xi, r, h in zip(x, rates, hi):
        ax.text(xi, min(h, 1.0) + 0.015, f"{r['passed']}/{r['runs']}", ha="center", va="bottom",
                fontsize=9)
    ax.set_xticks(x, [d[1].replace(" ≤ ", "\n≤ ") for d in draw])
    ax.set_xlim(-0.6, len(draw) - 0.4)
    ax.set_ylim(0.0, 1.08)
    ax.set_yticks(np.linspace(0.0, 1.0, 6))
    ax.yaxis.set_major_formatter(PercentFormatter(1.0, decimals=0))
    ax.grid(False, axis="x")
    ax.set_ylabel("pass rate (95 % Wilson interval)")
    ax.set_title(f"{panel(0)} pass rate of each band over the seeds (the campaign has no factor)",
                 loc="left")


def plot_pass_rates(stats, out_dir, prefix, fmt):
    factors = stats["factors"]
    fig = plt.figure(figsize=SIZES["campaign_pass_rates"], dpi=DPI, layout="constrained")
    if not factors:
        draw_band_bars(fig.add_subplot(1, 1, 1), stats)
    else:
        n = len(factors)
        ncols = 1 if n == 1 else 2 if n <= 4 else 3
        nrows = math.ceil(n / ncols)
        # the panels, then the legend in a row of its own below them
        grid = fig.add_gridspec(nrows + 1, ncols, height_ratios=[1.0] * nrows + [0.1 * nrows])
        width_pt = 72.0 * SIZES["campaign_pass_rates"][0] * 0.85 / ncols
        for k, factor in enumerate(factors):
            ax = fig.add_subplot(grid[k // ncols, k % ncols])
            draw_factor_panel(ax, fig, stats, factor, stats["by_factor"].get(factor["key"], []),
                              panel(k), width_pt)
        legend_ax = fig.add_subplot(grid[nrows, :])
        legend_ax.axis("off")
        handles = [Line2D([], [], color=c, marker=m, linewidth=2.0 if name == "all_bands" else 1.0,
                          label=t) for name, t, c, m in series(stats)]
        legend_ax.legend(handles=handles, loc="center", ncol=min(4, len(handles)),
                         title="pass rate of", framealpha=0.9, borderaxespad=0.0)
    fig.suptitle(f"Pass rates with their 95 % Wilson intervals\n{campaign_subtitle(stats)}")
    save(fig, out_dir, prefix, "campaign_pass_rates", fmt)


# ---- the distribution of each band's metric ----------------------------------------------------

def histogram_bins(values, band):
    """Bin edges for a band's histogram and whether the x-axis is logarithmic: about HIST_BINS
    bins with the band on an edge, so that each bar holds only passes or only failures; from 0,
    or log-spaced when the values span more than LOG_RATIO times (runs far off their band)."""
    top = max(float(values.max()), band)
    positive = values[values > 0]
    low = min(float(positive.min()), band) if positive.size else band
    if positive.size and band > 0 and top / low > LOG_RATIO:
        lo, hi = math.log(low / 1.1), math.log(top * 1.1)
        width = (hi - lo) / HIST_BINS
        start = math.log(band) - math.ceil((math.log(band) - lo) / width) * width
        count = math.ceil((hi - start) / width)
        return np.exp(start + width * np.arange(count + 1)), True
    # linear: about HIST_BINS / 2 bins over the values' spread, none narrower than 1/120 of the
    # axis, edges on multiples of the width from 0
    bottom, highest = float(values.min()), float(values.max())
    width = 2.0 * (highest - bottom) / HIST_BINS if highest > bottom else top / HIST_BINS
    width = max(width, top / 120.0) if top > 0 else 1.0
    if band > 0 and band >= width:
        width = band / math.ceil(band / width)
    first = math.floor(bottom / width)
    last = max(math.ceil(top / width), first + 1)
    return width * np.arange(first, last + 1), False


def draw_metric_panel(ax, name, band, runs, label):
    """One band's panel: the histogram of its metric, passes and failures stacked, the band."""
    unit = band_unit(name)
    values = finite_numbers(runs[band["metric"]])
    diverged = np.array([c == "1" for c in runs["diverged"]], dtype=bool)
    verdict = np.array(runs["pass_" + name])
    finite = np.isfinite(values)
    drawn = finite & ~diverged
    n_div = int(diverged.sum())
    n_nonfinite = int((~finite & ~diverged).sum())
    groups = [("passed", PASSED_COLOR, drawn & (verdict == "1")),
              ("failed", FAILED_COLOR, drawn & (verdict == "0")),
              ("not judged", UNJUDGED_COLOR, drawn & (verdict == ""))]
    groups = [g for g in groups if g[2].any()]
    log = False
    if drawn.any():
        edges, log = histogram_bins(values[drawn], band["band"])
        ax.hist([values[g[2]] for g in groups], bins=edges, stacked=True,
                color=[g[1] for g in groups], label=[f"{g[0]} ({int(g[2].sum())})" for g in groups],
                edgecolor="white", linewidth=0.4 if len(edges) < 60 else 0.0)
        if log:
            ax.set_xscale("log")
            ax.set_xlim(edges[0], edges[-1])
        else:
            ax.set_xlim(0.0, 1.04 * max(edges[-1], band["band"]))
    else:
        ax.text(0.5, 0.5, "no finite value to draw", transform=ax.transAxes, ha="center",
                va="center", color="0.4")
        ax.set_xlim(0.0, 2.0 * band["band"] if band["band"] > 0 else 1.0)
    ax.axvline(band["band"], color=BAND_LINE_COLOR, linestyle="--", linewidth=1.6)
    # the band's label beside its line, on the side with more room
    left, right = ax.get_xlim()
    at = (math.log(band["band"] / left) / math.log(right / left) if log
          else (band["band"] - left) / (right - left))
    side = "left" if at < 0.7 else "right"  # the text's side of the line
    text = f"band\n{band['band']:g} {unit}"
    ax.annotate(text, (band["band"], 0.98), xycoords=ax.get_xaxis_transform(),
                xytext=(3 if side == "left" else -3, 0), textcoords="offset points",
                color=BAND_LINE_COLOR, ha=side, va="top", fontsize=9, multialignment=side)
    ax.set_ylim(0.0, 1.4 * max(ax.get_ylim()[1] / 1.05, 1.0))  # room for the legend above
    ax.yaxis.set_major_locator(MaxNLocator(integer=True))
    ax.grid(False, axis="x")
    window = "t ≥ late_after" if name.endswith("_late") else "the whole run"
    ax.set_xlabel(f"largest error over the axes, {window} ({unit})"
                  + (", log scale" if log else ""))
    ax.set_ylabel("runs")
    lo, hi = band["wilson95"]
    ax.set_title(f"{label} {band_title(name)} ≤ {band['band']:g} {unit}\n"
                 f"{band['passed']}/{band['runs']} passed: {percent(band['rate'])}, "
                 f"95 % CI {percent(lo)} to {percent(hi)}\n"
                 f"drawn: {int(drawn.sum())} runs; not drawn: {n_div} diverged, "
                 f"{n_nonfinite} with no finite value", loc="left")
    if groups:
        ax.legend(loc="best", framealpha=0.9)


def plot_metrics(stats, runs, out_dir, prefix, fmt):
    bands = list(stats["bands"].items())
    n = max(1, len(bands))
    ncols = 1 if n == 1 else 2 if n <= 6 else 3
    nrows = math.ceil(n / ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=SIZES["campaign_metrics"], dpi=DPI,
                             squeeze=False, layout="constrained")
    for k, (name, band) in enumerate(bands):
        draw_metric_panel(axes.flat[k], name, band, runs, panel(k))
    for k in range(len(bands), nrows * ncols):
        axes.flat[k].axis("off")
    if not bands:
        axes.flat[0].text(0.5, 0.5, "the scenario states no band", ha="center", va="center")
    fig.suptitle(f"Each band's metric over the runs, the band dashed\n{campaign_subtitle(stats)}")
    save(fig, out_dir, prefix, "campaign_metrics", fmt)


# ---- a map of the pass rate per pair of grid factors -------------------------------------------

def text_color(rgb):
    """Black or white, whichever reads on a cell of colour rgb."""
    r, g, b = to_rgb(rgb)
    return "k" if 0.299 * r + 0.587 * g + 0.114 * b > 0.5 else "w"


def plot_map(stats, grid_map, i, out_dir, prefix, fmt):
    key_a, key_b = grid_map["factors"]
    factors = {f["key"]: f for f in stats["factors"]}
    levels_a, levels_b = factors[key_a]["levels"], factors[key_b]["levels"]
    cells = grid_map["cells"]
    rate = np.full((len(levels_a), len(levels_b)), np.nan)
    for a, row in enumerate(cells):
        for b, cell in enumerate(row):
            if cell["all_bands"]["runs"] > 0:
                rate[a, b] = cell["all_bands"]["rate"]
    fig, ax = plt.subplots(figsize=SIZES["campaign_map"], dpi=DPI, layout="constrained")
    cmap = plt.get_cmap("RdYlGn").copy()
    cmap.set_bad("0.85")
    image = ax.imshow(np.ma.masked_invalid(rate), cmap=cmap, vmin=0.0, vmax=1.0, origin="lower",
                      aspect="auto", interpolation="nearest")
    # each cell's text: rate, k/n and interval, or fewer lines where cells are small; the font
    # as large as the cells (about 540 × 470 points of axes) let it be, at most 11 points
    cell_w = 540.0 / len(levels_b)
    cell_h = 470.0 / len(levels_a)
    for lines, chars in ((3, 16), (2, 8), (1, 7)):
        size = min(11.0, cell_h / (1.35 * lines), cell_w / (0.62 * chars))
        if size >= 7.0:
            break
    size = max(size, 5.0)
    for a, row in enumerate(cells):
        for b, cell in enumerate(row):
            r = cell["all_bands"]
            if r["runs"] == 0:
                ax.text(b, a, "no runs", ha="center", va="center", fontsize=size, color="0.3")
                continue
            lo, hi = r["wilson95"]
            text = [percent(r["rate"]), f"{r['passed']}/{r['runs']}",
                    f"[{percent(lo)}, {percent(hi)}]"]
            ax.text(b, a, "\n".join(text[:lines]), ha="center", va="center", fontsize=size,
                    color=text_color(cmap(r["rate"])))
    ax.set_xticks(range(len(levels_b)), levels_b)
    ax.set_yticks(range(len(levels_a)), levels_a)
    ax.set_xticks(np.arange(len(levels_b) + 1) - 0.5, minor=True)
    ax.set_yticks(np.arange(len(levels_a) + 1) - 0.5, minor=True)
    ax.grid(False)
    ax.grid(True, which="minor", color="w", linewidth=2.0)
    ax.tick_params(which="minor", length=0)
    ax.set_xlabel(key_b)
    ax.set_ylabel(key_a)
    shown = ["the pass rate of every band", "passed/runs", "[95 % Wilson interval]"][:lines]
    ax.set_title("each cell: " + ", ".join(shown), loc="left")
    bar = fig.colorbar(image, ax=ax, shrink=0.9, format=PercentFormatter(1.0, decimals=0))
    bar.set_label("pass rate, every band")
    fig.suptitle(f"Pass rate of every band: {key_a} × {key_b}\n{campaign_subtitle(stats)}")
    save(fig, out_dir, prefix, f"campaign_map_{i}", fmt)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dir", metavar="DIR", help="a campaign folder written by `uvms sweep`")
    parser.add_argument("--out", help="output directory (default DIR)")
    parser.add_argument("--format", default="png", choices=["png", "pdf", "svg"])
    parser.add_argument("--prefix", default="", help="prefix of the figure file names")
    args = parser.parse_args(argv)
    only_dots = args.prefix != "" and args.prefix.strip(".") == ""
    if args.prefix != os.path.basename(args.prefix) or "\0" in args.prefix or only_dots:
        sys.exit(f"uvms_campaign_plot.py: --prefix {args.prefix!r} must be a plain file-name "
                 "prefix (no directory separator, not only dots)")
    out = args.out or args.dir

    with open(os.path.join(args.dir, "campaign.json")) as f:
        stats = json.load(f)
    columns = ["diverged"]
    for name, band in stats["bands"].items():
        columns += [band["metric"], "pass_" + name]
    runs = read_runs(os.path.join(args.dir, "runs.csv"), columns)
    os.makedirs(out, exist_ok=True)
    plot_pass_rates(stats, out, args.prefix, args.format)
    plot_metrics(stats, runs, out, args.prefix, args.format)
    for i, grid_map in enumerate(stats.get("grid_maps", []), start=1):
        plot_map(stats, grid_map, i, out, args.prefix, args.format)


if __name__ == "__main__":
    try:
        main(sys.argv[1:])
    except Exception as e:  # one line, not a traceback, unless asked for
        if os.environ.get("UVMS_PLOT_DEBUG"):
            raise
        sys.exit(f"uvms_campaign_plot.py: error: {type(e).__name__}: {e} "
                 "(UVMS_PLOT_DEBUG=1 shows the traceback)")
