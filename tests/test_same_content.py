#!/usr/bin/python3
"""ctest 'same_content': scripts/same_content.py, whole files and --cases, on small files.

Two files that differ only in the commit, the creation time and /timing are the
same content; a changed value, or with --cases a changed case digest or a case
on one side only, is a difference named by its path, with exit code 1.
"""
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCRIPT = os.path.join(ROOT, "scripts", "same_content.py")


def write(path, commit, digests, value=1.0, timing=0.0):
    with h5py.File(path, "w") as f:
        f.attrs["swerve_commit"] = commit
        f.attrs["created_utc"] = commit + " time"
        f["timing"] = np.array([timing])
        for i, d in enumerate(digests):
            g = f.create_group(f"cases/{i:06d}")
            g.attrs["content_digest"] = d
            g["steer_rad"] = np.array([value, np.nan])


def run(*args):
    r = subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True)
    return r.returncode, (r.stdout + r.stderr).strip()


def main():
    failures = []

    def check(what, got, code, text):
        if got[0] != code or text not in got[1]:
            failures.append(f"{what}: got {got}, expected exit {code} and '{text}'")

    with tempfile.TemporaryDirectory() as d:
        a, b, c, e = (os.path.join(d, n) for n in ("a.h5", "b.h5", "c.h5", "e.h5"))
        write(a, "aaa", ["d0", "d1", "d2"])
        write(b, "bbb", ["d0", "d1", "d2"], timing=5.0)
        write(c, "ccc", ["d0", "dX", "d2"], value=2.0)
        write(e, "eee", ["d0", "d1"])
        check("same content", run(a, b), 0, "same content")
        check("same cases", run("--cases", a, b), 0, "3 cases, each with the same content digest")
        check("a changed value", run(a, c), 1, "/cases/000000/steer_rad")
        check("a changed digest", run("--cases", a, c), 1, "1 differences, the first: /cases/000001")
        check("a case on one side", run("--cases", a, e), 1, "/cases: 1 cases only on one side")
        check("no files", run("--cases", a), 1, "same_content.py --cases A.h5 B.h5")
    for f in failures:
        print(f)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
