"""The gap against the best of three 10x runs, by surface, pooled over seeds 1-3.

    by_surface.py NAME [NAME ...]

reads NAME-s1.txt, NAME-s2.txt and NAME-s3.txt (bench_gap --per-case outputs) and
ref10x-s2.txt, ref10x-s3.txt from this directory, and prints for each surface the
swerves per seed and the median and 90th percentile of their gaps over the three
seeds, defined as strong_ref.py defines them.
"""
import math
import statistics
import sys

from strong_ref import load, percentile


def gaps(fn, r2, r3):
    d = load(fn)
    out = {}
    for k, v in d.items():
        ref = [f for ok, f in ((r2[k]['rok'], r2[k]['rf']), (r2[k]['ok'], r2[k]['f']), (r3[k]['ok'], r3[k]['f'])) if ok]
        brake = all(s.startswith('full-brake') for s in (r2[k]['rsrc'], r2[k]['src'], r3[k]['src']))
        if not ref and not v['ok']:
            continue
        if brake and v['src'].startswith('full-brake'):
            continue
        if not v['ok']:
            out[k] = math.inf
            continue
        b = min(ref + [v['f']])
        out[k] = 0.0 if v['f'] == b else (v['f'] - b) / b
    return out


def main(names):
    r2, r3 = load('ref10x-s2.txt'), load('ref10x-s3.txt')
    for name in names:
        per = {}
        for s in (1, 2, 3):
            for k, g in gaps(f'{name}-s{s}.txt', r2, r3).items():
                per.setdefault(k.split()[0], []).append(g)
        cells = [f"{sf} {len(v) / 3:g} swerves: {100 * statistics.median(v):.1f}% / {100 * percentile(v, 0.9):.1f}%"
                 for sf, v in sorted(per.items())]
        print(f"{name}: " + "; ".join(cells))


if __name__ == "__main__":
    main(sys.argv[1:])
