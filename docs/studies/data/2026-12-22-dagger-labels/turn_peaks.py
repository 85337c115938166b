#!/usr/bin/python3
"""How hard the optimiser yaws the car per surface (docs/studies/2026-12-22-dagger-labels.md).

    turn_peaks.py DATASET.h5

Over the successful swerves of a `swerve generate` dataset: the median, per
surface, of each trajectory's peak |turn_ratio| (v r / mu g) and of its peak
|a_y| / mu g. The learned surface's demand label is the turn_ratio peak of
the plan's next push, clipped to [-1, 1].
"""
import sys

import h5py
import numpy as np

FRICTION = {b"dry": 1.0, b"wet": 0.82, b"snow": 0.3, b"ice": 0.1}  # Pacejka D, docs/method.md


def main():
    f = h5py.File(sys.argv[1], "r")
    s = f["summary"][:]
    for surface, mu in FRICTION.items():
        peaks = []
        for i, row in enumerate(s):
            if row["surface"] != surface or not row["success"] or row["braking_suffices"]:
                continue
            g = f[f"cases/{i:06d}/trajectory"]
            turn = g["vx_mps"][:] * g["r_radps"][:] / (mu * 9.81)
            peaks.append((np.abs(turn).max(), np.abs(g["ay_mps2"][:]).max() / (mu * 9.81)))
        if peaks:
            p = np.array(peaks)
            print(f"{surface.decode():5s} {len(p):3d} swerves: peak |turn_ratio| median {np.median(p[:, 0]):.2f}, "
                  f"peak |a_y| / mu g median {np.median(p[:, 1]):.2f}")


if __name__ == "__main__":
    main()
