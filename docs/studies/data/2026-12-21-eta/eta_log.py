#!/usr/bin/python3
"""The ETA's error in a timestamped generate log (each line "UNIX_SECONDS LINE", as
`swerve generate ... 2>&1 | while IFS= read -r l; do printf '%s %s\\n' "$(date +%s.%N)" "$l"; done`
writes it): for every progress line with an ETA, the ETA printed against the time
the run still took.

    /usr/bin/python3 eta_log.py RUN.log
"""
import re
import sys

rows, end = [], None
for line in open(sys.argv[1]):
    t, _, rest = line.partition(" ")
    m = re.search(r"(\d+)/(\d+) cases \(([\d.]+)%\).*ETA (?:(\d+)h)?(?:(\d+)m)?(\d+)s", rest)
    if m:
        eta = int(m[4] or 0) * 3600 + int(m[5] or 0) * 60 + int(m[6])
        rows.append((float(t), m[1], m[2], float(m[3]), eta))
    if rest.startswith("time "):
        end = float(t)
print("| done | ETA printed | true remaining | error |\n|---|---|---|---|")
for t, d, n, pct, eta in rows:
    left = end - t
    print(f"| {d} ({pct:.1f}%) | {eta} s | {left:.0f} s | {100 * (eta - left) / left:+.0f}% |")
