"""The 'surface' figure: a fuzzy rulebase's membership functions and control surfaces.

Top: every variable's terms over its range. Below: each output over two inputs
(the others held fixed), as the thesis's figure 1.5 draws it. The surface values
come from `swerve eval` on the FLL file, so they are the engine's own numbers.
"""
import math
import os
import shutil
import subprocess

import numpy as np
from matplotlib import cm
from matplotlib.figure import Figure
from mpl_toolkits.mplot3d import Axes3D  # noqa: F401  (registers the 3d projection)

from swerve_data import DatasetError

GRID_POINTS = 41
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def find_swerve(explicit):
    """--swerve, else $SWERVE, else `swerve` on PATH, else the default build of this checkout."""
    for candidate in (explicit, os.environ.get("SWERVE"), shutil.which("swerve"),
                      os.path.join(ROOT, "build", "cli", "swerve")):
        if candidate and os.path.isfile(candidate) and os.access(candidate, os.X_OK):
            return candidate
    if explicit:
        raise DatasetError(f"--swerve {explicit}: not an executable file")
    raise DatasetError("cannot find the swerve binary (build it, or pass --swerve PATH or set SWERVE)")


def evaluate(swerve, rulebase, rows):
    """Outputs of the rulebase for each row of inputs, through `swerve eval`."""
    text = "\n".join(" ".join(repr(float(v)) for v in row) for row in rows) + "\n"
    r = subprocess.run([swerve, "eval", rulebase.path], input=text, capture_output=True, text=True)
    if r.returncode != 0:
        message = (r.stderr.strip().splitlines() or [f"exit {r.returncode}"])[-1]
        raise DatasetError(message.removeprefix("swerve: error: "))
    out = np.array([[float(w) for w in line.split()] for line in r.stdout.splitlines()])
    if out.shape != (len(rows), len(rulebase.outputs)):
        raise DatasetError(f"{rulebase.path}: swerve eval answered {out.shape}, expected "
                           f"{(len(rows), len(rulebase.outputs))}")
    return out


def resolve_inputs(rulebase, chosen, fixed):
    """Indices of the two surface axes and the value of every input."""
    names = [v.name for v in rulebase.inputs]
    if len(names) < 2:
        raise DatasetError(f"{rulebase.path}: a control surface needs two inputs, the rulebase has {len(names)}")
    axes = chosen or names[:2]
    for n in axes:
        if n not in names:
            raise DatasetError(f"--inputs {n}: no such input in {rulebase.path} (inputs: {', '.join(names)})")
    if axes[0] == axes[1]:
        raise DatasetError(f"--inputs: two different inputs are needed, got {axes[0]} twice")
    values = [0.5 * (v.minimum + v.maximum) for v in rulebase.inputs]
    for item in fixed or []:
        n, sep, text = item.partition("=")
        if not sep or n not in names:
            raise DatasetError(f"--fix {item}: expected NAME=VALUE with NAME one of {', '.join(names)}")
        try:
            values[names.index(n)] = float(text)
        except ValueError:
            raise DatasetError(f"--fix {item}: '{text}' is not a number") from None
    return names.index(axes[0]), names.index(axes[1]), values


def _membership_panel(ax, variable, kind, held=None):
    x = np.linspace(variable.minimum, variable.maximum, 400)
    for k, term in enumerate(variable.terms):
        colour = cm.tab10(k % 10)
        if term.shape == "Constant":
            ax.vlines(term.params[0], 0.0, 1.0, color=colour, lw=2.0, label=term.name)
            continue
        y = term.membership(x)
        ax.plot(x, y, color=colour, lw=1.6)
        peak = int(np.argmax(y))
        ax.text(x[peak], float(y[peak]) + 0.03, term.name, color=colour, fontsize=8, ha="center", va="bottom")
    if held is not None:
        ax.axvline(held, color="black", ls="--", lw=1.0)
        ax.text(held, 0.5, " held", fontsize=8, rotation=90, va="center")
    ax.set_xlim(variable.minimum, variable.maximum)
    ax.set_ylim(0.0, 1.18)
    ax.set_title(f"{kind} {variable.name}: {len(variable.terms)} terms", fontsize=10)
    ax.set_xlabel(variable.name)
    ax.set_ylabel("membership [1]")
    ax.grid(True, alpha=0.3)


