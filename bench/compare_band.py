#!/usr/bin/env python3
"""Pairs the cases of two `bench_band --per-case` outputs (A, then B) and prints what B
gains over A: successes, the objective over the cases both solve (sum, median of the
per-case ratio B/A, cases B is more than 1% better or worse) and the median CPU.

    bench/compare_band.py band_a.txt band_b.txt
"""
import re
import statistics
import sys

LINE = re.compile(r"^case (\S+) (\S+) km/h obstacle (\S+) km/h (\S+)x: (\S+) objective (\S+) \[(\S+)\].*?"
                  r"(\d+) evaluations, (\S+) CPU s\b")


def read(path):
    cases = {}
    with open(path) as f:
        for line in f:
            m = LINE.match(line.strip())
            if m:
                key = m.group(1, 2, 3, 4)
                cases[key] = {"success": m.group(5) == "success", "objective": float(m.group(6)),
                              "label": m.group(7), "evaluations": int(m.group(8)), "cpu": float(m.group(9))}
    if not cases:
        sys.exit(f"{path}: no per-case lines (run bench_band with --per-case)")
    return cases


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    a, b = read(sys.argv[1]), read(sys.argv[2])
    keys = sorted(set(a) & set(b))
    both = [k for k in keys if a[k]["success"] and b[k]["success"]]
    ratios = [b[k]["objective"] / a[k]["objective"] for k in both if a[k]["objective"] > 0]
    print(f"{len(keys)} cases in both; successes A {sum(a[k]['success'] for k in keys)}, "
          f"B {sum(b[k]['success'] for k in keys)}; lost by B {sum(a[k]['success'] and not b[k]['success'] for k in keys)}, "
          f"gained {sum(b[k]['success'] and not a[k]['success'] for k in keys)}")
    print(f"objective over the {len(both)} both solve: sum A {sum(a[k]['objective'] for k in both):.4f}, "
          f"B {sum(b[k]['objective'] for k in both):.4f}; median ratio B/A {statistics.median(ratios):.4f}; "
          f"B better by > 1% in {sum(r < 0.99 for r in ratios)}, worse by > 1% in {sum(r > 1.01 for r in ratios)}")
    print(f"median CPU s per case: A {statistics.median(a[k]['cpu'] for k in keys):.3f}, "
          f"B {statistics.median(b[k]['cpu'] for k in keys):.3f}")


if __name__ == "__main__":
    main()
