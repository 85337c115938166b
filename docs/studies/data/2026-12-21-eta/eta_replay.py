#!/usr/bin/python3
"""Replays a generate run's case times (/timing) on 2 threads, each case to the first
free thread, and prints the ETA's error (ETA printed against the true time left) from
5% to 95% of the cases, for two schemes:

  before: longest expected cost first; ETA = elapsed x cost left / cost done
  now:    generate's run_order() (a hash order, the last fifth longest first) and
          RemainingTime's class prices (surface x search expected), shrunk towards
          the run's price by two mean cases (generator/sweep/eta.hpp)

A slice of a few dozen cases is too small for any ETA: one 30 s case is a tenth of
the run. So it also replays a run of band.toml's size, in which each slice case
stands for REP grid cases of its expected cost and class, each of which takes the
time of a case of that class drawn at random from the slice (seed 0).

    /usr/bin/python3 eta_replay.py RUN.h5|RUN.csv [REP]

With --csv OUT it writes the columns it reads (case_index, surface, braking_suffices,
horizon_s, wall_time_s) to OUT instead, so a run's times can be kept and replayed
without the dataset.
"""
import sys

import h5py
import numpy as np

COLUMNS = ["case_index", "surface", "braking_suffices", "horizon_s", "wall_time_s"]
if sys.argv[1].endswith(".csv"):
    s = t = np.genfromtxt(sys.argv[1], delimiter=",", names=True, dtype=None, encoding="utf-8")
else:
    f = h5py.File(sys.argv[1], "r")
    s, t = f["summary"][()], f["timing"][()]
if len(sys.argv) > 3 and sys.argv[2] == "--csv":
    with open(sys.argv[3], "w") as out:
        out.write(",".join(COLUMNS) + "\n")
        for r, q in zip(s, t):
            sf = r["surface"].decode() if isinstance(r["surface"], bytes) else r["surface"]
            out.write(f"{r['case_index']},{sf},{int(r['braking_suffices'])},{r['horizon_s']!r},{q['wall_time_s']!r}\n")
    sys.exit(0)
rep = int(sys.argv[2]) if len(sys.argv) > 2 else 60
M64 = (1 << 64) - 1


def mix(x):  # SplitMix64's finaliser, as run_order.cpp
    x = (x + 0x9E3779B97F4A7C15) & M64
    x = ((x ^ (x >> 30)) * 0xBF58476D1CE4E5B9) & M64
    x = ((x ^ (x >> 27)) * 0x94D049BB133111EB) & M64
    return x ^ (x >> 31)


surfaces = {b"dry": 0, b"wet": 1, b"snow": 2, b"ice": 3, "dry": 0, "wet": 1, "snow": 2, "ice": 3}
search = ~s["braking_suffices"].astype(bool)
# generate's expected cost: the horizon's steps, a search's budget where one is expected
cost = np.where(search, 1.0, 0.02) * s["horizon_s"]
cls = np.array([2 * surfaces[x] + int(y) for x, y in zip(s["surface"], search)])


def order_before(c, idx):
    return sorted(range(len(c)), key=lambda i: (-c[i], idx[i]))


def order_now(c, idx):
    o = sorted(range(len(c)), key=lambda i: (mix(int(idx[i])), idx[i]))
    m = len(o) - (len(o) + 4) // 5
    return o[:m] + sorted(o[m:], key=lambda i: (-c[i], idx[i]))


def replay(c, k, w, idx, scheme):
    o = order_before(c, idx) if scheme == "before" else order_now(c, idx)
    threads, ends = [0.0, 0.0], []
    for i in o:
        j = int(np.argmin(threads))
        threads[j] += w[i]
        ends.append((threads[j], i))
    ends.sort()
    end, n = ends[-1][0], len(ends)
    left = {q: c[k == q].sum() for q in set(k)}
    cost_done = {q: 0.0 for q in left}
    secs_done = {q: 0.0 for q in left}
    nfin, out, step = 0, [], max(1, n // 400)
    for m, (tt, i) in enumerate(ends[:-1], 1):
        q = k[i]
        left[q] -= c[i]
        cost_done[q] += c[i]
        secs_done[q] += w[i]
        nfin += 1
        if m % step or not 0.05 <= m / n <= 0.95:
            continue
        cd, sd = sum(cost_done.values()), sum(secs_done.values())
        if scheme == "before":
            eta = tt * sum(left.values()) / cd
        else:
            price, prior = sd / cd, 2 * cd / nfin
            est = sum(left[q] * (secs_done[q] + prior * price) / (cost_done[q] + prior) for q in left)
            eta = tt * est / sd
        out.append((m / n, (eta - (end - tt)) / (end - tt)))
    return end, out


def report(label, c, k, w, idx):
    print(label)
    for scheme in ("before", "now"):
        end, out = replay(c, k, w, idx, scheme)
        worst = max(abs(e) for _, e in out)
        within = sum(abs(e) <= 0.2 for _, e in out) / len(out)
        marks = [out[int(j * (len(out) - 1) / 9)] for j in range(10)]
        print(f"  {scheme:6} wall {end:8.0f} s  worst |error| {100 * worst:4.0f}%  within 20%: {100 * within:3.0f}% of the time  "
              + " ".join(f"{100 * q:.0f}%:{100 * e:+.0f}" for q, e in marks))


w = t["wall_time_s"]
report(f"the run itself, {len(w)} cases", cost, cls, w, s["case_index"])
rng = np.random.default_rng(0)
src = np.repeat(np.arange(len(w)), rep)
wb = np.empty(len(src))
for q in set(cls):
    members = np.where(cls == q)[0]
    at = np.where(cls[src] == q)[0]
    wb[at] = w[rng.choice(members, size=len(at))]
report(f"{len(src)} cases, each slice case standing for {rep}", cost[src], cls[src], wb, np.arange(len(src)))
