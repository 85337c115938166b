#!/usr/bin/python3
"""Replay stricter stall rules, once the best is feasible, from a run's histories.

    stall_replay.py RUN.h5 [--fractions 0,0.0005,...] [--stalls 240,120,...]

For every case whose label came from a search that ended feasible, replays the DE
stopping rule generation by generation on /cases/N/history (the best member of every
generation) with an objective-relative stall fraction phi (a decrease counts only if it is
at least phi x the objective) and a feasible stall window W, and reports the objective the
search held when the stricter rule would have stopped it against the one it ended with,
and the generations saved. The stall rule consumes no random numbers and the best never
gets worse, so a stricter rule stops the same search at an earlier generation of the same
history: the replay of the search is exact (not the reference-step re-ranking or polish).
"""
import sys
import h5py
import numpy as np

def arg(name, default):
    return [float(v) for v in sys.argv[sys.argv.index(name) + 1].split(",")] if name in sys.argv else default

fractions = arg("--fractions", [0.0, 2e-4, 5e-4, 1e-3, 2e-3, 5e-3])
stalls = [int(v) for v in arg("--stalls", [240, 180, 120, 90, 60])]
TOL, VFRAC = 1e-9, 0.01

def stop_generation(feas, obj, viol, budget_f, stall_f, phi):
    """Index (within this search's history) at which the rule stops; feasible part only."""
    ref_o, ref_v, ref_f = obj[0], viol[0], feas[0]
    since = 0
    for i in range(1, len(obj)):
        # the check before generation i runs
        if ref_f and since >= stall_f:
            return i - 1
        if ref_f and i - 1 >= budget_f:
            return i - 1
        f, o, v = feas[i], obj[i], viol[i]
        if f != ref_f:
            counted = True
        elif f:
            counted = o + TOL + phi * ref_o < ref_o
        else:
            counted = (v + TOL + VFRAC * ref_v < ref_v) if v < ref_v else (v == ref_v and o + TOL < ref_o)
        if counted:
            ref_o, ref_v, ref_f, since = o, v, f, 0
        else:
            since += 1
    return len(obj) - 1

f = h5py.File(sys.argv[1], "r")
rows = []
for k in f["cases"]:
    g = f["cases"][k]
    ls = g.attrs["label_source"]
    ls = ls.decode() if isinstance(ls, bytes) else ls
    h = g["history"]
    s = h["search"][:]
    feas = h["best_feasible"][:].astype(bool)
    if not feas[s == s.max()][-1] or ls == "full-brake":
        continue
    rows.append((k, s, feas, h["best_objective"][:], h["best_violation"][:]))
print(f"{len(rows)} cases whose last search ended feasible")
last = [(o[s == s.max()]) for _, s, _, o, _ in rows]
lengths = np.array([len(o) - 1 for o in last])
after = np.array([(o[240] - o[-1]) / o[-1] for o in last if len(o) > 241 and o[-1] > 0])
print(f"their last search ran {np.median(lengths):.0f} generations in the median, {int((lengths >= 960).sum())} of them 960 or more;"
      f" the objective fell by {np.median(after)*100:.2f}% in the median after generation 240 (90th percentile {np.percentile(after, 90)*100:.2f}%)")
print("gens saved: of all the generations these cases ran, restarts included; loss: the objective held at the stop against the one the search ended with")
full_gens = sum(len(o) for _, _, _, o, _ in rows)
print(f"{'stall':>5} {'phi':>7} {'gens saved':>10} {'median loss':>11} {'p90 loss':>9} {'max loss':>9} {'cases >1%':>9}")
for W in stalls:
    for phi in fractions:
        saved, losses = 0, []
        for k, s, feas, obj, viol in rows:
            m = s == s.max()  # only the last search can end feasible; earlier ones ran infeasible to their end
            fo, oo, vo = feas[m], obj[m], viol[m]
            i = stop_generation(fo, oo, vo, 10**9, W, phi)
            saved += len(oo) - 1 - i
            losses.append((oo[i] - oo[-1]) / oo[-1] if oo[-1] > 0 else 0.0)
        L = np.array(losses)
        print(f"{W:5d} {phi:7.4f} {saved / full_gens * 100:9.1f}% {np.median(L)*100:10.3f}% {np.percentile(L,90)*100:8.3f}% {L.max()*100:8.3f}% {int((L>0.01).sum()):9d}")
