# Numerical edge case for tests/test_edge_cases.py and docs/edge-cases.md: spiral root almost zero (-1e-8 1/s)
# A derivative-level file (primed list, Ixz = 0, alpha_e = theta_e = 0, q_e = 0), so that the
# state matrix is exactly the listed numbers with g cos(theta)/V = g/V (V = 242.54 m/s):
#   A = [[0, 0, 1, 0], [g/V, Y_beta/V, 0, -1], [0, l_beta, l_p, l_r], [0, n_beta, n_p, n_r]].
# Expected: pattern standard, spiral -1.0e-8 1/s (stable), roll -1.5253, dutch roll -0.31736 +- 2.2363i.
name: "edge case: spiral root almost zero (-1e-8 1/s)"
description: >-
  l_r = 0.3999996150829662 puts A4 just above zero: a stable spiral of -1.0e-8 1/s (T_half 6.9e7 s, about 2.2 years), small but resolved (far above the neutral tolerance 1e-10 max|root|).
source: >-
  Constructed (not an aircraft): the derivatives place the roots of det(sI - A); the test
  checks them against numpy.linalg.eigvals of the matrix above.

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
  l_r: 0.3999996150829662 1/s
  n_r: -0.5 1/s
  Y_delta_a_V: 0 1/s
  l_delta_a: -80 1/s^2
  n_delta_a: -2 1/s^2
  Y_delta_r_V: 0.02 1/s
  l_delta_r: 4 1/s^2
  n_delta_r: -3.5 1/s^2

limits:
  delta_a: 20 deg
  delta_r: 25 deg

handling:
  class: IV
  category: A

condition:
  altitude: 30000 ft
  mach: 0.8
  alpha: 0 deg
