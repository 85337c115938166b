#!/usr/bin/python3
"""Restarts per case of a swerve dataset (schema 4: history/search).

    /usr/bin/python3 restarts.py DATA.h5

For each case whose first search found no feasible member: the first search's
least violation, how many searches ran and which (if any) found a feasible
member. Ends with the counts the restart bound is chosen from.
"""
import sys

import h5py
import numpy as np

f = h5py.File(sys.argv[1], "r")
rescued, unrescued = [], []
for row in f["summary"][()]:
    i = int(row["case_index"])
    h = f[f"cases/{i:06d}/history"]
    search, feasible, violation = h["search"][()], h["best_feasible"][()], h["best_violation"][()]
    first = np.where(search == 0)[0][-1]
    if feasible[first]:
        continue
    found = search[feasible.astype(bool)]
    line = (f"case {i:5d} {row['surface'].decode():>4} {row['speed_kmh']:5.0f} km/h {row['gap_over_combined']:.2f}x: "
            f"first search missed by {violation[first]:.3f}, {int(search.max()) + 1} searches, "
            f"{'feasible at restart %d' % found[0] if len(found) else 'none feasible'}, "
            f"label {row['outcome'].decode()}")
    print(line)
    (rescued if len(found) else unrescued).append(violation[first])
print(f"first search infeasible: {len(rescued) + len(unrescued)}; rescued by a restart: {len(rescued)}"
      f" (first violations up to {max(rescued) if rescued else float('nan'):.3f});"
      f" not rescued: {len(unrescued)}, of which {sum(v > 5 for v in unrescued)} missed by more than 5")
