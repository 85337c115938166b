"""In how many scenarios of a replay file the controller's friction estimate
(the logged friction feature) rose above the belief it started with, and by
how much. Usage: /usr/bin/python3 estimate_moved.py REPLAY.h5
(REPLAY.h5 from `swerve replay examples/replay/learned.fll grids/GRID.toml -o REPLAY.h5`)."""
import sys

import h5py
import numpy as np

f = h5py.File(sys.argv[1], "r")
moved = 0
for k in f["cases"]:
    c = f["cases"][k]["fuzzy"]["controls"]
    mu, t = c["feature_friction"][:], c["t_s"][:]
    if mu.max() > mu[0]:
        moved += 1
        print(f"case {int(k)}: {mu[0]:g} -> {mu.max():g} (+{100 * (mu.max() / mu[0] - 1):.2f}%), first at t = {t[np.argmax(mu > mu[0])]:.2f} s")
print(f"{len(f['cases'])} scenarios, the estimate rose in {moved}")
