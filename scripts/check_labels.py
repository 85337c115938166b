#!/usr/bin/env python3
"""Counts, over every case of the given swerve datasets (files, or directories of them such
as a replay's optimiser cache), the results that a baseline beats: a baseline that succeeds
where the result fails, or succeeds with a smaller objective. Prints that count and the
label sources; exits 1 if any result is beaten.

    scripts/check_labels.py train.h5 heldout.optimiser-cache/
"""
import collections
import glob
import os
import sys

import h5py

BASELINES = ("full_brake", "steer_only", "brake_then_steer")


def files(args):
    for a in args:
        if os.path.isdir(a):
            yield from sorted(glob.glob(os.path.join(a, "*.h5")))
        else:
            yield a


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    cases = beaten = 0
    sources = collections.Counter()
    for path in files(sys.argv[1:]):
        with h5py.File(path, "r") as f:
            for row in f["summary"][()]:
                cases += 1
                ok = row["success"] == 1
                sources[row["label_source"].decode() + ("+polished" if row["polished"] else "")] += 1
                for b in BASELINES:
                    if row[b + "_success"] == 1 and (not ok or row["objective"] > row[b + "_objective"]):
                        beaten += 1
                        print(f"{path}: case {row['case_index']}: beaten by {b}")
                        break
    print(f"{cases} cases; results beaten by a baseline: {beaten}; label sources: "
          + ", ".join(f"{k} {v}" for k, v in sorted(sources.items())))
    return 1 if beaten else 0


if __name__ == "__main__":
    sys.exit(main())
