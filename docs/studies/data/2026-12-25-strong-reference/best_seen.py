"""How far the best of three 10x runs is from the best objective any run found.

    best_seen.py REF_S2 REF_S3 RUN_FILES...

REF_S2 and REF_S3 are bench_gap --per-case outputs whose "default" column is a
10x run with seed 2 and 3 (their "reference" column is the seed-1 10x run).
RUN_FILES are any other bench_gap --per-case outputs of the 64 cases (both of
their columns are read). Prints the median and 90th percentile, over the cases
some run solves with an objective above 0, of (f_ref - f_seen) / f_seen, f_ref
the best of the three 10x runs and f_seen the best of everything read.
"""
import math
import statistics
import sys

from strong_ref import load, percentile


def main(argv):
    r2, r3 = load(argv[0]), load(argv[1])
    runs = [r2, r3] + [d for d in (load(f) for f in argv[2:]) if len(d) == len(r2)]
    gaps = []
    for k in r2:
        ref = [f for ok, f in ((r2[k]['rok'], r2[k]['rf']), (r2[k]['ok'], r2[k]['f']), (r3[k]['ok'], r3[k]['f'])) if ok]
        seen = [d[k]['f'] for d in runs if d[k]['ok']] + [d[k]['rf'] for d in runs if d[k]['rok']]
        if not seen or min(seen) <= 0:
            continue
        gaps.append((min(ref) - min(seen)) / min(seen) if ref else math.inf)
    print(f"{len(runs)} runs; the best of three 10x runs against the best seen, over {len(gaps)} cases: "
          f"median {100 * statistics.median(gaps):.2f}%, p90 {100 * percentile(gaps, 0.9):.2f}%, "
          f"worst {', '.join(f'{100 * g:.1f}%' for g in sorted(gaps)[-3:])}")


if __name__ == "__main__":
    main(sys.argv[1:])
