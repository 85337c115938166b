#!/usr/bin/python3
"""For every swerve of a `swerve replay` file that the controller and the optimiser
both solve (brake-only failing): where each driver's peak lateral acceleration
falls (time and distance to the obstacle's rear), and the ratio of the peaks,
the largest ratios last; then the median ratio by surface and by gap multiple.

    /usr/bin/python3 swerve_peaks.py REPLAY.h5 [ROWS]
"""
import sys

import h5py
import numpy as np

f = h5py.File(sys.argv[1], "r")
rows_shown = int(sys.argv[2]) if len(sys.argv) > 2 else 25
s = f["summary"][()]
text = lambda v: v.decode() if isinstance(v, bytes) else str(v)
by_case = {int(r["case_index"]): r for r in s}
rows = []
for name in f["cases"]:
    g = f["cases"][name]
    r = by_case[int(g.attrs["case_index"])]
    if not (r["optimiser_success"] == 1 and r["fuzzy_success"] == 1 and r["brake_success"] == 0):
        continue
    peaks = []
    for driver in ("fuzzy", "optimiser"):
        t = g[f"{driver}/trajectory"]
        ay = np.abs(t["ay_mps2"][()])
        k = int(np.argmax(ay))
        peaks.append((ay[k], t["t_s"][k], t["x_m"][k] - t["obstacle_x_m"][k]))
    rows.append((peaks[0][0] / peaks[1][0], r, peaks))
rows.sort(key=lambda row: row[0])
for ratio, r, p in rows[-rows_shown:]:
    print(f"case {r['case_index']:3d} {text(r['surface']):4s} {r['speed_kmh']:3.0f} km/h {r['gap_over_combined']:.2f}x: "
          f"ratio {ratio:.2f}; controller {p[0][0]:.2f} m/s^2 at {p[0][1]:.2f} s, {p[0][2]:+.1f} m; "
          f"optimiser {p[1][0]:.2f} at {p[1][1]:.2f} s, {p[1][2]:+.1f} m")
ratio = np.array([row[0] for row in rows])
surface = np.array([text(row[1]["surface"]) for row in rows])
gap = np.array([row[1]["gap_over_combined"] for row in rows])
print(f"median ratio {np.median(ratio):.3f} over {len(rows)} swerves")
for name in ("dry", "wet", "snow", "ice"):
    m = surface == name
    if m.any():
        print(f"  {name}: {m.sum()}, median {np.median(ratio[m]):.3f}")
for lo, hi in ((0, 1.6), (1.6, 2.0), (2.0, 9.0)):
    m = (gap >= lo) & (gap < hi)
    if m.any():
        print(f"  gap {lo}-{hi}x: {m.sum()}, median {np.median(ratio[m]):.3f}")
