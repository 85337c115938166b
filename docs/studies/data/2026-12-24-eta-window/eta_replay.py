#!/usr/bin/python3
"""Replays a generate run's case times on 2 threads (each case to the first free thread,
in generate's run_order()) and prints the ETA's error (ETA printed against the true time
left) from 5% to 95% of the cases, for two ways of turning the expected thread-seconds
left (RemainingTime's class prices, generator/sweep/eta.hpp) into wall time:

  run:     ETA = elapsed x seconds left / seconds done (the scheme of 2026-12-21)
  window:  ETA = seconds left / the rate, in priced thread-seconds per wall second, of
           the cases finished in the last max(W, F x elapsed) seconds (generate's
           scheme since 2026-12-24: W = 1200 s, F = 1/4)

    /usr/bin/python3 eta_replay.py RUN.h5|RUN.csv [--window W ...] [--fraction F]
                                  [--steady N] [--rep R]

The replay prices the cases at their wall times (generate prices them at their CPU
times, which the dataset does not keep).

--steady N: the first N cases of the run order were computed by an earlier, slower
session (band.h5: 5,128, with other work on the machine); their times are scaled by the
ratio of their class's median time in the later session to that in the earlier one, as
if the machine had been as fast throughout.

--rep R: a run R times the size, in which each case stands for R cases of its class
and cost, each taking the time of a random finished case of its class (seed 0): a
slice's times replayed at band.toml's size, on a machine of steady speed.

--window gives the windows to compare (default 300 600 1200 1800 s). A stop of the
process (kill -STOP) is not replayed: generate's clock leaves it out (active_clock.hpp).
Cases that took over 300 s are given their
class's median time: they were in flight during a pause of the real run.
"""
import argparse

import h5py
import numpy as np

ap = argparse.ArgumentParser()
ap.add_argument("run")
ap.add_argument("--window", type=float, nargs="+", default=[300, 600, 1200, 1800])
ap.add_argument("--steady", type=int, metavar="N")
ap.add_argument("--rep", type=int, metavar="R")
ap.add_argument("--fraction", type=float, default=0.25)
a = ap.parse_args()
if a.run.endswith(".csv"):
    s = t = np.genfromtxt(a.run, delimiter=",", names=True, dtype=None, encoding="utf-8")
else:
    f = h5py.File(a.run, "r")
    s, t = f["summary"][()], f["timing"][()]
M64 = (1 << 64) - 1


def mix(x):  # SplitMix64's finaliser, as run_order.cpp
    x = (x + 0x9E3779B97F4A7C15) & M64
    x = ((x ^ (x >> 30)) * 0xBF58476D1CE4E5B9) & M64
    x = ((x ^ (x >> 27)) * 0x94D049BB133111EB) & M64
    return x ^ (x >> 31)


surfaces = {b"dry": 0, b"wet": 1, b"snow": 2, b"ice": 3, "dry": 0, "wet": 1, "snow": 2, "ice": 3}
search = ~s["braking_suffices"].astype(bool)
cost = np.where(search, 1.0, 0.02) * s["horizon_s"]  # in proportion to case_cost()'s steps
cls = np.array([2 * surfaces[x] + int(y) for x, y in zip(s["surface"], search)])
w, idx = t["wall_time_s"].copy(), s["case_index"]
n = len(w)
if a.rep:
    rng = np.random.default_rng(0)
    src = np.repeat(np.arange(n), a.rep)
    wb = np.empty(len(src))
    for q in set(cls):
        members = np.where(cls == q)[0]
        at = np.where(cls[src] == q)[0]
        wb[at] = w[rng.choice(members, size=len(at))]
    cost, cls, w, idx = cost[src], cls[src], wb, np.arange(len(src))
    n = len(w)
# A case in flight while the run was stopped (kill -STOP) took the pause too: band.h5's
# six cases of 740-900 s (three pauses, two threads). They get their class's median
# time.
paused = w > 300.0
for i in np.where(paused)[0]:
    w[i] = np.median(w[(cls == cls[i]) & ~paused])

o = sorted(range(n), key=lambda i: (mix(int(idx[i])), idx[i]))
m = n - (n + 4) // 5
o = o[:m] + sorted(o[m:], key=lambda i: (-cost[i], idx[i]))
if a.steady:
    early = np.zeros(n, bool)
    early[o[: a.steady]] = True
    for q in set(cls):
        e, l = early & (cls == q), ~early & (cls == q)
        if e.any() and l.any():
            w[e] *= np.median(w[l]) / np.median(w[e])
threads, ends = [0.0, 0.0], []
for i in o:
    j = int(np.argmin(threads))
    threads[j] += w[i]
    ends.append((threads[j], i))
ends.sort()
end = ends[-1][0]


E = np.array([e for e, _ in ends])
order_done = np.array([i for _, i in ends])
classes = sorted(set(cls))
# cost finished by each class up to the k-th end, for the window's sums
cum = {q: np.concatenate([[0.0], np.cumsum(np.where(cls[order_done] == q, cost[order_done], 0.0))]) for q in classes}


def run(window):
    left = {q: cost[cls == q].sum() for q in set(cls)}
    cd = {q: 0.0 for q in left}
    sd = {q: 0.0 for q in left}
    out, step = [], max(1, n // 400)
    for k, (tt, i) in enumerate(ends[:-1], 1):
        q = cls[i]
        left[q] -= cost[i]
        cd[q] += cost[i]
        sd[q] += w[i]
        if k % step or not 0.05 <= k / n <= 0.95:
            continue
        c, sec = sum(cd.values()), sum(sd.values())
        price, prior = sec / c, 2 * c / k
        p = {q: (sd[q] + prior * price) / (cd[q] + prior) for q in left}
        est = sum(left[q] * p[q] for q in left)
        if window is None:
            eta = tt * est / sec
        else:
            wi = max(window, a.fraction * tt)
            first = int(np.searchsorted(E, tt - wi))
            span = min(wi, tt)
            eta = est * span / sum(p[q] * (cum[q][k] - cum[q][first]) for q in classes)
        out.append((k / n, (eta - (end - tt)) / (end - tt)))
    return out


print(f"{n} cases, wall {end:.0f} s, window max(W, {a.fraction:g} x elapsed)")
for window in [None] + a.window:
    out = run(window)
    worst = max(abs(e) for _, e in out)
    within = sum(abs(e) <= 0.2 for _, e in out) / len(out)
    marks = [out[int(j * (len(out) - 1) / 9)] for j in range(10)]
    label = "run" if window is None else f"window {window:.0f} s"
    print(f"  {label:14} worst |error| {100 * worst:4.0f}%  within 20%: {100 * within:3.0f}% of the time  "
          + " ".join(f"{100 * q:.0f}%:{100 * e:+.0f}" for q, e in marks))
