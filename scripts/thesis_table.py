#!/usr/bin/python3
"""The thesis's table (docs/method.md §7) rerun with `swerve solve` (issue 3, point 1).

Every single-track run of the thesis and its moving-obstacle run, solved three
ways, printed as one Markdown table:

  thesis settings   the thesis's brake cap and horizon and its objective
                    (--objective thesis), on swerve's corrected physics;
  + thesis physics  the same with --thesis-physics (every correction to the thesis off:
                    swapped static loads, no load transfer, no friction
                    ellipse, drive held under braking);
  swerve defaults   nothing but the case: ideal-ABS brake, estimated horizon,
                    feasibility ranking, lane-balanced clamped spline with 6 points.

The thesis settings are the problem it posed (cap, horizon, objective,
optionally its physics); the method stays swerve's: the DE budget, stall rule,
seed and steer encoding are swerve's defaults in every column (the thesis does
not state its population and ran for hours). --thesis-encoding switches the
thesis columns to its polynomial through 4 steer points, unbalanced. The thesis leaves
several settings open; THESIS_RUNS records how each row was mapped, and the
table's "settings" column shows it.

  scripts/thesis_table.py [--swerve build/cli/swerve] [--jobs 2] [--keep DIR]
                          [--columns thesis,physics,defaults] [--thesis-encoding]
                          [-- extra solve flags]
"""
import argparse
import concurrent.futures
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# (speed km/h, gap m, obstacle km/h, thesis flag, thesis objective, brake cap N, horizon s, mapping note)
THESIS_RUNS = [
    (30, 50, 0, 0, 0.0353, 1000, 10, "horizon not stated; it braked ~9 s, so 10 s"),
    (30, 50, 0, 1, 1.2241, 100, 10, "horizon 'too short', not stated: 10 s"),
    (30, 50, 0, 1, 0.3837, 100, 15, "'horizon +5 s': 15 s"),
    (50, 70, 0, 1, 0.6286, 100, 10, "cap 'restricted', taken as 100 N"),
    (50, 70, 0, 1, 0.3089, 100, 15, "cap as above"),
    (80, 100, 0, 1, 0.5353, 100, 10, "two runs, settings not stated: mapped like 50/70 (10 s, then 15 s)"),
    (80, 100, 0, 0, 0.08832, 100, 15, "see above"),
    (50, 50, 10, 1, 0.3041, 100, 15, "cap and horizon not stated: 100 N, 15 s"),
]

THESIS_ENCODING = ["--steer-shape", "polynomial", "--steer-points", "4", "--steer-balance", "none"]


def solve(swerve, args, out_dir, name):
    out = os.path.join(out_dir, name + ".h5")
    cmd = [swerve, "solve", *args, "-o", out, "--json"]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        raise SystemExit(f"thesis_table: {' '.join(cmd)} failed: {p.stderr.strip()}")
    with open(os.path.join(out_dir, name + ".json"), "w") as f:
        f.write(p.stdout)
    return json.loads(p.stdout)


def case_args(speed, gap, obstacle):
    a = ["--speed-kmh", str(speed), "--gap-m", str(gap)]
    if obstacle:
        a += ["--obstacle-speed-kmh", str(obstacle)]
    return a


