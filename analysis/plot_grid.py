"""The 'grid' figure: where the optimiser found a manoeuvre, against the physics.

One row of panels per surface, one panel per obstacle motion on it (speed, and
any other obstacle parameter the grid varies). Each case is a marker at (speed, gap):
successes coloured by the optimiser's objective, failures by outcome. Curves are
docs/method.md §8's least gaps for braking alone, steering alone, a full lane change and
both together; a case below the combined curve cannot be avoided by anything.
Curves come from the closed forms in swerve_limits for obstacles at constant
speed and, for an obstacle that brakes, from the per-case values in /summary
joined over speed (the limits do not depend on the gap).
"""
import json
import os

import numpy as np
from matplotlib import cm, colors
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

import swerve_data as sd
import swerve_limits

SURFACE_ORDER = ("dry", "wet", "snow", "ice")
FAILURE_STYLE = {  # outcome -> marker, colour
    "collision": ("x", "tab:red"),
    "off-road": ("v", "tab:orange"),
    "not-settled": ("s", "0.45"),
    "unresolved": ("d", "tab:purple"),
}
CURVES = (("braking", "braking only", "tab:blue", "-"),
          ("steering", "steering only", "tab:orange", "-"),
          ("lane_change", "full lane change", "tab:green", ":"),
          ("combined", "braking + steering (least possible)", "black", "--"))
OBSTACLE_KEYS = ("obstacle_speed_kmh", "obstacle_decel_mps2", "obstacle_offset_m", "obstacle_length_m",
                 "obstacle_width_m")


def _merge(datasets):
    """One summary over all files; they must share the vehicle and the clearance margin (the curves use both)."""
    first = datasets[0]
    margin = first.settings.get("objective", {}).get("clearance_margin_m")
    if margin is None:
        raise sd.DatasetError(f"{first.path}: settings_json has no objective.clearance_margin_m")
    for ds in datasets[1:]:
        if json.dumps(ds.vehicle, sort_keys=True) != json.dumps(first.vehicle, sort_keys=True):
            raise sd.DatasetError(f"{ds.path}: vehicle_json differs from {first.path}'s; plot them separately")
        other = ds.settings.get("objective", {}).get("clearance_margin_m")
        if other != margin:
            raise sd.DatasetError(f"{ds.path}: objective.clearance_margin_m {other} differs from {first.path}'s "
                                  f"{margin}; plot them separately")
    for ds in datasets:
        for key in OBSTACLE_KEYS + ("outcome", "objective"):
            if key not in ds.summary.dtype.names:
                raise sd.DatasetError(f"{ds.path}: /summary has no field '{key}'")
    # Columns rather than one structured array: files of different swerve
    # versions may differ in fields or string widths; the plot needs the common ones.
    common = [n for n in first.summary.dtype.names if all(n in ds.summary.dtype.names for ds in datasets)]
    columns = {}
    for n in common:
        parts = [ds.summary[n] for ds in datasets]
        if parts[0].dtype.kind in "SUO":
            parts = [_text(p) for p in parts]
        columns[n] = np.concatenate(parts)
    return columns, float(margin)


def _text(a):
    return np.array([v.decode() if isinstance(v, bytes) else str(v) for v in a])


def _panels(summary):
    """Surfaces in the usual order (dry, wet, snow, ice), each with its own obstacle motions (a row's columns:
    a lead car braking at a fraction of each surface's friction differs per surface)."""
    surfaces = _text(summary["surface"])
    keys = list(zip(*(summary[k].astype(float).tolist() for k in OBSTACLE_KEYS)))
    present = [s for s in SURFACE_ORDER if s in set(surfaces)] + sorted(set(surfaces) - set(SURFACE_ORDER))
    columns = {s: sorted({k for k, t in zip(keys, surfaces) if t == s}) for s in present}
    return present, columns, surfaces, keys


