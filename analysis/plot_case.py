"""The 'case' figure: one solved manoeuvre as the thesis draws it, plus its signals.

Top: the road seen from above at equal scale, wrapped into rows when long, with
the car's yawed outline every 0.5 s and the obstacle at the same instants
(coloured by time, so an outline and the obstacle position it met share a
colour). Below: inputs, motion, tyres and the optimiser's convergence.
"""
import math

import numpy as np
from matplotlib import cm, colors, patches
from matplotlib.figure import Figure

import swerve_data as sd

OUTLINE_EVERY_S = 0.5
MAX_ROW_LENGTH_M = 65.0  # longer roads wrap into rows so the car stays a readable size
FIG_WIDTH_IN = 16.0


def _outline(x, y, psi, front_m, rear_m, half_width_m):
    """Corners of the body rectangle around the CG, yawed by psi."""
    local = np.array([[front_m, half_width_m], [-rear_m, half_width_m], [-rear_m, -half_width_m],
                      [front_m, -half_width_m]])
    c, s = math.cos(psi), math.sin(psi)
    return np.column_stack((x + c * local[:, 0] - s * local[:, 1], y + s * local[:, 0] + c * local[:, 1]))


def _outline_indices(t):
    marks = np.arange(0.0, t[-1] + 1e-9, OUTLINE_EVERY_S)
    return sorted({int(np.argmin(np.abs(t - m))) for m in marks})


def _road_rows(x_lo, x_hi):
    n = max(1, math.ceil((x_hi - x_lo) / MAX_ROW_LENGTH_M))
    length = (x_hi - x_lo) / n
    overlap = 2.0  # a car cut at a row's end is seen whole on one of the two rows
    return [(x_lo + k * length - (overlap if k else 0.0), x_lo + (k + 1) * length + (overlap if k < n - 1 else 0.0))
            for k in range(n)]


def _draw_road(ax, x_lo, x_hi, y_lo, y_hi):
    ax.axhspan(sd.RIGHT_EDGE_Y_M, sd.LEFT_EDGE_Y_M, color="0.93", zorder=0)
    for y in (sd.RIGHT_EDGE_Y_M, sd.LEFT_EDGE_Y_M):
        ax.axhline(y, color="0.2", lw=1.6, zorder=1)
    ax.axhline(sd.LANE_DIVIDER_Y_M, color="0.45", lw=1.0, ls=(0, (6, 6)), zorder=1)
    ax.set_xlim(x_lo, x_hi)
    ax.set_ylim(y_lo, y_hi)
    ax.set_aspect("equal", adjustable="box")
    ax.set_ylabel("y [m]")


