#!/usr/bin/python3
"""The controller's minimum clearance over the swerves (the optimiser succeeding,
brake-only failing) of two `swerve replay` files of the same grid: median and 10th
percentile, the scenarios whose outcome differs, and the dry and wet swerves at 1.3x or less.

    /usr/bin/python3 clearance.py BEFORE.h5 AFTER.h5
"""
import sys

import h5py
import numpy as np

a = h5py.File(sys.argv[1], "r")["summary"][()]
b = h5py.File(sys.argv[2], "r")["summary"][()]
text = lambda v: v.decode() if isinstance(v, bytes) else str(v)
swerve = (a["brake_success"] == 0) & (a["optimiser_success"] == 1)
ca, cb = a["fuzzy_min_clearance_m"][swerve], b["fuzzy_min_clearance_m"][swerve]
print(f"{swerve.sum()} swerves: median {np.median(ca):.3f} -> {np.median(cb):.3f} m, "
      f"10th percentile {np.percentile(ca, 10):.3f} -> {np.percentile(cb, 10):.3f} m")
for ra, rb in zip(a, b):
    if ra["fuzzy_success"] != rb["fuzzy_success"]:
        print(f"  case {ra['case_index']}: {text(ra['surface'])} {ra['speed_kmh']:.0f} km/h {ra['gap_over_combined']:.2f}x: "
              f"{text(ra['fuzzy_outcome'])} -> {text(rb['fuzzy_outcome'])}")
high = swerve & np.array([text(v) in ("dry", "wet") for v in a["surface"]])
for i in np.where(a["gap_over_combined"][high] <= 1.3 + 1e-9)[0]:
    ra, rb = a[high][i], b[high][i]
    print(f"  case {ra['case_index']}: {text(ra['surface'])} {ra['speed_kmh']:.0f} km/h {ra['gap_over_combined']:.2f}x: "
          f"clearance {ra['fuzzy_min_clearance_m']:.2f} -> {rb['fuzzy_min_clearance_m']:.2f} m ({text(rb['fuzzy_outcome'])})")
