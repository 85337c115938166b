#!/usr/bin/python3
"""GNU Octave's fuzzy-logic-toolkit reads swerve's FIS exports unchanged and
evaluates them as swerve does, within what the two centroid rules explain.

    tests/octave/test_fis_octave.py SWERVE_BINARY [--points N]

For each shipped rulebase: `swerve export` writes the FIS, Octave's readfis
and evalfis evaluate it on N seeded points inside the input ranges (the
toolkit's evalfis refuses points outside them), and `swerve eval` evaluates
the FLL at its own resolution (the midpoint rule on 100 points) and at 20,000
points (a near-exact centroid). The toolkit integrates by the trapezoid rule
on 101 points, so the check is:
  - Octave within 1e-2 of each output's range of swerve, and
  - Octave's distance to the exact centroid at most twice swerve's own.
A misread term or rule moves outputs by tenths of the range and fails both.
Exit 77 (ctest: skipped) when Octave or the toolkit is not installed, unless
SWERVE_OCTAVE_REQUIRED=1.
"""
import os
import random
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
RULEBASES = ["examples/replay/learned.fll", "examples/replay/cascade.fll"]
FINE_RESOLUTION = 20000


def ranges(fll, section):
    out, inside = [], False
    for line in open(fll):
        s = line.strip()
        if s.startswith(("InputVariable:", "OutputVariable:", "RuleBlock:")):
            inside = s.startswith(section)
        elif inside and s.startswith("range:"):
            lo, hi = map(float, s.split()[1:3])
            out.append((lo, hi))
    return out


def rows(text):
    return [list(map(float, line.replace(",", " ").split())) for line in text.splitlines() if line.strip()]


def main():
    swerve = sys.argv[1]
    points = int(sys.argv[sys.argv.index("--points") + 1]) if "--points" in sys.argv else 60
    octave = shutil.which("octave")
    probe = subprocess.run([octave, "--no-gui", "--quiet", "--eval", "pkg load fuzzy-logic-toolkit"],
                           capture_output=True, text=True) if octave else None
    if not octave or probe.returncode != 0:
        print("GNU Octave with fuzzy-logic-toolkit not installed (scripts/install-octave.sh)")
        return 1 if os.environ.get("SWERVE_OCTAVE_REQUIRED") == "1" else 77
    failed = False
    with tempfile.TemporaryDirectory() as tmp:
        for rel in RULEBASES:
            fll = os.path.join(ROOT, rel)
            name = os.path.splitext(os.path.basename(fll))[0]
            fis = os.path.join(tmp, name + ".fis")
            subprocess.run([swerve, "export", fll, "-o", fis], check=True, capture_output=True)
            rnd = random.Random(20261218)
            data = "".join(" ".join("%.17g" % rnd.uniform(lo, hi) for lo, hi in ranges(fll, "InputVariable")) + "\n"
                           for _ in range(points))
            inputs = os.path.join(tmp, name + ".in")
            outputs = os.path.join(tmp, name + ".out")
            open(inputs, "w").write(data)
            script = ("pkg load fuzzy-logic-toolkit; fis = readfis('%s'); y = evalfis(dlmread('%s'), fis); "
                      "dlmwrite('%s', y, 'precision', '%%.17g');" % (fis, inputs, outputs))
            run = subprocess.run([octave, "--no-gui", "--quiet", "--eval", script], capture_output=True, text=True)
            if run.returncode != 0 or not os.path.exists(outputs):
                print("%s: Octave failed: %s" % (rel, (run.stderr or run.stdout).strip()))
                failed = True
                continue
            theirs = rows(open(outputs).read())
            ours = rows(subprocess.run([swerve, "eval", fll], input=data, capture_output=True, text=True,
                                       check=True).stdout)
            fine_fll = os.path.join(tmp, name + "_fine.fll")
            open(fine_fll, "w").write(open(fll).read().replace("defuzzifier: Centroid 100\n",
                                                               "defuzzifier: Centroid %d\n" % FINE_RESOLUTION))
            fine = rows(subprocess.run([swerve, "eval", fine_fll], input=data, capture_output=True, text=True,
                                       check=True).stdout)
            for k, (lo, hi) in enumerate(ranges(fll, "OutputVariable")):
                span = hi - lo
                d = max(abs(a[k] - b[k]) for a, b in zip(ours, theirs)) / span
                ours_err = max(abs(a[k] - c[k]) for a, c in zip(ours, fine)) / span
                theirs_err = max(abs(b[k] - c[k]) for b, c in zip(theirs, fine)) / span
                ok = d <= 1e-2 and theirs_err <= 2.0 * ours_err + 1e-12
                failed |= not ok
                print("%s output %d, %d points: Octave vs swerve %.3g of range; to the exact centroid: Octave %.3g, "
                      "swerve %.3g%s" % (rel, k + 1, len(theirs), d, theirs_err, ours_err, "" if ok else "  FAIL"))
    print("%d passed, %d failed" % ((0, 1) if failed else (1, 0)))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
