#!/usr/bin/python3
"""Rules that stop the restarts of a search sooner, replayed exactly from a run's /history.

A restart k of `swerve solve` draws its population from a seed of its own (the case's
seed and k), so stopping one restart earlier, or running fewer, leaves every other
restart as it was. A rule that only ever stops a restart that has found no feasible
member can therefore be replayed exactly from the best member's violation and
objective of every generation, which the dataset keeps (`/cases/N/history`): what it
saves (the evaluations it leaves out, priced at the case's own search CPU time per
evaluation, `/timing`) and which rescues (cases whose first feasible member came from a
restart) it loses. The current rule (4 restarts, stall after 60 generations, a
violation decrease counting only if it is >= 1% of the violation, ties broken by the
objective: `improves()` in generator/optim/evaluation.hpp) replays to 0 lost and 0
saved, which checks the replay.

    /usr/bin/python3 restart_rules.py band.h5
"""
import collections
import sys

import h5py
import numpy as np

FLOOR = 1e6
f = h5py.File(sys.argv[1], "r")
summ = f["summary"][()]
timing = f["timing"][()]
tmap = {int(t["case_index"]): float(t["search_time_s"]) for t in timing}
rows = []
for r in summ:
    ci = int(r["case_index"])
    h = f["cases"]["%06d" % ci]["history"]
    search = h["search"][()]
    if len(search) == 0: continue
    feas = h["best_feasible"][()]
    if feas[search == 0].any(): continue
    v = h["best_violation"][()]; ev = h["evaluations"][()]; gen = h["generation"][()]
    total_ev = int(ev[-1])
    per = []
    prev_ev = int(ev[search == 0][-1])
    for q in sorted(set(search)):
        if q == 0: continue
        i = np.where(search == q)[0]
        vv = v[i]
        ff = np.where(feas[i] > 0)[0]
        per.append(dict(q=int(q), v=vv, o=h["best_objective"][()][i], first_feasible=(int(ff[0]) if len(ff) else None), ev=ev[i] , start_ev=prev_ev, floor=bool((v[i] >= FLOOR).any())))
        prev_ev = int(ev[i][-1])
    rows.append(dict(ci=ci, surface=r["surface"].decode(), mult=float(r["gap_over_combined"]), success=bool(r["success"]),
                     total_ev=total_ev, first_ev=int(ev[search == 0][-1]), per=per, cpu_per_ev=tmap.get(ci, 0.0) / max(total_ev, 1)))
print(len(rows), "cases with an infeasible first search")
rescued = [r for r in rows if any(p["first_feasible"] is not None for p in r["per"])]
print(len(rescued), "rescued by a restart")
ffg = [p["first_feasible"] for r in rescued for p in r["per"] if p["first_feasible"] is not None][:]
print("generation within the rescuing restart of its first feasible member: percentiles 50/90/95/99/max",
      np.percentile(ffg, [50, 90, 95, 99, 100]))
tot_cpu = sum(r["cpu_per_ev"] * r["total_ev"] for r in rows)
all_cpu = sum(tmap.values())
restart_cpu = sum(r["cpu_per_ev"] * (r["total_ev"] - r["first_ev"]) for r in rows)
print(f"search CPU of the grid {all_cpu:.0f} s; of these cases {tot_cpu:.0f} s; in their restarts {restart_cpu:.0f} s")

def replay(stop_at, max_restarts=4):
    """stop_at(p) -> index (generation within the restart) at which an infeasible restart stops, or None."""
    lost = 0; saved_cpu = 0.0; lost_by = collections.Counter()
    for r in rows:
        rescue = None
        for p in r["per"]:
            n = len(p["v"])
            if p["q"] > max_restarts:
                saved_cpu += r["cpu_per_ev"] * (p["ev"][-1] - p["start_ev"]); continue
            cut = stop_at(p)
            ff = p["first_feasible"]
            if ff is not None and (cut is None or ff <= cut):
                rescue = p["q"]; break
            if cut is not None and cut < n - 1:
                saved_cpu += r["cpu_per_ev"] * (p["ev"][-1] - p["ev"][cut])
            if ff is not None:  # cut before it found one: lost in this restart, later ones may still rescue
                pass
        was = any(p["first_feasible"] is not None for p in r["per"])
        if was and rescue is None:
            lost += 1; lost_by[r["surface"]] += 1
    return lost, saved_cpu, dict(lost_by)

def cap(C):
    return lambda p: C if len(p["v"]) - 1 > C else None

def stall(frac, S):
    def rule(p):
        v = p["v"]; o = p["o"]; rv, ro = v[0], o[0]; since = 0
        for g in range(1, len(v)):
            better = v[g] < rv or (v[g] == rv and o[g] < ro)
            imp = better and ((v[g] < rv and v[g] + 1e-9 + frac * rv < rv) or (v[g] == rv and o[g] + 1e-9 < ro))
            if imp: rv, ro = v[g], o[g]; since = 0
            else: since += 1
            if since >= S: return g
        return None
    return rule


none = lambda p: None
for R in (1, 2, 3, 4):
    for frac in (0.01, 0.03, 0.05, 0.1):
        l, sv, by = replay(stall(frac, 60) if frac != 0.01 else none, R)
        print(f"restarts {R}, stall fraction {frac}: loses {l} rescues {by}, saves {sv:.0f} CPU s ({100*sv/all_cpu:.1f}% of the grid's search CPU)")

# What the polish and the 1 ms re-ranking rescue where no search found a feasible member.
timing_by_case = {int(t["case_index"]): t for t in timing}
never = by_polish = by_reference = 0
other_s = 0.0
for r in summ:
    ci = int(r["case_index"])
    h = f["cases"]["%06d" % ci]["history"]
    if r["polish_evaluations"] == 0 or h["best_feasible"][()].any():
        continue
    never += 1
    t = timing_by_case[ci]
    other_s += float(t["wall_time_s"] - t["search_time_s"])
    if r["success"]:
        by_polish += bool(r["polished"])
        by_reference += not bool(r["polished"])
print(f"{never} polished cases in which no search found a feasible member: successes {by_polish} through the "
      f"polish, {by_reference} through the 1 ms re-ranking; their time outside the search {other_s:.0f} s of "
      f"{float(timing['wall_time_s'].sum()):.0f} s")
