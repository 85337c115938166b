#!/usr/bin/python3
"""What the restarts of a band run rescue, and what a plateau rule would lose.

For every case whose first search found no feasible member, from its /history: which
search (restart) first found one, and, for a rule that stops the restarts once one ends
no better than the best before it (best violation >= best x (1 - eps), the restarts'
shortfall floor taken off), how many of those rescues it would lose and how many
evaluations it would save.

    /usr/bin/python3 restart_plateau.py band.h5
"""
import collections
import sys

import h5py
import numpy as np

FLOOR = 1e6  # generator/manoeuvre/solve.cpp, kShortfallFloor
f = h5py.File(sys.argv[1], "r")
cases = []
for name in sorted(f["cases"].keys()):
    h = f["cases"][name]["history"]
    search = h["search"][()]
    if len(search) == 0 or h["best_feasible"][()][search == 0].any():
        continue
    violation, feasible, evaluations = h["best_violation"][()], h["best_feasible"][()], h["evaluations"][()]
    per = []
    for q in sorted(set(search)):
        i = np.where(search == q)[0]
        v = float(violation[i[-1]])
        per.append((int(q), v - FLOOR if v >= FLOOR else v, bool(feasible[i].any()), int(evaluations[i[-1]])))
    cases.append(per)

first = collections.Counter(next((q for q, _, ok, _ in per if ok), None) for per in cases)
total = sum(per[-1][3] for per in cases)
print(f"{len(cases)} cases without a feasible member after the first search")
print("first feasible in restart:", ", ".join(f"{k}: {first[k]}" for k in sorted(k for k in first if k)), f"; never: {first[None]}")
print(f"their evaluations: {total}")
for eps in (0.0, 0.05, 0.1, 0.3):
    lost = saved = 0
    for per in cases:
        best, stop = per[0][1], None
        for q, v, ok, _ in per[1:]:
            if ok:
                break
            if v >= best * (1 - eps):
                stop = q
                break
            best = min(best, v)
        if stop is None:
            continue
        rescued = next((q for q, _, ok, _ in per if ok), None)
        lost += rescued is not None and rescued > stop
        saved += per[-1][3] - next(e for q, _, _, e in per if q == stop)
    print(f"stop on a plateau, eps {eps}: loses {lost} rescues, saves {saved} evaluations ({100 * saved / total:.0f}%)")
