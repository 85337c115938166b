#!/usr/bin/python3
"""ctest 'analysis_plots': the plot scripts on real `swerve solve` and `swerve generate` outputs.

Usage: test_analysis.py SWERVE_BINARY. Solves one quick case, generates a
three-case dataset and writes a small FLL rulebase, runs analysis/swerve_plot.py
on them from an unrelated directory, and checks that every image exists and is
a complete PNG (or SVG) of a sensible size, that the limit curves agree with the
per-case values swerve wrote, that the demo's index links every picture, and
that files of the wrong kind give one clear error line and exit code 2.
"""
import contextlib
import io
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import zlib
from concurrent.futures import ThreadPoolExecutor

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PLOT = os.path.join(ROOT, "analysis", "swerve_plot.py")
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(ROOT, "analysis"))

import h5py  # noqa: E402
import numpy as np  # noqa: E402

import swerve_data  # noqa: E402
import make_index  # noqa: E402
import swerve_fll  # noqa: E402
import swerve_plot  # noqa: E402
import swerve_limits  # noqa: E402

QUICK = ["--population", "16", "--generations", "20"]
STATIC_CASE = ["--speed-kmh", "80", "--gap-m", "30"]  # `swerve solve` file
# `swerve generate` dataset: an obstacle moving on wet, a static one on snow, one braking to a stop.
SWEEP_TOML = """name = "analysis test"
[[cases]]
speed_kmh = 60
surface = "wet"
gap_m = 20
obstacle_speed_kmh = 20
[[cases]]
speed_kmh = 50
surface = "snow"
gap_m = 25
[[cases]]
speed_kmh = 80
gap_m = 30
obstacle_speed_kmh = 30
obstacle_decel_mps2 = 4
[optimiser]
population = 16
generations = 20
"""
# `swerve replay` scenarios (a stopped car 0.3 m off centre, a moving one on wet) for the replay plot.
REPLAY_TOML = """name = "analysis replay test"
[[cases]]
speed_kmh = 70
gap_over_limit = 1.8
obstacle_offset_m = 0.3
[[cases]]
speed_kmh = 60
surface = "wet"
gap_over_limit = 2.0
obstacle_speed_kmh = 15
[optimiser]
population = 16
generations = 20
"""
REPLAY_RULES = os.path.join(ROOT, "examples", "replay", "hand_lane_change.fll")
# A small Mamdani rulebase in fuzzylite's FLL (shoulders, Gaussians, a trapezoid, two outputs).
RULEBASE_FLL = """Engine: avoid
InputVariable: gap_m
  enabled: true
  range: 0 60
  lock-range: true
  term: near Triangle -inf 0 30
  term: mid Triangle 0 30 60
  term: far Triangle 30 60 inf
InputVariable: speed_kmh
  enabled: true
  range: 30 130
  lock-range: true
  term: slow Triangle -inf 30 80
  term: fast Triangle 30 130 inf
InputVariable: offset_m
  enabled: true
  range: -2 2
  lock-range: false
  term: right Gaussian -2 1
  term: left Gaussian 2 1 0.5
OutputVariable: steer_rad
  enabled: true
  range: -0.26 0.26
  lock-range: false
  aggregation: Maximum
  defuzzifier: Centroid 100
  default: 0
  lock-previous: false
  term: right Triangle -0.26 -0.13 0
  term: zero Triangle -0.13 0 0.13
  term: left Triangle 0 0.13 0.26
OutputVariable: brake_n
  enabled: true
  range: 0 16000
  lock-range: false
  aggregation: Maximum
  defuzzifier: Centroid 100
  default: 0
  lock-previous: false
  term: none Trapezoid 0 0 1000 4000
  term: full Trapezoid 10000 14000 16000 16000
RuleBlock: rules
  enabled: true
  conjunction: Minimum
  disjunction: Maximum
  implication: Minimum
  activation: General
  rule: if gap_m is far then steer_rad is zero and brake_n is none
  rule: if gap_m is mid and speed_kmh is slow then steer_rad is zero and brake_n is full
  rule: if gap_m is near and speed_kmh is fast then steer_rad is left and brake_n is none
  rule: if offset_m is left then steer_rad is right
"""
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print(f"FAIL: {what}")


def run(args, cwd):
    return subprocess.run(args, cwd=cwd, capture_output=True, text=True, timeout=120)