def _road_view(axes, case, vehicle, path):
    tr = case.trajectory
    t, x, y, psi = tr["t_s"], tr["x_m"], tr["y_m"], tr["psi_rad"]
    front_m, rear_m, width_m = sd.body_geometry_m(vehicle, path)
    a = case.attrs
    obs_len, obs_wid = float(a["obstacle_length_m"]), float(a["obstacle_width_m"])
    obs_y = sd.EGO_LANE_CENTRE_Y_M + float(a["obstacle_offset_m"])
    if "obstacle_x_m" in tr and np.all(np.isfinite(tr["obstacle_x_m"])):
        obs_x = tr["obstacle_x_m"]
    else:  # the start position from the gap, standing still
        obs_x = np.full_like(t, front_m + float(a["gap_m"]) + 0.5 * obs_len)
    moving = float(np.ptp(obs_x)) > 1e-6
    norm = colors.Normalize(0.0, float(t[-1]))
    cmap = cm.viridis
    marks = _outline_indices(t)
    for ax in axes:
        (path_line,) = ax.plot(x, y, color="0.25", lw=1.0, zorder=3, label="CG path")
        for i in marks:
            ax.add_patch(patches.Polygon(_outline(x[i], y[i], psi[i], front_m, rear_m, 0.5 * width_m), closed=True,
                                         facecolor=cmap(norm(t[i])), edgecolor="black", lw=0.6, alpha=0.75, zorder=4))
        obstacle_marks = marks if moving else [0]
        for i in obstacle_marks:
            # A moving obstacle's positions overlap (it moves less than its length
            # in 0.5 s at town speeds), so only their edges carry the time colour.
            corner = (obs_x[i] - 0.5 * obs_len, obs_y - 0.5 * obs_wid)
            if moving:
                ax.add_patch(patches.Rectangle(corner, obs_len, obs_wid, facecolor=(0.8, 0.1, 0.1, 0.08),
                                               edgecolor=cmap(norm(t[i])), lw=1.6, zorder=2))
            else:
                ax.add_patch(patches.Rectangle(corner, obs_len, obs_wid, facecolor="tab:red", edgecolor="darkred",
                                               lw=1.0, hatch="//", alpha=0.8, zorder=2))
    contact = None
    if "clearance_m" in tr:
        touching = np.flatnonzero(tr["clearance_m"] < 0.0)
        contact = int(touching[0]) if touching.size else None
    if contact is not None:
        for ax in axes:
            ax.add_patch(patches.Rectangle((obs_x[contact] - 0.5 * obs_len, obs_y - 0.5 * obs_wid), obs_len, obs_wid,
                                           fill=False, edgecolor="red", lw=1.4, ls="--", zorder=5))
            ax.add_patch(patches.Polygon(_outline(x[contact], y[contact], psi[contact], front_m, rear_m, 0.5 * width_m),
                                         closed=True, fill=False, edgecolor="red", lw=2.2, zorder=5))
    obstacle_handle = (patches.Patch(facecolor=(0.8, 0.1, 0.1, 0.08), edgecolor=cmap(0.5), lw=1.6,
                                     label=f"obstacle every {OUTLINE_EVERY_S:g} s") if moving else
                       patches.Patch(facecolor="tab:red", edgecolor="darkred", hatch="//", label="obstacle (standing)"))
    handles = [patches.Patch(facecolor=cmap(0.5), edgecolor="black", label=f"car every {OUTLINE_EVERY_S:g} s"),
               obstacle_handle, path_line]
    if contact is not None:
        handles.append(patches.Patch(fill=False, edgecolor="red", lw=2.2, label=f"first contact, t = {t[contact]:.2f} s"))
    axes[0].legend(handles=handles, loc="upper left", fontsize=8, ncol=len(handles), framealpha=0.9)
    axes[-1].set_xlabel("x [m]")
    return cm.ScalarMappable(norm=norm, cmap=cmap)


def _panel(ax, title, ylabel, xlabel="t [s]"):
    ax.set_title(title, fontsize=10)
    ax.set_ylabel(ylabel)
    ax.set_xlabel(xlabel)
    ax.grid(True, alpha=0.3)


