#!/usr/bin/python3
"""Plots of swerve's HDF5 datasets (Debian's python3-h5py, -numpy, -matplotlib).

  swerve_plot.py case FILE [--case N] [-o OUT] [--format png|svg]
      one solved manoeuvre: road view with the car every 0.5 s, inputs, motion,
      tyres, convergence (FILE: a `swerve solve` case file or a dataset)
  swerve_plot.py grid FILE... [-o OUT] [--format png|svg]
      success map over speed x gap per surface and obstacle speed with docs/method.md §8's
      limits; several files (e.g. one `swerve solve` output per case) are merged
  swerve_plot.py surface RULES.fll [--inputs X Y] [--fix NAME=VALUE]... [--swerve BIN]
      membership functions and control surfaces of a fuzzy rulebase (evaluated
      by `swerve eval`)
  swerve_plot.py replay FILE [--case N] [-o OUT] [--format png|svg]
      a `swerve replay` file: fuzzy vs optimiser vs brake-only paths and signals
      for one scenario, and success-rate bars by surface and speed

A file of the wrong kind gives one line `swerve_plot: error: ...` and exit code 2.
"""
import argparse
import importlib
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import swerve_data as sd  # noqa: E402  (needs the path above)

FORMATS = ("png", "svg")


class UsageError(Exception):
    pass


def _output_path(args, default_stem):
    """The output file and its format: -o's extension, else --format (png)."""
    fmt = args.format
    if args.output:
        ext = os.path.splitext(args.output)[1].lower().lstrip(".")
        if ext in FORMATS:
            if fmt and fmt != ext:
                raise UsageError(f"-o {args.output}: extension .{ext} contradicts --format {fmt}")
            return args.output, ext
        fmt = fmt or "png"
        return args.output + "." + fmt, fmt
    fmt = fmt or "png"
    return f"{default_stem}.{fmt}", fmt


def _save(fig, path, fmt, dpi):
    if not dpi > 0:
        raise UsageError(f"--dpi {dpi:g}: must be > 0")
    directory = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(directory):
        raise UsageError(f"-o {path}: directory {directory} does not exist")
    # Written beside the target and renamed, so a failed run leaves no half picture.
    tmp = f"{path}.tmp-{os.getpid()}"
    try:
        fig.savefig(tmp, format=fmt, dpi=dpi, metadata={"Software": None} if fmt == "png" else {"Date": None})
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)
    print(f"wrote {path}")


def _plot_one_case(args, load, load_case, kind, module_name):
    """One case of a file: `load` opens it, `load_case` picks the case, the module draws it."""
    f = load(args.file)
    try:
        case = load_case(f, args.case)
        stem = os.path.splitext(os.path.basename(args.file))[0]
        path, fmt = _output_path(args, f"{stem}_{kind}{case.index:06d}")
        module = importlib.import_module(module_name)  # matplotlib only once the file is known to be good
        _save(module.make_figure(f, case), path, fmt, args.dpi)
    finally:
        f.close()


def cmd_case(args):
    _plot_one_case(args, sd.load, sd.load_case, "case", "plot_case")


def cmd_grid(args):
    datasets = []
    try:
        for p in args.files:
            datasets.append(sd.load(p))
        stem = os.path.splitext(os.path.basename(args.files[0]))[0] if len(args.files) == 1 else "grid"
        path, fmt = _output_path(args, f"{stem}_grid")
        import plot_grid
        _save(plot_grid.make_figure(datasets), path, fmt, args.dpi)
    finally:
        for ds in datasets:
            ds.close()


def cmd_surface(args):
    import swerve_fll
    rulebase = swerve_fll.read_fll(args.file)
    import plot_surface
    swerve = plot_surface.find_swerve(args.swerve)
    stem = os.path.splitext(os.path.basename(args.file))[0]
    # swerve fit writes its training set beside the rulebase: overlay it unless told otherwise.
    samples_path = args.samples or os.path.splitext(args.file)[0] + ".train.h5"
    samples = sd.load_training_set(samples_path) if (args.samples or os.path.exists(samples_path)) else None
    path, fmt = _output_path(args, f"{stem}_surface")
    _save(plot_surface.make_figure(rulebase, swerve, args.inputs, args.fix, samples), path, fmt, args.dpi)


def cmd_replay(args):
    _plot_one_case(args, sd.load_replay, sd.load_replay_case, "replay", "plot_replay")


def parser():
    p = argparse.ArgumentParser(prog="swerve_plot", description="Plots of swerve's datasets (HDF5) and rulebases (FLL).")
    sub = p.add_subparsers(dest="kind", required=True, metavar="{case,grid,surface,replay}")

    def common(sp):
        sp.add_argument("-o", "--output", help="output file (default: derived from the input, in the current directory)")
        sp.add_argument("--format", choices=FORMATS, help="image format (default png, or -o's extension)")
        sp.add_argument("--dpi", type=float, default=100.0, help="PNG resolution, pixels per inch (default 100)")

    c = sub.add_parser("case", help="one solved manoeuvre")
    c.add_argument("file", help="a `swerve solve` case file or a dataset (.h5)")
    c.add_argument("--case", type=int, help="case_index to plot (default: the file's first case)")
    common(c)
    c.set_defaults(run=cmd_case)

    g = sub.add_parser("grid", help="success map over speed x gap with the physical limits")
    g.add_argument("files", nargs="+", help="datasets or case files (merged)")
    common(g)
    g.set_defaults(run=cmd_grid)

    s = sub.add_parser("surface", help="a fuzzy rulebase's membership functions and control surfaces")
    s.add_argument("file", help="rulebase in FuzzyLite Language (.fll)")
    s.add_argument("--inputs", nargs=2, metavar=("X", "Y"), help="the two inputs of the surfaces (default: the first two)")
    s.add_argument("--fix", action="append", metavar="NAME=VALUE",
                   help="value of an input not on the surface (default: the middle of its range); repeatable")
    s.add_argument("--swerve", help="the swerve binary that evaluates the rulebase (default: $SWERVE, PATH, build/)")
    s.add_argument("--samples", help="training set to overlay (swerve fit's .train.h5; default: the one beside "
                   "the rulebase, if any)")
    common(s)
    s.set_defaults(run=cmd_surface)

    r = sub.add_parser("replay", help="a swerve replay file: three drivers on one scenario, success rates")
    r.add_argument("file", help="a `swerve replay` output (.h5)")
    r.add_argument("--case", type=int, help="case_index of the scenario to draw (default: the file's first)")
    common(r)
    r.set_defaults(run=cmd_replay)
    return p


def main(argv=None):
    args = parser().parse_args(argv)
    try:
        args.run(args)
    except (sd.DatasetError, UsageError) as e:
        print(f"swerve_plot: error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
