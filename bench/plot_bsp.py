#!/usr/bin/python3
"""Plots volfuse_bsp_bench's CSV (bench/run-bsp writes out/bench/bsp.csv) as a PNG after
thesis 002 Figure 4.3: left, mean BSP nodes against the volume count on log-log axes with
a guide line proportional to volumes^3 (the thesis' dense growth); right, the mean build
time (milliseconds, the band reaching up to the slowest scene) against the count, with
issue 3's 20 ms target. One series per placement and plane-selection scheme.

Usage: plot_bsp.py CSV PNG [--note TEXT]   (Debian's python3 with python3-matplotlib)
"""
import argparse
import csv
import sys

import matplotlib

matplotlib.use("Agg")  # no display: write files only
import matplotlib.pyplot as plt  # noqa: E402

COLOURS = {"dense": "tab:red", "sparse": "tab:blue", "enclosed": "tab:green"}
STYLES = {"fast": ("-", "o"), "min-complexity": ("--", "s")}
COLUMNS = ("volumes", "nodes", "ms", "ms_max")  # read_series' lists, one per series
TARGET_MS = 20.0  # issue 3: 16 densely overlapping volumes build in under 20 ms


def read_series(path):
    """{(placement, scheme): {column: [values in count order]}} from the bench's CSV."""
    series = {}
    try:
        with open(path, newline="") as f:
            for line, row in enumerate(csv.DictReader(f), start=2):
                try:
                    key = (row["placement"], row["scheme"])
                    s = series.setdefault(key, {k: [] for k in COLUMNS})
                    s["volumes"].append(int(row["volumes"]))
                    s["nodes"].append(float(row["nodes_mean"]))
                    s["ms"].append(float(row["build_ms_mean"]))
                    s["ms_max"].append(float(row["build_ms_max"]))
                except (KeyError, TypeError, ValueError) as e:
                    sys.exit(f"plot_bsp.py: {path}:{line}: "
                             f"expected volfuse_bsp_bench's columns ({e})")
    except OSError as e:
        sys.exit(f"plot_bsp.py: {path}: {e.strerror}")
    if not series:
        sys.exit(f"plot_bsp.py: {path}: no rows")
    return series


def positive(xs, ys):
    """The points with y > 0 (log axes cannot show the others)."""
    pts = [(x, y) for x, y in zip(xs, ys) if y > 0]
    return [p[0] for p in pts], [p[1] for p in pts]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv")
    ap.add_argument("png")
    ap.add_argument("--note", default="", help="a line under the title (e.g. machine load)")
    args = ap.parse_args()
    series = read_series(args.csv)

    fig, (ax_n, ax_t) = plt.subplots(1, 2, figsize=(12, 5.2), constrained_layout=True)
    for (placement, scheme), s in sorted(series.items()):
        line, marker = STYLES.get(scheme, (":", "^"))
        style = dict(color=COLOURS.get(placement, "tab:gray"), linestyle=line, marker=marker,
                     markersize=4, label=f"{placement}, {scheme}")
        ax_n.plot(*positive(s["volumes"], s["nodes"]), **style)
        ax_t.plot(*positive(s["volumes"], s["ms"]), **style)
        xs = [x for x, y in zip(s["volumes"], s["ms"]) if y > 0]
        lo = [y for y in s["ms"] if y > 0]
        hi = [m for y, m in zip(s["ms"], s["ms_max"]) if y > 0]
        ax_t.fill_between(xs, lo, hi, color=style["color"], alpha=0.12, linewidth=0)

    # The volumes^3 guide, through the densest series' mean nodes at the largest count.
    ref = series.get(("dense", "fast")) or next(iter(series.values()))
    n_max, nodes_max = ref["volumes"][-1], ref["nodes"][-1]
    guide_x = [x for x in range(1, n_max + 1)]
    ax_n.plot(guide_x, [nodes_max * (x / n_max) ** 3 for x in guide_x], color="black",
              linewidth=1, linestyle=":", label="∝ volumes³ (thesis, dense)")
    ax_t.axhline(TARGET_MS, color="black", linewidth=1, linestyle=":",
                 label="20 ms (issue 3 target, 16 dense)")

    for ax in (ax_n, ax_t):
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("volumes")
        ticks = [t for t in (1, 2, 4, 8, 16, 32, 64) if t <= n_max]
        ax.set_xticks(ticks, [str(t) for t in ticks])
        ax.minorticks_off()
        ax.grid(True, which="major", alpha=0.3)
    ax_n.legend(fontsize=8, loc="upper left")
    ax_t.legend(fontsize=8, loc="lower right")  # keeps the 20 ms line clear
    ax_n.set_ylabel("BSP nodes (mean over scenes)")
    ax_n.set_title("(a) tree complexity")
    ax_t.set_ylabel("build time, ms (mean; band up to the slowest scene)")
    ax_t.set_title("(b) build time")
    fig.suptitle("BSP tree against the number of volumes (thesis 002 Figure 4.3)"
                 + (f"\n{args.note}" if args.note else ""), fontsize=11)
    try:
        fig.savefig(args.png, dpi=110)
    except OSError as e:
        sys.exit(f"plot_bsp.py: {args.png}: {e.strerror}")


if __name__ == "__main__":
    main()
