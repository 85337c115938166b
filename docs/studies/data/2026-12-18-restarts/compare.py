#!/usr/bin/python3
"""Two runs of the same grid cases: successes, changed results, CPU and evaluations.

    /usr/bin/python3 compare.py BEFORE.h5 AFTER.h5
"""
import sys

import h5py
import numpy as np

a, b = h5py.File(sys.argv[1], "r"), h5py.File(sys.argv[2], "r")
sa, sb = a["summary"][()], b["summary"][()]
ta = {int(r["case_index"]): r["wall_time_s"] for r in a["timing"][()]}
tb = {int(r["case_index"]): r["wall_time_s"] for r in b["timing"][()]}
print("cases", len(sa), len(sb), "successes", int(sa["success"].sum()), int(sb["success"].sum()))
changed = [(int(x["case_index"]), x["outcome"].decode(), y["outcome"].decode(), x["objective"], y["objective"])
           for x, y in zip(sa, sb) if x["outcome"] != y["outcome"] or (x["success"] and x["objective"] != y["objective"])]
print("changed results", len(changed))
for c in changed:
    print("  case %d: %s -> %s, objective %.6f -> %.6f" % c)
ca = np.array([ta[int(r["case_index"])] for r in sa])
cb = np.array([tb[int(r["case_index"])] for r in sb])
print("case time (one thread): mean %.2f -> %.2f s, median %.2f -> %.2f s" % (ca.mean(), cb.mean(), np.median(ca), np.median(cb)))
print("evaluations a case: mean %.0f -> %.0f" % (sa["evaluations"].mean(), sb["evaluations"].mean()))
