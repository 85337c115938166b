"""The swerve peak-a_y ratio (fuzzy over optimiser, where both succeed and
brake-only fails) of a replay file: overall, by surface and by gap multiple.
Usage: /usr/bin/python3 ratio_by_gap.py REPLAY.h5"""
import sys

import h5py
import numpy as np

s = h5py.File(sys.argv[1], "r")["summary"][:]
both = (s["optimiser_success"] == 1) & (s["fuzzy_success"] == 1) & (s["brake_success"] == 0)


def line(label, k):
    r = s["fuzzy_peak_ay_mps2"][k] / s["optimiser_peak_ay_mps2"][k]
    print(label, int(k.sum()), round(float(np.median(r)), 3) if k.sum() else "-")


line("all", both)
for surface in (b"dry", b"wet", b"snow", b"ice"):
    line("  " + surface.decode(), both & (s["surface"] == surface))
gaps = np.round(s["gap_over_combined"], 2)
for g in sorted(set(gaps)):
    line(f"  gap {g}", both & (gaps == g))
