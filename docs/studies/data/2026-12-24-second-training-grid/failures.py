#!/usr/bin/python3
"""Lists the scenarios of a `swerve replay` file that the optimiser solves and the
fuzzy controller does not, with the controller's outcome and end state, then the
controller's successes among the optimiser's per surface, the brake-only successes it
keeps and the median peak-a_y ratio over the swerves both solve (brake-only failing).

    /usr/bin/python3 failures.py REPLAY.h5
"""
import sys

import h5py
import numpy as np

s = h5py.File(sys.argv[1], "r")["summary"][()]
text = lambda v: v.decode() if isinstance(v, bytes) else str(v)
lost = (s["optimiser_success"] == 1) & (s["fuzzy_success"] == 0)
for r in s[lost]:
    print(f"case {r['case_index']:3d}: {r['speed_kmh']:.0f} km/h {text(r['surface']):4s} "
          f"{r['gap_over_combined']:.2f}x, obstacle {r['obstacle_speed_kmh']:.0f} km/h "
          f"decel {r['obstacle_decel_mps2']:.1f}, offset {r['obstacle_offset_m']:+.1f} m: "
          f"{text(r['fuzzy_outcome'])}, clearance {r['fuzzy_min_clearance_m']:.2f} m, "
          f"end offset {r['fuzzy_final_offset_m']:+.2f} m, end heading {r['fuzzy_final_heading_rad']:+.3f} rad")
for surface in sorted({text(v) for v in s["surface"]}):
    m = np.array([text(v) == surface for v in s["surface"]]) & (s["optimiser_success"] == 1)
    print(f"{surface}: {int((m & (s['fuzzy_success'] == 1)).sum())} of the optimiser's {int(m.sum())}")
brake = s["brake_success"] == 1
print(f"brake-only successes kept: {int((brake & (s['fuzzy_success'] == 1)).sum())} of {int(brake.sum())}")
both = (s["optimiser_success"] == 1) & (s["fuzzy_success"] == 1) & ~brake
ratio = s["fuzzy_peak_ay_mps2"][both] / s["optimiser_peak_ay_mps2"][both]
print(f"swerves both solve: {int(both.sum())}, median peak-a_y ratio {np.median(ratio):.3f}")

# The brake each driver holds once the car's centre of gravity is 7.5 m past the
# obstacle's centre (its rear bumper about 3 m past the obstacle's front), in the
# scenarios the controller loses.
cases = h5py.File(sys.argv[1], "r")["cases"]
for name in sorted(cases):
    g = cases[name]
    if g.attrs["case_index"] not in set(int(i) for i in s["case_index"][lost]):
        continue
    line = []
    for driver in ("fuzzy", "optimiser"):
        t = g[f"{driver}/trajectory"]
        past = t["x_m"][()] > t["obstacle_x_m"][()] + 7.5
        line.append(f"{driver} {np.median(t['brake_n'][()][past]):.0f} N" if past.any() else f"{driver}: never past")
    print(f"case {g.attrs['case_index']}: median brake after passing: " + ", ".join(line))

# The same over every swerve the controller gets right (brake-only failing).
won = set(int(i) for i in s["case_index"][(s["fuzzy_success"] == 1) & ~brake])
held = {"fuzzy": [], "optimiser": []}
for name in cases:
    g = cases[name]
    if int(g.attrs["case_index"]) not in won:
        continue
    for driver, values in held.items():
        t = g[f"{driver}/trajectory"]
        past = t["x_m"][()] > t["obstacle_x_m"][()] + 7.5
        if past.any():
            values.append(np.median(t["brake_n"][()][past]))
for driver, values in held.items():
    q1, q2, q3 = np.percentile(values, [25, 50, 75])
    print(f"{driver}, over the {len(values)} swerves it wins: median brake after passing {q2:.0f} N "
          f"(quartiles {q1:.0f}, {q3:.0f})")