def make_figure(rulebase, swerve, chosen=None, fixed=None, samples=None):
    ia, ib, values = resolve_inputs(rulebase, chosen, fixed)
    va, vb = rulebase.inputs[ia], rulebase.inputs[ib]
    ga = np.linspace(va.minimum, va.maximum, GRID_POINTS)
    gb = np.linspace(vb.minimum, vb.maximum, GRID_POINTS)
    A, B = np.meshgrid(ga, gb)
    rows = np.tile(np.asarray(values, dtype=float), (A.size, 1))
    rows[:, ia], rows[:, ib] = A.ravel(), B.ravel()
    out = evaluate(swerve, rulebase, rows)

    variables = [("input", v) for v in rulebase.inputs] + [("output", v) for v in rulebase.outputs]
    per_row_mf = 4
    per_row_surface = 2 if len(rulebase.outputs) <= 4 else 3
    mf_rows = math.ceil(len(variables) / per_row_mf)
    surface_rows = math.ceil(len(rulebase.outputs) / per_row_surface)
    width = 17.0
    surface_h = 6.5 if per_row_surface == 2 else 5.2
    height = 0.9 + 2.7 * mf_rows + surface_h * surface_rows
    fig = Figure(figsize=(width, height))
    outer = fig.add_gridspec(2, 1, height_ratios=[2.7 * mf_rows, surface_h * surface_rows], hspace=0.1,
                             left=0.05, right=0.97, top=1.0 - 0.75 / height, bottom=0.3 / height)
    mf = outer[0].subgridspec(mf_rows, per_row_mf, hspace=0.75, wspace=0.3)
    for k, (kind, v) in enumerate(variables):
        held = values[k] if kind == "input" and k not in (ia, ib) else None
        _membership_panel(fig.add_subplot(mf[k // per_row_mf, k % per_row_mf]), v, kind, held)
    sf = outer[1].subgridspec(surface_rows, per_row_surface, wspace=0.15)
    held = [f"{v.name} = {values[i]:g}" for i, v in enumerate(rulebase.inputs) if i not in (ia, ib)]
    for k, v in enumerate(rulebase.outputs):
        ax = fig.add_subplot(sf[k // per_row_surface, k % per_row_surface], projection="3d")
        Z = out[:, k].reshape(A.shape)
        surf = ax.plot_surface(A, B, Z, cmap=cm.viridis, linewidth=0.2, edgecolor="0.3", antialiased=True,
                               vmin=v.minimum, vmax=v.maximum)
        if samples is not None and va.name in samples.feature_names and vb.name in samples.feature_names \
                and v.name in samples.output_names:
            # Every training sample, whatever its other inputs: the surface is one slice of them.
            fa, fb = samples.feature_names.index(va.name), samples.feature_names.index(vb.name)
            o = samples.outputs[:, samples.output_names.index(v.name)]
            inside = ((samples.features[:, fa] >= va.minimum) & (samples.features[:, fa] <= va.maximum) &
                      (samples.features[:, fb] >= vb.minimum) & (samples.features[:, fb] <= vb.maximum))
            ax.scatter(samples.features[inside, fa], samples.features[inside, fb], o[inside], s=1.5, c="red",
                       alpha=0.35, depthshade=False, label=f"training samples ({int(inside.sum())})")
            ax.legend(loc="upper left", fontsize=8)
        ax.set_xlabel(va.name, labelpad=8)
        ax.set_ylabel(vb.name, labelpad=8)
        ax.set_zlabel(v.name, labelpad=8)
        ax.set_zlim(v.minimum, v.maximum)
        ax.set_title(f"control surface: {v.name}", fontsize=10)
        ax.view_init(elev=28, azim=-130)
        fig.colorbar(surf, ax=ax, shrink=0.6, pad=0.08, label=v.name)
    fixed_text = f"; held: {', '.join(held)}" if held else ""
    fig.suptitle(f"rulebase '{rulebase.name}' ({os.path.basename(rulebase.path)}): {len(rulebase.inputs)} inputs, "
                 f"{len(rulebase.outputs)} outputs; surfaces over {va.name} x {vb.name}{fixed_text}", fontsize=11)
    return fig
