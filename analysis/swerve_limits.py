"""docs/method.md §8's physical limits as smooth curves over speed, for the grid plot.

For an obstacle standing still or moving at constant speed the limits are the
closed forms of docs/method.md §8 with the closing speed c = v0 − v_obj in place of v0
(in the obstacle's frame the ego starts at c and every formula holds as for a
static obstacle; the ego's own stop does not matter because the relative travel
peaks when the ego has slowed to v_obj):

  braking       c·delay + c²/(2 μ g)
  steering      c·(delay + sqrt(2 s/(μ g)))
  lane change   c·(delay + sqrt(4 s/(μ g)))
  combined      min over θ of c·delay + [c t − ½ μ g cosθ t²,  t = sqrt(2 s/(μ g sinθ))],
                or c·delay + c²/(2 μ g cosθ) when the relative motion stops before t.

These agree with generator/manoeuvre/limits.cpp (tests/test_analysis.py checks
them against the per-case values in /summary). An obstacle that itself brakes
has no such closed form; for those the caller interpolates the per-case values.
"""
import numpy as np

GOLDEN = (np.sqrt(5.0) - 1.0) / 2.0


def required_shift_m(car_width_m, obstacle_width_m, obstacle_offset_m, margin_m):
    """Sideways shift that clears the obstacle; 0 when it is not in the path."""
    return max(0.0, 0.5 * car_width_m + 0.5 * obstacle_width_m + margin_m - abs(obstacle_offset_m))


def _combined_at(c, a, s, theta):
    """Relative travel up to the shift time at force direction theta (0 < theta < pi/2)."""
    ax = a * np.cos(theta)
    t = np.sqrt(2.0 * s / (a * np.sin(theta)))
    moving = c > ax * t  # the relative motion has not stopped at t
    return np.where(moving, c * t - 0.5 * ax * t * t, c * c / (2.0 * ax))


def limit_gaps_m(speed_kmh, obstacle_speed_kmh, mu, gravity_mps2, shift_m, delay_s):
    """Dict of braking, steering, lane_change and combined gaps [m], arrays over speed_kmh."""
    v0 = np.asarray(speed_kmh, dtype=float) / 3.6
    c = np.maximum(v0 - obstacle_speed_kmh / 3.6, 0.0)
    zero = np.zeros_like(c)
    if shift_m <= 0.0:
        return {"braking": zero, "steering": zero, "lane_change": zero, "combined": zero}
    if mu <= 0.0:
        inf = np.where(c > 0.0, np.inf, 0.0)
        return {"braking": inf, "steering": inf, "lane_change": inf, "combined": inf}
    a = mu * gravity_mps2
    held = c * delay_s
    braking = held + c * c / (2.0 * a)
    steering = held + c * np.sqrt(2.0 * shift_m / a)
    lane_change = held + c * np.sqrt(4.0 * shift_m / a)

    # Coarse grid over theta, then golden section between the best point's
    # neighbours (the function has a kink where the motion stops just at t,
    # so only values are compared). The ends are braking and steering exactly.
    n = 256
    thetas = np.linspace(0.0, 0.5 * np.pi, n + 1)[1:-1]
    values = _combined_at(c[:, None], a, shift_m, thetas[None, :])
    best = np.argmin(values, axis=1)
    step = thetas[1] - thetas[0]
    lo = np.maximum(thetas[best] - step, 1e-9)
    hi = np.minimum(thetas[best] + step, 0.5 * np.pi - 1e-9)
    for _ in range(80):
        x1 = hi - GOLDEN * (hi - lo)
        x2 = lo + GOLDEN * (hi - lo)
        left = _combined_at(c, a, shift_m, x1) < _combined_at(c, a, shift_m, x2)
        hi = np.where(left, x2, hi)
        lo = np.where(left, lo, x1)
    inner = _combined_at(c, a, shift_m, 0.5 * (lo + hi))
    combined = held + np.minimum(np.minimum(inner, c * c / (2.0 * a)), c * np.sqrt(2.0 * shift_m / a))
    return {"braking": braking, "steering": steering, "lane_change": lane_change, "combined": combined}