def _column_title(key, varying):
    speed, decel, offset, length, width = key
    parts = [f"obstacle {speed:g} km/h"]
    if decel > 0.0:
        parts[0] += f" braking at {decel:g} m/s²"
    if varying[2]:
        parts.append(f"offset {offset:g} m")
    if varying[3] or varying[4]:
        parts.append(f"{length:g} x {width:g} m")
    return ", ".join(parts)


def _limit_curves(ax, rows, summary, ds0, surface, key, margin_m):
    speed = summary["speed_kmh"][rows]
    lo, hi = float(np.min(speed)), float(np.max(speed))
    pad = max(5.0, 0.05 * (hi - lo))
    v = np.linspace(max(1.0, lo - pad), hi + pad, 200)
    obstacle_speed, decel, offset, _, width = key
    if decel == 0.0:
        _, _, car_width = sd.body_geometry_m(ds0.vehicle, ds0.path)
        shift = swerve_limits.required_shift_m(car_width, width, offset, margin_m)
        g = float(ds0.vehicle.get("vehicle", {}).get("gravity_mps2", 9.81))
        delay = float(ds0.vehicle.get("actuators", {}).get("delay_s", 0.0))
        gaps = swerve_limits.limit_gaps_m(v, obstacle_speed, ds0.surface_mu(surface), g, shift, delay)
    else:  # no closed form: the per-case values, joined over speed
        order = np.argsort(speed)
        v = speed[order]
        field = {"braking": "braking_gap_m", "steering": "steering_gap_m", "lane_change": "lane_change_gap_m",
                 "combined": "combined_gap_m"}
        gaps = {k: summary[f][rows][order] for k, f in field.items() if f in summary}
    if "combined" in gaps:
        ax.fill_between(v, 0.0, gaps["combined"], color="0.88", zorder=1)
    # Joined per-case values show where they were computed; at a single speed
    # they are short horizontal bars.
    sampled = decel != 0.0
    single = sampled and np.ptp(v) == 0.0
    for name, _, colour, style in CURVES:
        if name in gaps:
            ax.plot(v, gaps[name], color=colour, ls="" if single else style, lw=1.4, zorder=2,
                    marker=("_" if single else ".") if sampled else None, markersize=28 if single else 6,
                    markeredgewidth=2.0 if single else 1.0)
    return gaps


