"""The gap study against a stronger reference: per case the best of several 10x runs.

    strong_ref.py REF_FILES... -- NAME FILE [NAME FILE ...]

REF_FILES are bench_gap --per-case outputs whose "default" column is a 10x run
(another seed); the cached reference column of any file (seed 1) is taken too.
Each NAME FILE is a variant's bench_gap --per-case output. The gap of a case is
(f - f_best) / f_best, f_best the least objective of the references and the
variant among successes, as bench_gap defines it (infinite where only a
reference succeeds); the percentile is bench_gap's (the ceil(p n)-th value).
"""
import math, re, statistics, sys

pat = re.compile(r'^(\S+ \d+ km/h \S+ \d+ km/h off \S+ m (\S+)x): default (\S+) (\S+) \[(\S+)\] (\S+) s \| '
                 r'reference (\S+) (\S+) \[(\S+)\] (\S+) s')


def load(fn):
    rows = {}
    for line in open(fn):
        m = pat.match(line)
        if m:
            rows[m.group(1)] = dict(ok=m.group(3) == 'success', f=float(m.group(4)), src=m.group(5),
                                    rok=m.group(7) == 'success', rf=float(m.group(8)), rsrc=m.group(9))
    return rows


def percentile(v, p):
    v = sorted(v)
    return v[min(max(math.ceil(p * len(v)) - 1, 0), len(v) - 1)]


def main(argv):
    cut = argv.index('--')
    refs = [load(f) for f in argv[:cut]]
    variants = argv[cut + 1:]
    keys = list(refs[0])
    best = {}
    for k in keys:
        runs = [(r[k]['rok'], r[k]['rf'], r[k]['rsrc']) for r in refs[:1]]
        runs += [(r[k]['ok'], r[k]['f'], r[k]['src']) for r in refs]
        ok = [f for o, f, _ in runs if o]
        best[k] = (min(ok) if ok else None, all(s.startswith('full-brake') for _, _, s in runs))
    print(f"reference: the best of {len(refs) + 1} runs at 10x; it solves "
          f"{sum(b[0] is not None for b in best.values())} of {len(keys)}")
    for name, fn in zip(variants[::2], variants[1::2]):
        d = load(fn)
        gaps = []
        for k in keys:
            fb, brake = best[k]
            v = d[k]
            if fb is None and not v['ok']:
                continue
            if brake and v['src'].startswith('full-brake'):
                continue  # full braking, objective 0, in every run
            if not v['ok']:
                gaps.append(math.inf)
                continue
            b = v['f'] if fb is None else min(fb, v['f'])
            gaps.append(0.0 if v['f'] == b else (v['f'] - b) / b if b > 0 else math.inf)
        over = sum(g > 0.01 for g in gaps)
        print(f"{name}: swerves {len(gaps)}, median {100 * statistics.median(gaps):.2f}%, "
              f"p90 {100 * percentile(gaps, 0.9):.2f}%, {over} more than 1% worse")


if __name__ == "__main__":
    main(sys.argv[1:])
