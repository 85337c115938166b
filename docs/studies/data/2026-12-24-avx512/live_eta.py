#!/usr/bin/python3
"""The live ETA of a `swerve generate` run against the time it really took.

    /usr/bin/python3 live_eta.py SAMPLES END_EPOCH [--add S] [-v]

SAMPLES holds the run's progress line sampled once a minute, each line prefixed
with the Unix time of the sample, as this loop wrote it beside the run (its log,
not a terminal, gets a plain progress line every 10 s):

    while pgrep -f "swerve generate" >/dev/null; do
      echo "$(date +%s) $(tail -1 run.log)" >> eta_samples.txt; sleep 60
    done

END_EPOCH is when the run ended: the exit, i.e. the log's last line
(`stat -c %Y run.log`; 1798144829 for band-eta-samples.txt), or the end of the
cases (the log's "100.0%" line; 1798144682). Prints, for the samples from 5% to 95% of the cases and
for those after 95%, how many had an ETA within 20% of the time really left,
and the worst error; -v lists every sample. --add S adds S seconds to every ETA
printed (a projection: what a changed price of a fixed step would have printed).
"""
import re
import sys

add = float(sys.argv[sys.argv.index("--add") + 1]) if "--add" in sys.argv else 0.0
rows = []
for line in open(sys.argv[1]):
    parts = line.split(None, 1)
    if len(parts) < 2:
        continue
    m = re.search(r"(\d+)/(\d+) cases.*ETA (?:(\d+)h)?(?:(\d+)m)?(?:(\d+)s)?$", parts[1].strip())
    if m:  # format_duration(): 1h07m, 12m05s, 45s
        eta = int(m[3] or 0) * 3600 + int(m[4] or 0) * 60 + int(m[5] or 0)
        rows.append((int(parts[0]), int(m[1]) / int(m[2]), round(eta + add)))
end = int(sys.argv[2])
for lo, hi in ((0.05, 0.95), (0.95, 1.0)):
    errs = [(f, (eta - (end - t)) / (end - t), eta, end - t) for t, f, eta in rows if lo <= f < hi and end > t]
    if not errs:
        continue
    within = sum(abs(e) <= 0.2 for _, e, _, _ in errs)
    worst = max(errs, key=lambda r: abs(r[1]))
    print(f"{100 * lo:.0f}% to {100 * hi:.0f}% of the cases: {len(errs)} samples, {within} within 20% of the time left "
          f"({100 * within / len(errs):.0f}%), worst {100 * worst[1]:+.0f}% (ETA {worst[2]} s for {worst[3]} s, at {100 * worst[0]:.1f}%)")
    if "-v" in sys.argv:
        for f, e, eta, left in errs:
            print(f"  {100 * f:5.1f}%  ETA {eta:6d} s  left {left:6d} s  {100 * e:+6.1f}%")