def _signal_panels(axes, case, ds):
    tr, inp, hist = case.trajectory, case.inputs, case.history
    t = tr["t_s"]
    deg = 180.0 / math.pi
    surface = str(case.attrs["surface"])
    mu = ds.surface_mu(surface)
    g = float(ds.vehicle.get("vehicle", {}).get("gravity_mps2", 9.81))
    act = ds.vehicle.get("actuators", {})

    ax = axes[0]
    ax.plot(inp["t_s"], inp["steer_rad"] * deg, ls="--", color="tab:gray", label="commanded")
    ax.plot(t, tr["steer_rad"] * deg, color="tab:blue", label="at the wheels")
    if "steer_max_rad" in act:
        for sign in (1, -1):
            ax.axhline(sign * act["steer_max_rad"] * deg, color="tab:red", lw=0.8, ls=":")
    _panel(ax, "steer input (road-wheel angle)", "steer [deg]")
    ax.legend(fontsize=8)

    ax = axes[1]
    ax.plot(inp["t_s"], inp["brake_n"] / 1e3, ls="--", color="tab:gray", label="commanded")
    ax.plot(t, tr["brake_n"] / 1e3, color="tab:brown", label="after actuator limits")
    _panel(ax, "brake input (total force)", "brake [kN]")
    ax.legend(fontsize=8)

    ax = axes[2]
    ax.plot(t, tr["vx_mps"], color="tab:blue", label="vx (longitudinal)")
    ax.plot(t, tr["vy_mps"], color="tab:orange", label="vy (lateral)")
    _panel(ax, "body-frame speeds", "speed [m/s]")
    ax.legend(fontsize=8)

    ax = axes[3]
    ax.plot(t, tr["psi_rad"] * deg, color="tab:green", label="heading ψ")
    ax.plot(t, tr["beta_rad"] * deg, color="tab:purple", label="body slip β")
    _panel(ax, "heading and body slip", "angle [deg]")
    ax.legend(fontsize=8)

    ax = axes[4]
    ax.plot(t, tr["alpha_f_rad"] * deg, color="tab:blue", label="front α_f")
    ax.plot(t, tr["alpha_r_rad"] * deg, color="tab:orange", label="rear α_r")
    _panel(ax, "tyre slip angles", "slip angle [deg]")
    ax.legend(fontsize=8)

    ax = axes[5]
    for axle, colour in (("f", "tab:blue"), ("r", "tab:orange")):
        name = "front" if axle == "f" else "rear"
        ax.plot(t, np.abs(tr[f"fy_{axle}_n"]) / 1e3, color=colour, label=f"|Fy| {name}")
        ax.plot(t, mu * tr[f"fz_{axle}_n"] / 1e3, color=colour, ls="--", lw=1.0, label=f"D·Fz {name}")
    _panel(ax, f"lateral tyre force vs friction limit (D = {mu:g}, {surface})", "force [kN]")
    ax.legend(fontsize=7, ncol=2)

    ax = axes[6]
    ax.plot(t, tr["ay_mps2"], color="tab:blue", label="a_y")
    for sign in (1, -1):
        ax.axhline(sign * mu * g, color="tab:red", lw=0.8, ls=":", label="±D·g" if sign > 0 else None)
    _panel(ax, "lateral acceleration", "a_y [m/s²]")
    ax.legend(fontsize=8)

    ax = axes[7]
    if "clearance_m" in tr and np.any(np.isfinite(tr["clearance_m"])):
        ax.plot(t, tr["clearance_m"], color="tab:blue", label="clearance")
        margin = ds.settings.get("objective", {}).get("clearance_margin_m")
        if margin is not None:
            ax.axhline(float(margin), color="tab:green", lw=0.8, ls="--", label=f"margin {float(margin):g} m")
        ax.axhline(0.0, color="tab:red", lw=0.8, ls=":", label="contact")
        low = float(np.nanmin(tr["clearance_m"]))
        ax.set_ylim(min(low, 0.0) - 0.5, max(5.0, low + 5.0))  # the start's tens of metres would hide the pass
        ax.legend(fontsize=8)
    _panel(ax, "clearance car–obstacle (< 0: penetration)", "clearance [m]")

    ax = axes[8]
    gen = hist["generation"]
    ax.plot(gen, hist["best_objective"], color="tab:blue", marker=".", label="best objective")
    ax.set_ylabel("objective [1]", color="tab:blue")
    twin = ax.twinx()
    twin.plot(gen, hist["best_violation"], color="tab:red", marker=".", label="best violation")
    twin.set_ylabel("violation [m]", color="tab:red")
    twin.set_ylim(bottom=0.0, top=max(1e-3, 1.05 * float(np.max(hist["best_violation"]))))
    _panel(ax, "convergence (best member per generation)", "objective [1]", "generation")
    ax.set_ylabel("objective [1]", color="tab:blue")
    lines = ax.get_lines() + twin.get_lines()
    ax.legend(lines, [l.get_label() for l in lines], fontsize=8, loc="upper right")