def png_size(path):
    """(width, height) of a PNG whose chunks are all intact up to IEND; None if it is not one."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        return None
    pos, size, seen_end = 8, None, False
    while pos + 12 <= len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        (crc,) = struct.unpack(">I", data[pos + 8 + length:pos + 12 + length])
        if zlib.crc32(kind + body) != crc:
            return None
        if kind == b"IHDR":
            size = struct.unpack(">II", body[:8])
        pos += 12 + length
        if kind == b"IEND":
            seen_end = True
            break
    return size if seen_end else None


def make_wrong_kind_files(tmp, good):
    files = {}
    files["text"] = os.path.join(tmp, "not_hdf5.h5")
    with open(files["text"], "w") as f:
        f.write("t_s,steer_rad,brake_n\n0,0,0\n")
    files["no_schema"] = os.path.join(tmp, "no_schema.h5")
    with h5py.File(files["no_schema"], "w") as f:
        f.create_dataset("trajectory/t_s", data=np.zeros(3))
    files["other_schema"] = os.path.join(tmp, "other_schema.h5")
    with h5py.File(files["other_schema"], "w") as f:
        f.attrs["schema"] = "something-else"
    files["no_summary"] = os.path.join(tmp, "no_summary.h5")
    shutil.copy(good, files["no_summary"])
    with h5py.File(files["no_summary"], "a") as f:
        del f["summary"]
    files["no_trajectory"] = os.path.join(tmp, "no_trajectory.h5")
    shutil.copy(good, files["no_trajectory"])
    with h5py.File(files["no_trajectory"], "a") as f:
        del f["cases/000000/trajectory"]
    return files


def check_limits(path):
    """Python's closed forms against the values generator/manoeuvre/limits.cpp stored."""
    ds = swerve_data.load(path)
    try:
        _, _, car_width = swerve_data.body_geometry_m(ds.vehicle)
        margin = ds.settings["objective"]["clearance_margin_m"]
        for row in ds.summary:
            if row["obstacle_decel_mps2"] > 0.0:
                continue  # no closed form: the grid plot joins swerve's own per-case values
            surface = row["surface"].decode()
            shift = swerve_limits.required_shift_m(car_width, row["obstacle_width_m"], row["obstacle_offset_m"], margin)
            gaps = swerve_limits.limit_gaps_m([row["speed_kmh"]], row["obstacle_speed_kmh"], ds.surface_mu(surface),
                                              ds.vehicle["vehicle"]["gravity_mps2"], shift,
                                              ds.vehicle["actuators"]["delay_s"])
            for name in ("braking", "steering", "lane_change", "combined"):
                want, got = float(row[f"{name}_gap_m"]), float(gaps[name][0])
                check(abs(got - want) <= 1e-6 * max(1.0, want), f"{path}: {name} limit {got} vs swerve's {want}")
        body = swerve_data.body_geometry_m(ds.vehicle)  # the default Audi TT: bumpers 1.94 m ahead, 2.24 m behind
        check(np.allclose(body, (1.94, 2.24, 1.83), atol=1e-12), f"body geometry from vehicle_json: {body}")
    finally:
        ds.close()


def check_fll_reader(path):
    rb = swerve_fll.read_fll(path)
    check([v.name for v in rb.inputs] == ["gap_m", "speed_kmh", "offset_m"], f"FLL inputs {rb.inputs}")
    check([v.name for v in rb.outputs] == ["steer_rad", "brake_n"], f"FLL outputs {rb.outputs}")
    near, mid = rb.inputs[0].terms[:2]
    left = rb.inputs[2].terms[1]
    none = rb.outputs[1].terms[0]
    cases = [(near, -5.0, 1.0), (near, 15.0, 0.5), (near, 30.0, 0.0), (mid, 45.0, 0.5), (mid, 61.0, 0.0),
             (left, 2.0, 0.5), (left, 1.0, 0.5 * np.exp(-0.5)), (none, 500.0, 1.0), (none, 2500.0, 0.5),
             (none, 4500.0, 0.0)]
    for term, x, want in cases:
        got = float(term.membership(np.array([x]))[0])
        check(abs(got - want) < 1e-12, f"membership of {term.name} at {x}: {got}, expected {want}")


