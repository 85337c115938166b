#!/usr/bin/python3
"""Whether two swerve HDF5 files hold the same content but for who wrote them and when.

    scripts/same_content.py A.h5 B.h5
    scripts/same_content.py --cases A.h5 B.h5

Compares every group, dataset and attribute (NaN equal to NaN) except the build's
commit (`swerve_commit`), the creation time (`created_utc`) and `/timing`: what a
restructuring of the code must leave unchanged. `swerve inspect`'s content digest
covers the commit too, so two builds print different digests for the same content.
With --cases, compares only each case's own digest of its content (the
`content_digest` attribute of `/cases/NNNNNN`, which leaves the commit out): a
quick check of a whole grid's labels, case by case.
Exit 0 when the same, 1 with the first differences listed otherwise.
"""
import sys

import h5py
import numpy as np

SKIP_ATTRS = {"swerve_commit", "created_utc"}
SKIP_PATHS = {"/timing"}


def same(u, v):
    u, v = np.asarray(u), np.asarray(v)
    try:
        return np.array_equal(u, v, equal_nan=True)
    except TypeError:  # strings
        return np.array_equal(u, v)


def walk(x, y, path, diffs):
    ka, kb = set(x.attrs) - SKIP_ATTRS, set(y.attrs) - SKIP_ATTRS
    if ka != kb:
        diffs.append(f"{path or '/'}: attributes only on one side: {sorted(ka ^ kb)}")
    diffs.extend(f"{path or '/'}@{k}" for k in sorted(ka & kb) if not same(x.attrs[k], y.attrs[k]))
    if isinstance(x, h5py.Dataset) or isinstance(y, h5py.Dataset):
        if not (isinstance(x, h5py.Dataset) and isinstance(y, h5py.Dataset)) or not same(x[()], y[()]):
            diffs.append(path)
        return
    if set(x) != set(y):
        diffs.append(f"{path or '/'}: members only on one side: {sorted(set(x) ^ set(y))}")
    for k in sorted(set(x) & set(y)):
        if f"{path}/{k}" not in SKIP_PATHS:
            walk(x[k], y[k], f"{path}/{k}", diffs)


def case_digests(a, b, diffs):
    x, y = a["cases"], b["cases"]
    if set(x) != set(y):
        diffs.append(f"/cases: {len(set(x) ^ set(y))} cases only on one side")
    both = sorted(set(x) & set(y))
    diffs.extend(f"/cases/{k}" for k in both if x[k].attrs["content_digest"] != y[k].attrs["content_digest"])
    return len(both)


def main():
    args = sys.argv[1:]
    cases = args[:1] == ["--cases"]
    if cases:
        args = args[1:]
    if len(args) != 2:
        sys.exit(__doc__.strip().split("\n\n")[1].strip())
    diffs = []
    with h5py.File(args[0], "r") as a, h5py.File(args[1], "r") as b:
        if cases:
            n = case_digests(a, b, diffs)
        else:
            walk(a, b, "", diffs)
    if diffs:
        print(f"{len(diffs)} differences, the first: " + "; ".join(diffs[:10]))
        sys.exit(1)
    if cases:
        print(f"{n} cases, each with the same content digest")
    else:
        print("same content (but for the commit, the creation time and /timing)")


if __name__ == "__main__":
    main()
