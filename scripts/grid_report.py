#!/usr/bin/python3
"""What a grid run gave and what it cost: counts by outcome and by winning manoeuvre,
the success map by surface and gap multiple (gap over the combined limit), and the
per-case thread time (/timing's wall_time_s) by outcome, surface and multiple, on ice
with the median horizon and evaluations. Reads a `swerve generate` file, or the
committed parts of a run still going (its OUTPUT.parts/ folder). With -o, also draws
the success map (surface x gap multiple, each cell's solved/total).

    /usr/bin/python3 scripts/grid_report.py band.h5 -o band_success.png
    /usr/bin/python3 scripts/grid_report.py band.h5.parts
"""
import argparse
import collections
import glob
import os
import sys

import h5py
import numpy as np

SURFACES = ("dry", "wet", "snow", "ice")
EDGES = [0, 1.1, 1.2, 1.3, 1.5, 2.0, 3.0, np.inf]


def text(v):
    return v.decode() if isinstance(v, bytes) else str(v)


def load(path):
    """/summary and /timing of a dataset, or of every committed part of a run."""
    files = sorted(glob.glob(os.path.join(path, "part-*.h5"))) if os.path.isdir(path) else [path]
    if not files:
        sys.exit(f"grid_report: {path}: no dataset or committed parts")
    summary, timing = [], []
    for name in files:
        try:
            with h5py.File(name, "r") as f:
                summary.append(f["summary"][()])
                timing.append(f["timing"][()])
        except (OSError, KeyError) as e:
            sys.exit(f"grid_report: {name}: not a swerve dataset with /summary and /timing ({e})")
    return np.concatenate(summary), np.concatenate(timing)


def multiples(s):
    """Each case's gap multiple, rounded to the grid's own steps."""
    return np.round(s["gap_over_combined"], 3)


def print_counts(s):
    print("by outcome: " + ", ".join(f"{k} {v}" for k, v in sorted(collections.Counter(
        text(o) for o in s["outcome"]).items())))
    won = collections.Counter(text(v) for v, ok in zip(s["label_source"], s["success"]) if ok)
    print("successes won by: " + ", ".join(f"{k} {v}" for k, v in sorted(won.items())))


def success_map(s):
    """surfaces x multiples: solved and total counts."""
    surface = np.array([text(v) for v in s["surface"]])
    multiple = multiples(s)
    cols = np.unique(multiple)
    rows = [x for x in SURFACES if (surface == x).any()]
    solved = np.zeros((len(rows), len(cols)), int)
    total = np.zeros_like(solved)
    for i, r in enumerate(rows):
        for j, c in enumerate(cols):
            m = (surface == r) & (multiple == c)
            solved[i, j], total[i, j] = int(s["success"][m].sum()), int(m.sum())
    return rows, cols, solved, total


def print_map(rows, cols, solved, total):
    print("success % by surface (rows) and gap multiple (columns)")
    print("         " + "".join(f"{c:>7.2f}" for c in cols) + "    all")
    for i, r in enumerate(rows):
        cells = "".join(f"{100 * a / b:7.1f}" if b else "      -" for a, b in zip(solved[i], total[i]))
        print(f"  {r:<6} {cells} {100 * solved[i].sum() / total[i].sum():6.1f}")
    cells = "".join(f"{100 * a / b:7.1f}" for a, b in zip(solved.sum(0), total.sum(0)))
    print(f"  {'all':<6} {cells} {100 * solved.sum() / total.sum():6.1f}")


def draw_map(rows, cols, solved, total, path):
    import matplotlib
    matplotlib.use("Agg")
    from matplotlib.figure import Figure
    rate = np.where(total > 0, solved / np.maximum(total, 1), np.nan)
    fig = Figure(figsize=(1.0 + 0.75 * len(cols), 1.2 + 0.6 * len(rows)))
    ax = fig.add_subplot()
    image = ax.imshow(100 * rate, cmap="RdYlGn", vmin=0, vmax=100, aspect="auto")
    for i in range(len(rows)):
        for j in range(len(cols)):
            if total[i, j]:
                ax.text(j, i, f"{solved[i, j]}/{total[i, j]}", ha="center", va="center", fontsize=7)
    ax.set_xticks(range(len(cols)), [f"{c:g}" for c in cols])
    ax.set_yticks(range(len(rows)), rows)
    ax.set_xlabel("gap over the combined brake+steer limit")
    ax.set_title(f"cases solved, {solved.sum()} of {total.sum()}")
    fig.colorbar(image, ax=ax, label="success %")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    print(f"wrote {path}")


def print_time(s, t):
    wall = t["wall_time_s"]
    print(f"time: {wall.sum():.0f} thread-s in all, mean {wall.mean():.2f} s, median {np.median(wall):.2f} s a case")

    def by(label, key):
        print(label)
        groups = collections.defaultdict(list)
        for i in range(len(s)):
            groups[key(i)].append(wall[i])
        for k in sorted(groups):
            v = groups[k]
            print(f"  {k}: {len(v)} cases, mean {np.mean(v):.2f} s, {np.sum(v):.0f} s "
                  f"({100 * np.sum(v) / wall.sum():.0f}%)")

    by("time by outcome", lambda i: text(s["outcome"][i]))
    by("time by surface", lambda i: text(s["surface"][i]))
    multiple = s["gap_over_combined"]
    print("time by gap multiple")
    for lo, hi in zip(EDGES[:-1], EDGES[1:]):
        m = (multiple >= lo) & (multiple < hi)
        if m.any():
            print(f"  [{lo}, {hi}): {m.sum()} cases, {int(s['success'][m].sum())} solved, {wall[m].sum():.0f} s")
    ice = np.array([text(v) == "ice" for v in s["surface"]])
    print("ice by gap multiple")
    for lo, hi in zip(EDGES[:-1], EDGES[1:]):
        m = ice & (multiple >= lo) & (multiple < hi)
        if m.any():
            print(f"  [{lo}, {hi}): {m.sum()} cases, {int(s['success'][m].sum())} solved, {wall[m].sum():.0f} s, "
                  f"median horizon {np.median(s['horizon_s'][m]):.1f} s, "
                  f"evaluations {np.median(s['evaluations'][m]):.0f}")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("path", help="a swerve generate dataset (.h5), or a running grid's OUTPUT.parts folder")
    p.add_argument("-o", "--output", help="draw the success map into this image (.png or .svg)")
    args = p.parse_args()
    s, t = load(args.path)
    print(f"{args.path}: {len(s)} cases, {int(s['success'].sum())} solved ({100 * s['success'].mean():.1f}%)")
    print_counts(s)
    grid = success_map(s)
    print_map(*grid)
    print_time(s, t)
    if args.output:
        draw_map(*grid, args.output)


if __name__ == "__main__":
    main()
