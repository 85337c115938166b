#!/usr/bin/python3
"""Replays a generate run's case times (/timing) in generate's order (longest expected
cost first, 2 threads, each case to the first free thread) and prints the ETA error
that weighing the cases left by each cost model would give, from 5% to 65% of the cases.
The "horizon" model is the one generate uses (shard.cpp's case_cost: every case not
beyond the braking limit costs in proportion to its horizon).

    /usr/bin/python3 eta_replay.py RUN.h5
"""
import sys

import h5py
import numpy as np

f = h5py.File(sys.argv[1], "r")
s, t = f["summary"][()], f["timing"][()]
h, w = s["horizon_s"], t["wall_time_s"]
braking = s["braking_suffices"].astype(bool)
passing = np.where(np.isfinite(s["collision_time_s"]), np.minimum(h, s["collision_time_s"] + 1.5), h)


def replay(pred, label):
    order = np.argsort(-pred, kind="stable")
    threads, ends = [0.0, 0.0], []
    for i in order:
        k = int(np.argmin(threads))
        threads[k] += w[i]
        ends.append((threads[k], i))
    ends.sort()
    end, total, done, out = ends[-1][0], pred.sum(), 0.0, []
    for n, (tt, i) in enumerate(ends[:-1], 1):
        done += pred[i]
        eta = tt * (total - done) / done
        out.append((n / len(ends), (eta - (end - tt)) / (end - tt)))
    sel = [(q, e) for q, e in out if 0.05 <= q <= 0.65]
    print(f"{label:28}", " ".join(f"{100 * q:.0f}%:{100 * e:+.0f}" for q, e in sel[:: max(1, len(sel) // 8)]))


replay(np.where(braking, 0.02 * h, h), "horizon (generate's)")
replay(np.where(braking, 0.02 * h, h ** 0.75), "horizon^0.75")
replay(np.where(braking, 0.02 * h, h ** 0.5), "horizon^0.5")
replay(np.where(braking, 0.02 * h, h + passing), "horizon + restarts to passing")