def cell(r, thesis_objective):
    flag = r["thesis_flag"]
    if thesis_objective:
        value = "dead" if flag == 4 else f"{r['thesis_objective']:.4g}"
    else:
        value = f"{r['objective']:.4g}"
    outcome = r["outcome"]
    if outcome == "success":
        outcome = "**success**"
    return f"{flag} | {value} | {outcome}"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--swerve", default=os.path.join(ROOT, os.environ.get("BUILD_DIR", "build"), "cli", "swerve"))
    ap.add_argument("--jobs", type=int, default=1, help="solves run side by side")
    ap.add_argument("--keep", help="write the case files here instead of a temporary directory")
    ap.add_argument("--columns", default="thesis,physics,defaults")
    ap.add_argument("--thesis-encoding", action="store_true",
                    help="thesis columns: the thesis's polynomial through 4 steer points")
    ap.add_argument("extra", nargs="*", help="passed to every swerve solve (after --)")
    o = ap.parse_args()
    columns = o.columns.split(",")
    if not os.access(o.swerve, os.X_OK):
        raise SystemExit(f"thesis_table: no swerve executable at {o.swerve} (build first, or --swerve)")

    tmp = None if o.keep else tempfile.TemporaryDirectory(prefix="thesis_table_")
    out_dir = o.keep or tmp.name
    os.makedirs(out_dir, exist_ok=True)

    jobs = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=o.jobs) as pool:
        for i, (speed, gap, obj, _, _, cap, horizon, _) in enumerate(THESIS_RUNS):
            thesis = [*case_args(speed, gap, obj), "--objective", "thesis", "--brake-max-n", str(cap),
                      "--horizon-s", str(horizon), *(THESIS_ENCODING if o.thesis_encoding else []), *o.extra]
            if "thesis" in columns:
                jobs[(i, "thesis")] = pool.submit(solve, o.swerve, thesis, out_dir, f"run{i}_thesis")
            if "physics" in columns:
                jobs[(i, "physics")] = pool.submit(solve, o.swerve, [*thesis, "--thesis-physics"], out_dir,
                                                   f"run{i}_physics")
            key = (speed, gap, obj)
            if "defaults" in columns and (key, "defaults") not in jobs:  # the same case: one run
                jobs[(key, "defaults")] = pool.submit(solve, o.swerve, [*case_args(*key), *o.extra], out_dir,
                                                      f"case_{speed}_{gap}_{obj}_defaults")
        results = {k: f.result() for k, f in jobs.items()}

    heads = {"thesis": "thesis settings", "physics": "+ thesis physics", "defaults": "swerve defaults"}
    header = "| case | settings (cap, horizon) | thesis flag | thesis objective |"
    rule = "|---|---|---|---|"
    for c in columns:
        header += f" {heads[c]}: flag | objective | outcome |"
        rule += "---|---|---|"
    print(header)
    print(rule)
    for i, (speed, gap, obj, flag, value, cap, horizon, note) in enumerate(THESIS_RUNS):
        case = f"{speed} km/h, {gap} m" + (f", obstacle {obj} km/h" if obj else "")
        row = f"| {case} | {cap} N, {horizon} s ({note}) | {flag} | {value} |"
        for c in columns:
            r = results[((speed, gap, obj), "defaults")] if c == "defaults" else results[(i, c)]
            row += f" {cell(r, c != 'defaults')} |"
        print(row)
    print()
    print("Objective: thesis columns show the thesis's penalised value (weighted sum x flag penalty), comparable "
          "to its table; the defaults column shows swerve's weighted sum (its feasibility ranking decides first "
          "on success); 'dead' is flag 4, which the thesis's scheme does not rank: no live member was found. "
          "Outcome is swerve's judgement of the reference run: collision = closer than the 0.2 m clearance "
          "margin (so flag 0 with 'collision' is a near miss), unresolved = neither stopped before nor passed "
          "the obstacle by the end of the horizon, not-settled = not back in the ego lane, straight and with "
          "small lateral speed.")
    if "defaults" in columns:
        print()
        print("| case | swerve defaults: horizon s | brake cap | evaluations | wall time s | gap / combined limit |")
        print("|---|---|---|---|---|---|")
        for (key, c), r in results.items():
            if c != "defaults":
                continue
            speed, gap, obj = key
            lim = r["limits"]
            print(f"| {speed} km/h, {gap} m{', obstacle %d km/h' % obj if obj else ''} | {r['horizon_s']:.2f} | "
                  f"ideal ABS | {r['evaluations']} | {r['wall_time_s']:.1f} | {lim['gap_over_combined']:.2f} |")
    if tmp:
        tmp.cleanup()


if __name__ == "__main__":
    sys.exit(main())
