#!/usr/bin/python3
"""ctest 'analysis_plots': the plot scripts on real `swerve solve` outputs.

Usage: test_analysis.py SWERVE_BINARY. Solves three quick cases, runs
analysis/swerve_plot.py on them from an unrelated directory, and checks that
every image exists and is a complete PNG (or SVG) of a sensible size, that the
limit curves agree with the per-case values swerve wrote, and that files of the
wrong kind give one clear error line and exit code 2.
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
import swerve_plot  # noqa: E402
import swerve_limits  # noqa: E402

QUICK = ["--population", "16", "--generations", "20"]
CASES = {  # name -> solve arguments: a static obstacle, a moving one on wet, a swerve band case on snow
    "static": ["--speed-kmh", "80", "--gap-m", "30"],
    "moving": ["--speed-kmh", "60", "--gap-m", "20", "--surface", "wet", "--obstacle-speed-kmh", "20"],
    "snow": ["--speed-kmh", "50", "--gap-m", "25", "--surface", "snow"],
}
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


def copy_tree(src, dst):
    """Group copy by hand: HDF5 1.10.8's H5Ocopy (h5py's Group.copy, h5copy) crashes on a
    group with dense attribute storage holding a variable-length string, as /cases/NNNNNN are."""
    for key, value in src.attrs.items():
        dst.attrs[key] = value
    for name, item in src.items():
        if isinstance(item, h5py.Group):
            copy_tree(item, dst.create_group(name))
        else:
            out = dst.create_dataset(name, data=item[()])
            for key, value in item.attrs.items():
                out.attrs[key] = value


def merged_dataset(sources, target):
    """Two solve outputs as one two-case dataset (the layout `swerve generate` writes)."""
    shutil.copy(sources[0], target)
    with h5py.File(target, "a") as dst, h5py.File(sources[1], "r") as src:
        copy_tree(src["cases/000000"], dst["cases"].create_group("000001"))
        row = src["summary"][()]
        row["case_index"] = 1
        table = dst["summary"]
        table.resize((2,))
        table[1] = row[0]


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
            surface = row["surface"].decode()
            shift = swerve_limits.required_shift_m(car_width, row["obstacle_width_m"], row["obstacle_offset_m"], margin)
            gaps = swerve_limits.limit_gaps_m([row["speed_kmh"]], row["obstacle_speed_kmh"], ds.surface_mu(surface),
                                              ds.vehicle["vehicle"]["gravity_mps2"], shift,
                                              ds.vehicle["actuators"]["delay_s"])
            for name in ("braking", "steering", "lane_change", "combined"):
                want, got = float(row[f"{name}_gap_m"]), float(gaps[name][0])
                check(abs(got - want) <= 1e-6 * max(1.0, want), f"{path}: {name} limit {got} vs swerve's {want}")
        body = swerve_data.body_geometry_m(ds.vehicle)  # SPEC's Audi TT: bumpers 1.94 m ahead, 2.24 m behind
        check(np.allclose(body, (1.94, 2.24, 1.83), atol=1e-12), f"body geometry from vehicle_json: {body}")
    finally:
        ds.close()


def main():
    swerve = os.path.abspath(sys.argv[1])
    tmp = tempfile.mkdtemp(prefix="swerve_analysis_")
    try:
        inputs = os.path.join(tmp, "in")
        elsewhere = os.path.join(tmp, "elsewhere")  # the scripts must not depend on the working directory
        os.makedirs(inputs)
        os.makedirs(elsewhere)
        case_files = {}
        with ThreadPoolExecutor(2) as pool:
            jobs = {name: pool.submit(run, [swerve, "solve", *args, *QUICK, "-o", os.path.join(inputs, name + ".h5")],
                                      tmp) for name, args in CASES.items()}
            for name, job in jobs.items():
                r = job.result()
                check(r.returncode == 0, f"swerve solve {name}: exit {r.returncode}: {r.stderr.strip()}")
                case_files[name] = os.path.join(inputs, name + ".h5")
        if failures:
            return 1
        merged = os.path.join(inputs, "two_cases.h5")
        merged_dataset([case_files["static"], case_files["moving"]], merged)
        for path in case_files.values():
            check_limits(path)

        rel = os.path.relpath(inputs, elsewhere)
        plots = {  # output (relative to elsewhere) -> arguments
            "static_case.png": ["case", os.path.join(rel, "static.h5"), "-o", "static_case.png"],
            "moving_case.png": ["case", os.path.join(rel, "two_cases.h5"), "--case", "1", "-o", "moving_case.png"],
            "grid.png": ["grid", *(os.path.join(rel, n + ".h5") for n in CASES), "-o", "grid.png"],
            "two_cases_grid.svg": ["grid", os.path.join(rel, "two_cases.h5"), "--format", "svg"],  # default name
        }
        with ThreadPoolExecutor(2) as pool:
            results = {out: pool.submit(run, [PLOT, *args], elsewhere) for out, args in plots.items()}
            for out, job in results.items():
                r = job.result()
                check(r.returncode == 0, f"swerve_plot {' '.join(plots[out])}: exit {r.returncode}: {r.stderr[-2000:]}")
                check(r.stderr.strip() == "", f"swerve_plot {out}: warnings on stderr: {r.stderr[-500:]}")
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
        leftovers = [n for n in os.listdir(elsewhere) if ".tmp-" in n]
        check(not leftovers, f"temporary files left: {leftovers}")

        wrong = make_wrong_kind_files(tmp, case_files["static"])
        expect = {"text": "not an HDF5 file", "no_schema": "schema='swerve-dataset'",
                  "other_schema": "schema is 'something-else'", "no_summary": "/summary is missing",
                  "no_trajectory": "trajectory is missing"}
        attempts = [(sub, kind) for kind in wrong for sub in ("case", "grid")
                    if not (sub == "grid" and kind == "no_trajectory")]  # the grid reads only /summary
        attempts.append(("case --case 7", "static"))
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
