#!/usr/bin/python3
"""The scenarios a rulebase fails where the optimiser succeeds (docs/studies/2026-12-22-dagger-labels.md).

    failures.py REPLAY.h5

REPLAY.h5: written by `swerve replay`. One line per such scenario (its case,
the controller's outcome, clearance, peak a_y against the optimiser's, and
the end state: offset, lateral speed, heading, speed against the
optimiser's), then the count of outcomes.
"""
import collections
import sys

import h5py


def main():
    s = h5py.File(sys.argv[1], "r")["summary"][:]
    count = collections.Counter()
    for i, r in enumerate(s):
        outcome = r["fuzzy_outcome"].decode()
        count[("optimiser succeeds" if r["optimiser_success"] else "optimiser fails", outcome)] += 1
        if r["optimiser_success"] and not r["fuzzy_success"]:
            print(f"{i:3d} {r['surface'].decode():4s} {r['speed_kmh']:4.0f} km/h lead {r['obstacle_speed_kmh']:2.0f} km/h "
                  f"decel {r['obstacle_decel_mps2']:.1f} offset {r['obstacle_offset_m']:+.1f} {r['gap_over_combined']:.2f}x "
                  f"brake-only {'ok' if r['brake_success'] else '--'}: {outcome:11s} clearance {r['fuzzy_min_clearance_m']:+.2f} m "
                  f"a_y {r['fuzzy_peak_ay_mps2']:.1f}/{r['optimiser_peak_ay_mps2']:.1f}; end y {r['fuzzy_final_offset_m']:+.2f} m "
                  f"dy/dt {r['fuzzy_final_lateral_speed_mps']:+.2f} m/s heading {r['fuzzy_final_heading_rad']:+.3f} rad "
                  f"speed {r['fuzzy_final_speed_mps']:.1f}/{r['optimiser_final_speed_mps']:.1f} m/s")
    for key, n in sorted(count.items()):
        print(f"{key[0]}, controller {key[1]}: {n}")


if __name__ == "__main__":
    main()
