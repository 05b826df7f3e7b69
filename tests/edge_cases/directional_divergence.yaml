# Numerical edge case for tests/test_edge_cases.py and docs/edge-cases.md: directional divergence (n_beta < 0, two unstable real roots)
# A derivative-level file (primed list, Ixz = 0, alpha_e = theta_e = 0, q_e = 0), so that the
# state matrix is exactly the listed numbers with g cos(theta)/V = g/V (V = 242.54 m/s):
#   A = [[0, 0, 1, 0], [g/V, Y_beta/V, 0, -1], [0, l_beta, l_p, l_r], [0, n_beta, n_p, n_r]].
# Expected: pattern four_real, dutch roll +1.057 and -1.8515, spiral +0.041127 (UNSTABLE), roll -1.4066.
name: "edge case: directional divergence (n_beta < 0, two unstable real roots)"
description: >-
  n_beta = -2 (weathercock instability): the dutch roll has no restoring moment and splits into a divergent real root +1.057 and a decaying one -1.8515; the spiral +0.041127 diverges too.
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
  n_beta: -2 1/s^2
  l_p: -1.5 1/s
  n_p: 0 1/s
  l_r: 0.4 1/s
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
