#!/usr/bin/python3
"""Where the learned rulebase's brake comes from (docs/studies/2026-12-22-dagger-labels.md).

    label_brakes.py DATASET.h5 RULES.train.h5 DIR.dagger [OTHER.dagger]

DATASET.h5: the `swerve generate` dataset the fit started from; RULES.train.h5:
a training set written by `swerve fit --dagger`; DIR.dagger: its label
directory. Prints how many swerve labels end with the car stopped, in the
dataset and in iteration 0's re-solves, and the brake fraction of the
training samples by source (0 trajectory, 1 DAgger label) and phase (0 before
the obstacle, 1 alongside, 2 past) where braking alone does not suffice. With
OTHER.dagger, iteration 0's re-solves of both directories side by side (the
same visited states, solved by two settings).
"""
import sys

import h5py
import numpy as np


def main():
    dataset, train, dirs = sys.argv[1], sys.argv[2], sys.argv[3:]
    s = h5py.File(dataset, "r")["summary"][:]
    swerve = (s["braking_suffices"] == 0) & (s["success"] == 1)
    print(f"dataset: {swerve.sum()} successful swerves, {s['stopped'][swerve].sum()} end stopped, "
          f"median final speed {np.median(s['final_speed_mps'][swerve] / (s['speed_kmh'][swerve] / 3.6)):.2f} of the initial")
    for d in dirs:
        a = h5py.File(f"{d}/iteration-0/labels.h5", "r")["summary"][:]
        ok = a["success"] == 1
        print(f"{d} iteration 0: {len(a)} re-solves, {ok.sum()} succeed, {a['stopped'][ok].sum()} of those end stopped, "
              f"mean objective {a['objective'][ok].mean():.4f}, mean final speed {a['final_speed_mps'].mean():.2f} m/s")
    t = h5py.File(train, "r")
    features, source = t["features"][:], t["source"][:]
    brake = t["push_brake_n"][:] / t["output_scales"][:, 1]
    names = [n.decode() if isinstance(n, bytes) else n for n in t.attrs["feature_names"]]
    phase, ratio = features[:, names.index("phase")], features[:, names.index("brake_ratio")]
    for src in np.unique(source):
        for p in (0, 1, 2):
            m = (source == src) & (phase == p) & (ratio >= 1)
            if m.any():
                print(f"source {src} phase {p}: {m.sum():5d} samples, brake fraction mean {brake[m].mean():.3f}, "
                      f"median {np.median(brake[m]):.3f}, quartiles {np.quantile(brake[m], 0.25):.3f}-{np.quantile(brake[m], 0.75):.3f}")


if __name__ == "__main__":
    main()
