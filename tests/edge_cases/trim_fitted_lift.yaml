# Numerical edge case for tests/test_edge_cases.py and docs/edge-cases.md: singular trims of a
# fitted lift curve (derivative-level file, lift.alpha_1g). The derivatives of no_side_force.yaml
# with Y_beta/V -0.16 (modes standard) and a lift curve through alpha = 2 deg at n = 1.
# Expected: -n 1 trims alpha_e = 2 deg; -n 40 needs alpha = 80 deg (trims, |alpha| < 90 deg);
# -n 50 needs 100 deg: no trim (exit 1); --speed 0.01kt needs alpha = 4.4e9 deg: no trim (exit 1).
name: "edge case: fitted lift at its trim limits"
description: >-
  Constructed derivative list with a fitted lift curve alpha_e(n) = n alpha_1g q_ref / q (alpha_0 =
  0); used to drive the no-drag trim L = n m g beyond 90 deg (large n, speed near zero).
source: >-
  Constructed (not an aircraft), like the other files of tests/edge_cases.

mass:
  Ix: 9000 kg*m^2
  Iy: 54000 kg*m^2
  Iz: 60000 kg*m^2
  Ixz: 0 kg*m^2

derivatives:
  primed: true
  Y_beta_V: -0.16 1/s
  l_beta: -4 1/s^2
  n_beta: 5 1/s^2
  l_p: -1.5 1/s
  n_p: 0 1/s
  l_r: 0.2 1/s
  n_r: -0.5 1/s
  Y_delta_a_V: 0 1/s
  l_delta_a: -80 1/s^2
  n_delta_a: -2 1/s^2
  Y_delta_r_V: 0.02 1/s
  l_delta_r: 4 1/s^2
  n_delta_r: -3.5 1/s^2

lift:
  alpha_1g: 2 deg

limits:
  delta_a: 20 deg
  delta_r: 25 deg

condition:
  altitude: 30000 ft
  mach: 0.8
  load_factor: 1
