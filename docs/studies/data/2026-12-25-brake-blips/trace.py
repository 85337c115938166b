"""One replayed case's controller trace: the features the brake decision reads, the
commands, the forces at the wheels and the yaw, every 50 ms.

    trace.py REPLAY.h5 CASE [T_END_S]
"""
import sys

import h5py

f = h5py.File(sys.argv[1], 'r')
k = int(sys.argv[2])
t_end = float(sys.argv[3]) if len(sys.argv) > 3 else 3.0
s = f['summary'][k]
print(f"case {k}: {s['surface'].decode()} {s['speed_kmh']:.0f} km/h, lead {s['obstacle_speed_kmh']:.0f} km/h, "
      f"gap {s['gap_m']:.2f} m (braking alone needs {s['braking_gap_m']:.2f} m); controller {s['fuzzy_outcome'].decode()}, "
      f"final heading {s['fuzzy_final_heading_rad']:.4f} rad; full braking {s['brake_outcome'].decode()}")
g = f['cases'][f'{k:06d}']['fuzzy']
c, t = g['controls'], g['trajectory']
print("  t_s brake_ratio steer_cmd_deg brake_cmd_n brake_wheels_n fy_f_n fy_r_n r_radps psi_rad vx_mps")
for i in range(0, len(c['t_s']), 5):
    if c['t_s'][i] > t_end:
        break
    print(f"{c['t_s'][i]:5.2f} {c['feature_brake_ratio'][i]:11.3f} {c['steer_cmd_rad'][i] * 57.29578:13.2f} "
          f"{c['brake_cmd_n'][i]:11.0f} {t['brake_n'][i]:14.0f} {t['fy_f_n'][i]:6.0f} {t['fy_r_n'][i]:6.0f} "
          f"{t['r_radps'][i]:7.4f} {t['psi_rad'][i]:7.4f} {t['vx_mps'][i]:6.2f}")
