"""The 'replay' figure of a `swerve replay` file.

Top: one scenario seen from above: the CG paths of the fuzzy controller, the
optimiser's manoeuvre and full braking, the fuzzy car's outline every 0.5 s and
the obstacle at t = 0 (and where it is at the fuzzy car's closest approach, for
a moving one). Middle: steer, brake and lateral acceleration of the three
drivers. Bottom: success rates of the three drivers by surface and by speed
band over the whole file.
"""
import math

import numpy as np
from matplotlib import patches
from matplotlib.figure import Figure

import swerve_data as sd
from plot_case import _draw_road, _outline, _outline_indices

COLOURS = {"fuzzy": "tab:blue", "optimiser": "tab:green", "brake": "tab:red"}
LABELS = {"fuzzy": "fuzzy (closed loop)", "optimiser": "optimiser", "brake": "brake-only"}
SPEED_BANDS_KMH = (0.0, 60.0, 90.0, 120.0, math.inf)  # as generator/replay/replay_report.hpp


def _band_name(lo, hi):
    if lo <= 0:
        return f"< {hi:g} km/h"
    if math.isinf(hi):
        return f">= {lo:g} km/h"
    return f"{lo:g}-{hi:g} km/h"


def _rates(summary, mask):
    n = int(np.count_nonzero(mask))
    return n, [float(np.mean(summary[f"{d}_success"][mask])) * 100.0 if n else 0.0 for d in sd.DRIVERS]


def _bars(ax, groups, title):
    width = 0.27
    for k, d in enumerate(sd.DRIVERS):
        xs = [i + (k - 1) * width for i in range(len(groups))]
        ax.bar(xs, [g[2][k] for g in groups], width, color=COLOURS[d], label=LABELS[d])
    ax.set_xticks(range(len(groups)))
    ax.set_xticklabels([f"{g[0]}\n({g[1]})" for g in groups], fontsize=8)
    ax.set_ylim(0, 105)
    ax.set_ylabel("success [%]")
    ax.set_title(title)
    ax.grid(axis="y", alpha=0.3)


def _road(ax, rp, case):
    front_m, rear_m, width_m = sd.body_geometry_m(rp.vehicle, rp.path)
    a = case.attrs
    obs_len, obs_wid = float(a["obstacle_length_m"]), float(a["obstacle_width_m"])
    obs_y = sd.EGO_LANE_CENTRE_Y_M + float(a["obstacle_offset_m"])
    xs = []
    for d in sd.DRIVERS:
        tr = case.trajectories[d]
        ax.plot(tr["x_m"], tr["y_m"], color=COLOURS[d], lw=1.8, label=LABELS[d], zorder=4)
        xs.extend([np.min(tr["x_m"]), np.max(tr["x_m"])])
    tr = case.trajectories["fuzzy"]
    for i in _outline_indices(tr["t_s"]):
        ax.add_patch(patches.Polygon(_outline(tr["x_m"][i], tr["y_m"][i], tr["psi_rad"][i], front_m, rear_m,
                                              0.5 * width_m), closed=True, fill=False, ec=COLOURS["fuzzy"],
                                     lw=0.6, alpha=0.6, zorder=3))
    ox = tr["obstacle_x_m"]
    closest = int(np.argmin(tr["clearance_m"])) if "clearance_m" in tr else 0
    for i, style in ((0, "-"), (closest, "--")):
        ax.add_patch(patches.Rectangle((ox[i] - 0.5 * obs_len, obs_y - 0.5 * obs_wid), obs_len, obs_wid,
                                       fc="0.55" if i == 0 else "none", ec="k", ls=style, lw=1.0, zorder=2))
        xs.append(ox[i] + obs_len)
        if ox[closest] == ox[0]:
            break
    x_lo, x_hi = min(xs) - 5.0, max(xs) + 5.0
    _draw_road(ax, x_lo, x_hi, sd.RIGHT_EDGE_Y_M - 1.0, sd.LEFT_EDGE_Y_M + 1.0)
    ax.set_aspect("auto")
    ax.set_xlabel("x [m]")
    ax.legend(loc="upper right", fontsize=8, ncol=3)


def _title(case):
    a, s = case.attrs, case.summary
    motion = "stopped"
    if float(a["obstacle_speed_kmh"]) > 0:
        motion = f"at {float(a['obstacle_speed_kmh']):g} km/h"
        if float(a.get("obstacle_decel_mps2", 0.0)) > 0:
            motion += f" braking {float(a['obstacle_decel_mps2']):g} m/s^2"
    outcomes = ", ".join(f"{LABELS[d]}: {sd.summary_text(s, d + '_outcome')}" for d in sd.DRIVERS)
    return (f"scenario {case.index}: {float(a['speed_kmh']):g} km/h on {a['surface']}, gap {float(a['gap_m']):.1f} m, "
            f"obstacle {motion}, offset {float(a['obstacle_offset_m']):g} m\n{outcomes}")


def make_figure(rp, case):
    fig = Figure(figsize=(15.0, 11.0))
    grid = fig.add_gridspec(3, 3, height_ratios=[1.3, 1.0, 1.1], hspace=0.45, wspace=0.25)
    _road(fig.add_subplot(grid[0, :]), rp, case)
    panels = (("steer_rad", "steer [deg]", 180.0 / math.pi), ("brake_n", "brake [kN]", 1e-3),
              ("ay_mps2", "a_y [m/s^2]", 1.0))
    for k, (col, label, scale) in enumerate(panels):
        ax = fig.add_subplot(grid[1, k])
        for d in sd.DRIVERS:
            tr = case.trajectories[d]
            ax.plot(tr["t_s"], tr[col] * scale, color=COLOURS[d], lw=1.2, label=LABELS[d])
        ax.set_xlabel("t [s]")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    s = rp.summary
    surfaces = [x for x in ("dry", "wet", "snow", "ice") if np.any(s["surface"].astype(str) == x)]
    by_surface = [(x, *_rates(s, s["surface"].astype(str) == x)) for x in surfaces]
    speed = s["speed_kmh"]
    by_speed = []
    for lo, hi in zip(SPEED_BANDS_KMH[:-1], SPEED_BANDS_KMH[1:]):
        mask = (speed >= lo) & (speed < hi)
        if np.any(mask):
            by_speed.append((_band_name(lo, hi), *_rates(s, mask)))
    _bars(fig.add_subplot(grid[2, 0:2]), [("all", *_rates(s, np.ones(len(s), bool)))] + by_surface,
          f"success rate by surface ({len(s)} scenarios; count in brackets)")
    ax = fig.add_subplot(grid[2, 2])
    _bars(ax, by_speed, "success rate by speed")
    ax.legend(fontsize=8, loc="lower right")
    fig.suptitle(_title(case), fontsize=11)
    return fig
