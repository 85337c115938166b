#!/usr/bin/python3
"""Where a dataset's time goes: wall seconds a case (from /timing) by outcome, by
surface, and by gap multiple (gap over the combined limit) with the successes in each
bin, and on ice by multiple with the median horizon and evaluations. Reads a
`swerve generate` file, or the committed parts of a run still going (its
OUTPUT.parts/ folder).

    /usr/bin/python3 scripts/cost_breakdown.py band.h5
    /usr/bin/python3 scripts/cost_breakdown.py band.h5.parts
"""
import collections
import glob
import os
import sys

import h5py
import numpy as np

path = sys.argv[1]
files = sorted(glob.glob(os.path.join(path, "part-*.h5"))) if os.path.isdir(path) else [path]
if not files:
    sys.exit(f"{path}: no dataset or committed parts")
summary, timing = [], []
for name in files:
    with h5py.File(name, "r") as f:
        summary.append(f["summary"][()])
        timing.append(f["timing"][()])
s, t = np.concatenate(summary), np.concatenate(timing)
wall = t["wall_time_s"]
text = lambda v: v.decode() if isinstance(v, bytes) else str(v)
print(f"{len(s)} cases, {wall.sum():.0f} s in all, mean {wall.mean():.2f} s, median {np.median(wall):.2f} s a case")


def by(label, key):
    print(label)
    groups = collections.defaultdict(list)
    for i in range(len(s)):
        groups[key(i)].append(wall[i])
    for k in sorted(groups):
        v = groups[k]
        print(f"  {k}: {len(v)} cases, mean {np.mean(v):.2f} s, {np.sum(v):.0f} s ({100 * np.sum(v) / wall.sum():.0f}%)")


by("by outcome", lambda i: text(s["outcome"][i]))
by("by surface", lambda i: text(s["surface"][i]))
multiple = s["gap_over_combined"]
edges = [0, 1.1, 1.2, 1.3, 1.5, 2.0, 3.0, np.inf]
print("by gap multiple")
for lo, hi in zip(edges[:-1], edges[1:]):
    m = (multiple >= lo) & (multiple < hi)
    if m.any():
        print(f"  [{lo}, {hi}): {m.sum()} cases, {int(s['success'][m].sum())} solved, {wall[m].sum():.0f} s")
ice = np.array([text(v) == "ice" for v in s["surface"]])
print("ice by gap multiple")
for lo, hi in zip(edges[:-1], edges[1:]):
    m = ice & (multiple >= lo) & (multiple < hi)
    if m.any():
        print(f"  [{lo}, {hi}): {m.sum()} cases, {int(s['success'][m].sum())} solved, {wall[m].sum():.0f} s, "
              f"median horizon {np.median(s['horizon_s'][m]):.1f} s, evaluations {np.median(s['evaluations'][m]):.0f}")