def _title(case):
    a, s = case.attrs, case.summary
    names = s.dtype.names
    parts = [f"case {case.index}: {float(a['speed_kmh']):g} km/h on {a['surface']}, gap {float(a['gap_m']):g} m, "
             f"obstacle {float(a.get('obstacle_speed_kmh', 0.0)):g} km/h"]
    outcome = str(a.get("outcome", ""))
    if "objective" in names:
        outcome += f" (objective {float(s['objective']):.4g})"
    parts.append(outcome)
    if "min_clearance_m" in names:
        parts.append(f"min clearance {float(s['min_clearance_m']):.2f} m")
    if "combined_gap_m" in names:
        parts.append(f"limits: braking {float(s['braking_gap_m']):.1f} m, steering {float(s['steering_gap_m']):.1f} m, "
                     f"combined {float(s['combined_gap_m']):.1f} m")
    return " — ".join(parts)


def make_figure(ds, case):
    tr = case.trajectory
    front_m, rear_m, width_m = sd.body_geometry_m(ds.vehicle, ds.path)
    obs_len = float(case.attrs["obstacle_length_m"])
    obs_x = tr.get("obstacle_x_m")
    x_lo = float(np.min(tr["x_m"])) - rear_m - 2.0
    x_hi = float(np.max(tr["x_m"])) + front_m + 2.0
    # Up to where the car goes, and at least past the obstacle's start; a moving
    # obstacle's later positions far ahead of the car are clipped.
    obs_start_x = (float(obs_x[0]) if obs_x is not None and np.all(np.isfinite(obs_x))
                   else front_m + float(case.attrs["gap_m"]) + 0.5 * obs_len)
    x_hi = max(x_hi, obs_start_x + 0.5 * obs_len + 2.0)
    rows = _road_rows(x_lo, x_hi)
    # Laid out by hand in inches: matplotlib's constrained layout would double
    # the drawing time of this figure.
    left_in, right_in, road_right_in = 0.8, 0.75, 1.1
    road_w = FIG_WIDTH_IN - left_in - road_right_in
    # The road and a metre beside it, or as far as a car that left the road went.
    reach_m = 0.5 * math.hypot(front_m + rear_m, width_m)
    y_lo = min(sd.RIGHT_EDGE_Y_M - 1.0, float(np.min(tr["y_m"])) - reach_m - 0.3)
    y_hi = max(sd.LEFT_EDGE_Y_M + 1.0, float(np.max(tr["y_m"])) + reach_m + 0.3)
    road_y_m = y_hi - y_lo
    road_h = [road_y_m / (hi - lo) * road_w for lo, hi in rows]
    title_in, road_gap_in, panel_h, panel_gap_in, bottom_in = 0.55, 0.35, 2.6, 0.85, 0.55
    height = title_in + sum(road_h) + road_gap_in * len(rows) + 0.55 + 3 * panel_h + 2 * panel_gap_in + bottom_in
    fig = Figure(figsize=(FIG_WIDTH_IN, height))

    def rect(x_in, top_in, w_in, h_in):  # from the figure's top-left corner, in inches
        return [x_in / FIG_WIDTH_IN, 1.0 - (top_in + h_in) / height, w_in / FIG_WIDTH_IN, h_in / height]

    top = title_in
    road_axes = []
    for (lo, hi), h in zip(rows, road_h):
        ax = fig.add_axes(rect(left_in, top, road_w, h))
        _draw_road(ax, lo, hi, y_lo, y_hi)
        road_axes.append(ax)
        top += h + road_gap_in
    mappable = _road_view(road_axes, case, ds.vehicle, ds.path)
    road_top, road_bottom = title_in, top - road_gap_in
    cax = fig.add_axes(rect(left_in + road_w + 0.2, road_top, 0.18, road_bottom - road_top))
    fig.colorbar(mappable, cax=cax, label="time [s]")
    top += 0.25 + 0.3
    col_gap_in = 0.95
    panel_w = (FIG_WIDTH_IN - left_in - right_in - 2 * col_gap_in) / 3
    panels = []
    for k in range(9):
        r, c = divmod(k, 3)
        panels.append(fig.add_axes(rect(left_in + c * (panel_w + col_gap_in), top + r * (panel_h + panel_gap_in),
                                        panel_w, panel_h)))
    _signal_panels(panels, case, ds)
    fig.suptitle(_title(case), fontsize=11, y=1.0 - 0.2 / height, va="top")
    return fig