def make_figure(datasets):
    summary, margin_m = _merge(datasets)
    n_cases = len(summary["speed_kmh"])
    if n_cases == 0:
        raise sd.DatasetError(f"{datasets[0].path}: the dataset holds no cases")
    surfaces_present, columns, surfaces, keys = _panels(summary)
    every_key = {c for cs in columns.values() for c in cs}
    varying = [len({c[k] for c in every_key}) > 1 for k in range(len(OBSTACLE_KEYS))]
    outcome = _text(summary["outcome"])
    success = outcome == "success"
    objective = summary["objective"].astype(float)
    ok_obj = objective[success]
    norm = colors.Normalize(float(ok_obj.min()) if ok_obj.size else 0.0,
                            float(ok_obj.max()) if ok_obj.size and ok_obj.max() > ok_obj.min() else 1.0)
    cmap = cm.viridis

    n_rows, n_cols = len(surfaces_present), max(len(cs) for cs in columns.values())
    # Laid out by hand in inches (constrained layout collapses a one-column grid
    # with a figure-wide legend); the legend gets its own band at the bottom.
    panel_w = max(4.6, 6.2 / n_cols)
    panel_h, left_in, col_gap_in, right_in = 3.6, 0.8, 0.9, 1.3
    title_in, row_gap_in, legend_in = 0.8, 0.85, 1.0
    width = left_in + n_cols * panel_w + (n_cols - 1) * col_gap_in + right_in
    height = title_in + n_rows * panel_h + (n_rows - 1) * row_gap_in + 0.55 + legend_in
    fig = Figure(figsize=(width, height))

    def rect(x_in, top_in, w_in, h_in):  # from the figure's top-left corner, in inches
        return [x_in / width, 1.0 - (top_in + h_in) / height, w_in / width, h_in / height]

    axes = np.array([[fig.add_axes(rect(left_in + c * (panel_w + col_gap_in), title_in + r * (panel_h + row_gap_in),
                                        panel_w, panel_h)) for c in range(n_cols)] for r in range(n_rows)])
    panels_bottom_in = title_in + n_rows * panel_h + (n_rows - 1) * row_gap_in
    legend_ax = fig.add_axes(rect(0.1, panels_bottom_in + 0.55, width - 0.2, legend_in - 0.1))
    legend_ax.set_axis_off()
    cax = fig.add_axes(rect(width - right_in + 0.2, title_in, 0.18, panels_bottom_in - title_in))
    per_panel = max(1, n_cases // max(1, n_rows * n_cols))
    size = float(np.clip(2500.0 / per_panel, 10.0, 70.0))
    for r, surface in enumerate(surfaces_present):
        for c in range(len(columns[surface]), n_cols):
            axes[r, c].set_axis_off()
        for c, key in enumerate(columns[surface]):
            ax = axes[r, c]
            rows = np.array([i for i in range(n_cases) if surfaces[i] == surface and keys[i] == key], dtype=int)
            _limit_curves(ax, rows, summary, datasets[0], surface, key, margin_m)
            sp, gap = summary["speed_kmh"][rows], summary["gap_m"][rows]
            good = success[rows]
            ax.scatter(sp[good], gap[good], c=objective[rows][good], cmap=cmap, norm=norm, s=size,
                       edgecolors="black", linewidths=0.5, zorder=3)
            for name, (marker, colour) in FAILURE_STYLE.items():
                bad = outcome[rows] == name
                if np.any(bad):
                    ax.scatter(sp[bad], gap[bad], marker=marker, color=colour, s=size,
                               linewidths=1.5 if marker == "x" else 0.5, zorder=3)
            mu = datasets[0].surface_mu(surface)
            n_ok = int(np.sum(good))
            ax.set_title(f"{surface} (D = {mu:g}), {_column_title(key, varying)}: {n_ok}/{rows.size} solved",
                         fontsize=10)
            ax.set_xlabel("ego speed [km/h]")
            ax.set_ylabel("gap to obstacle [m]")
            ax.grid(True, alpha=0.3)
            ax.set_ylim(bottom=0.0, top=max(float(np.max(gap)) * 1.1, 1.0))

    handles = [Line2D([], [], color=colour, ls=style, lw=1.4, label=f"limit: {label}")
               for _, label, colour, style in CURVES]
    handles.append(Patch(facecolor="0.88", label="below every limit: unavoidable"))
    handles.append(Line2D([], [], marker="o", ls="", markerfacecolor=cmap(0.5), markeredgecolor="black",
                          label="success (colour: objective)"))
    present = set(outcome)
    for name, (marker, colour) in FAILURE_STYLE.items():
        if name in present:
            handles.append(Line2D([], [], marker=marker, ls="", color=colour, markeredgewidth=1.5, label=name))
    ncol = max(2, min(len(handles), int(width // 3.3)))
    legend_ax.legend(handles=handles, loc="center", ncol=ncol, fontsize=9, frameon=False)
    fig.colorbar(cm.ScalarMappable(norm=norm, cmap=cmap), cax=cax, label="optimiser objective [1] (successes)")
    files = os.path.basename(datasets[0].path) if len(datasets) == 1 else f"{len(datasets)} files"
    fig.suptitle(f"success map: {int(np.sum(success))} of {n_cases} cases solved ({files})\n"
                 f"least gaps of docs/method.md §8 (clearance margin {margin_m:g} m)", fontsize=11, y=1.0 - 0.12 / height,
                 va="top")
    return fig
