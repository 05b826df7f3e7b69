# Numerical edge case for tests/test_edge_cases.py and docs/edge-cases.md: singular trims of a
# drag polar. The fictitious Mach-2 aircraft of note 001 (aircraft/mach2.yaml, docs/reference-cases.md, case R8) with
# control derivatives added, so that every command has something to compute.
# Expected: at n = 1 the R8 trim (alpha 5.8275 deg, F 12 987.9 N); -n 0 trims (alpha -0.018 deg,
# q_e = -g/V); -n 1000, -n 1e6 and --speed 1e-6 have no trim (exit 1; before the fix -n 1e6 gave
# alpha = 5.96e6 deg); fm turn --bank 89.99: the full model cannot trim at n = 5730 (flagged).
name: "edge case: drag polar at its trim limits"
description: >-
  R8 aircraft (note 001 fictitious Mach-2 aircraft) with control derivatives added; used to drive
  the trim L + F sin(alpha + alpha_F) = n m g, F cos(alpha + alpha_F) = D to its singular cases.
source: >-
  aircraft/mach2.yaml (note 001, docs/reference-cases.md, case R8); the control derivatives are invented for the tests.

geometry:
  S: 25 m^2
  l: 5 m

mass:
  m: 8000 kg
  Ix: 4500 kg*m^2
  Iy: 65000 kg*m^2
  Iz: 69500 kg*m^2
  Ixz: 5750 kg*m^2

aerodynamics:
  CY_beta: -0.6
  Cl_beta: -0.03
  Cn_beta: 0.08
  Cl_p: -0.12
  Cn_p: 0.055
  Cl_r: 0.06
  Cn_r: -0.7
  CY_delta_r: 0.1
  Cl_delta_a: -0.05
  Cn_delta_a: -0.005
  Cl_delta_r: 0.01
  Cn_delta_r: -0.06

lift:
  CL0: 0
  CL_alpha: 0.0333333333333333333 per deg   # CL = alpha / 30, alpha in degrees

drag:
  CD0: 0.0175
  k: 0.4

thrust:
  angle: 2 deg

limits:
  delta_a: 20 deg
  delta_r: 25 deg

condition:
  altitude: 65000 ft
  mach: 2
  load_factor: 1