def main():
    swerve = os.path.abspath(sys.argv[1])
    tmp = tempfile.mkdtemp(prefix="swerve_analysis_")
    try:
        inputs = os.path.join(tmp, "in")
        elsewhere = os.path.join(tmp, "elsewhere")  # the scripts must not depend on the working directory
        os.makedirs(inputs)
        os.makedirs(elsewhere)
        static, sweep = os.path.join(inputs, "static.h5"), os.path.join(inputs, "sweep.h5")
        toml = os.path.join(inputs, "sweep.toml")
        with open(toml, "w") as f:
            f.write(SWEEP_TOML)
        replay, replay_toml = os.path.join(inputs, "replay.h5"), os.path.join(inputs, "replay.toml")
        with open(replay_toml, "w") as f:
            f.write(REPLAY_TOML)
        with ThreadPoolExecutor(2) as pool:
            jobs = {"solve": pool.submit(run, [swerve, "solve", *STATIC_CASE, *QUICK, "-o", static], tmp),
                    "generate": pool.submit(run, [swerve, "generate", toml, "-o", sweep, "--threads", "1", "--quiet"],
                                            tmp),
                    "replay": pool.submit(run, [swerve, "replay", REPLAY_RULES, replay_toml, "-o", replay, "--threads",
                                                "1", "--no-cache"], tmp)}
            for name, job in jobs.items():
                r = job.result()
                check(r.returncode == 0, f"swerve {name}: exit {r.returncode}: {r.stderr.strip()}")
        if failures:
            return 1
        # A training set as swerve fit writes it reads back (the schema version the scripts expect is swerve's).
        fitted = os.path.join(inputs, "fitted.fll")
        r = run([swerve, "fit", sweep, "-o", fitted, "--quiet"], tmp)
        check(r.returncode == 0, f"swerve fit: exit {r.returncode}: {r.stderr.strip()}")
        if r.returncode == 0:
            ts = swerve_data.load_training_set(os.path.join(inputs, "fitted.train.h5"))
            check(ts.features.shape == (len(ts.outputs), len(ts.feature_names)) and len(ts.outputs) > 0,
                  f"fitted.train.h5: features {ts.features.shape}, outputs {ts.outputs.shape}")
        case_files = {"static": static, "sweep": sweep}
        rules = os.path.join(inputs, "avoid.fll")
        with open(rules, "w") as f:
            f.write(RULEBASE_FLL)
        check_fll_reader(rules)
        # A training set beside the rulebase (as swerve fit writes it) is overlaid on the surfaces.
        with h5py.File(os.path.join(inputs, "avoid.train.h5"), "w") as f:
            f.attrs["schema"] = "swerve-training-set"
            f.attrs["schema_version"] = 6
            f.attrs["feature_names"] = ["gap_m", "speed_kmh", "offset_m"]
            f.attrs["output_names"] = ["steer_rad", "brake_n"]
            rng = np.random.default_rng(1)
            f["features"] = np.column_stack([rng.uniform(0, 60, 50), rng.uniform(30, 130, 50), rng.uniform(-2, 2, 50)])
            f["outputs"] = np.column_stack([rng.uniform(-0.2, 0.2, 50), rng.uniform(0, 16000, 50)])
            f["heldout"] = np.zeros(50, dtype=np.uint8)
        for path in case_files.values():
            check_limits(path)

        rel = os.path.relpath(inputs, elsewhere)
        plots = {  # output (relative to elsewhere) -> arguments
            "static_case.png": ["case", os.path.join(rel, "static.h5"), "-o", "static_case.png"],
            "braking_lead_case.png": ["case", os.path.join(rel, "sweep.h5"), "--case", "2", "-o",
                                      "braking_lead_case.png"],
            "grid.png": ["grid", os.path.join(rel, "static.h5"), os.path.join(rel, "sweep.h5"), "-o", "grid.png"],
            "replay.png": ["replay", os.path.join(rel, "replay.h5"), "--case", "1", "-o", "replay.png"],
            "sweep_grid.svg": ["grid", os.path.join(rel, "sweep.h5"), "--format", "svg"],  # default name
            "surface.png": ["surface", os.path.join(rel, "avoid.fll"), "--inputs", "gap_m", "offset_m",
                            "--fix", "speed_kmh=100", "--swerve", swerve, "-o", "surface.png"],
        }
        # The first through the command line (shebang, exit status), concurrently
        # with the rest in this process, which saves a Python start-up each.
        first, *others = plots
        with ThreadPoolExecutor(1) as pool:
            job = pool.submit(run, [PLOT, *plots[first]], elsewhere)
            here = os.getcwd()
            os.chdir(elsewhere)
            try:
                for out in others:
                    stream = io.StringIO()
                    with contextlib.redirect_stderr(stream), contextlib.redirect_stdout(io.StringIO()):
                        code = swerve_plot.main(plots[out])
                    check(code == 0, f"swerve_plot {' '.join(plots[out])}: exit {code}: {stream.getvalue()[-2000:]}")
                    check(stream.getvalue().strip() == "", f"swerve_plot {out}: stderr: {stream.getvalue()[-500:]}")
            finally:
                os.chdir(here)
            r = job.result()
            check(r.returncode == 0, f"swerve_plot {' '.join(plots[first])}: exit {r.returncode}: {r.stderr[-2000:]}")
            check(r.stderr.strip() == "", f"swerve_plot {first}: warnings on stderr: {r.stderr[-500:]}")
        for out in plots:
            path = os.path.join(elsewhere, out)
            if not os.path.exists(path):
                check(False, f"{out} was not written")
                continue
            if out.endswith(".png"):
                size = png_size(path)
                check(size is not None, f"{out}: not a complete PNG")
                if size:
                    check(size[0] >= 400 and size[1] >= 300, f"{out}: {size[0]}x{size[1]} is too small")
            else:
                with open(path) as f:
                    text = f.read()
                check(text.lstrip().startswith("<?xml") and "<svg" in text and text.rstrip().endswith("</svg>"),
                      f"{out}: not a complete SVG")
        # The demo's index: every picture linked, a dataset caption resolved, a missing picture refused.
        pictures = [out for out in plots if out.endswith(".png")]
        entries = [f"{out}={out}" for out in pictures[1:]]
        entries.insert(0, f"{pictures[0]}=@{sweep}:2")
        with contextlib.redirect_stdout(io.StringIO()):
            code = make_index.main([elsewhere, "--title", "test", *entries])
        check(code == 0, f"make_index: exit {code}")
        with open(os.path.join(elsewhere, "index.html")) as f:
            page = f.read()
        for out in pictures:
            check(f'<img src="{out}"' in page, f"index.html does not show {out}")
        check("sweep.h5 case 2: 80 km/h on dry, gap 30.0 m, obstacle 30 km/h braking at 4 m/s²" in page,
              "index.html lacks the caption of sweep.h5 case 2")
        stream = io.StringIO()
        with contextlib.redirect_stderr(stream):
            code = make_index.main([elsewhere, "missing.png=x"])
        check(code == 2 and "no such picture" in stream.getvalue(), f"make_index on a missing picture: {code}")
        leftovers = [n for n in os.listdir(elsewhere) if ".tmp-" in n]
        check(not leftovers, f"temporary files left: {leftovers}")

        wrong = make_wrong_kind_files(tmp, case_files["static"])
        expect = {"text": "not an HDF5 file", "no_schema": "schema='swerve-dataset'",
                  "other_schema": "schema is 'something-else'", "no_summary": "/summary is missing",
                  "no_trajectory": "trajectory is missing"}
        attempts = [(sub, kind) for kind in wrong for sub in ("case", "grid")
                    if not (sub == "grid" and kind == "no_trajectory")]  # the grid reads only /summary
        attempts.append(("case --case 7", "static"))
        wrong.update({"dataset_as_replay": case_files["static"], "replay_as_dataset": replay})
        expect.update({"dataset_as_replay": "schema is 'swerve-dataset', expected 'swerve-replay'",
                       "replay_as_dataset": "schema is 'swerve-replay', expected 'swerve-dataset'"})
        attempts += [("replay", "dataset_as_replay"), ("replay", "text"), ("case", "replay_as_dataset"),
                     ("replay --case 9", "replay_as_replay")]
        wrong["replay_as_replay"] = replay
        expect["replay_as_replay"] = "--case 9: no such scenario"
        bad_rules = os.path.join(tmp, "bad_rule.fll")
        with open(bad_rules, "w") as f:
            f.write(RULEBASE_FLL.replace("gap_m is far", "gap_m is farther"))
        wrong.update({"dataset_as_rules": case_files["static"], "bad_rule": bad_rules, "rules_as_dataset": rules})
        expect.update({"dataset_as_rules": "not an FLL rulebase", "bad_rule": "farther",
                       "rules_as_dataset": "not an HDF5 file"})
        attempts += [(f"surface --swerve {swerve}", "dataset_as_rules"), (f"surface --swerve {swerve}", "bad_rule"),
                     ("case", "rules_as_dataset"),
                     (f"surface {rules} --swerve {swerve} --samples", "dataset_as_samples")]
        expect["dataset_as_samples"] = "expected 'swerve-training-set'"
        wrong["dataset_as_samples"] = case_files["static"]
        for number, (sub, kind) in enumerate(attempts):
            path = wrong.get(kind, case_files["static"])
            out = os.path.join(elsewhere, f"wrong_{kind}_{number}.png")
            args = [*sub.split(), path, "-o", out]
            # Two through the real command line (exit status, stderr); the rest in
            # this process, which saves a Python start-up each.
            if number < 2:
                r = run([PLOT, *args], elsewhere)
                code, err = r.returncode, r.stderr
            else:
                stream = io.StringIO()
                with contextlib.redirect_stderr(stream):
                    code = swerve_plot.main(args)
                err = stream.getvalue()
            want = expect.get(kind, "--case 7: no such case")
            lines = err.strip().splitlines()
            check(code == 2, f"{sub} on {kind}: exit {code}, expected 2 ({err[-300:]})")
            check(len(lines) == 1 and lines[0].startswith("swerve_plot: error: " + path) and want in lines[0],
                  f"{sub} on {kind}: stderr {err!r}")
            check(not os.path.exists(out), f"{sub} on {kind}: wrote {out} anyway")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print(f"{len(failures)} failure(s)" if failures else "all analysis checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
