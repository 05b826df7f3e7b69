# Numerical edge case for tests/test_edge_cases.py and docs/edge-cases.md: a file whose own
# condition has no trim. The aircraft of trim_drag_polar.yaml (note 001 fictitious Mach-2
# aircraft, docs/reference-cases.md, case R8, with control derivatives added) at Mach 0.5 instead of 2, and without
# its drag polar: the lift needed at 65 000 ft (1/2 rho V^2 = 987 Pa) takes an alpha of 95 deg on
# the linear lift curve, and without drag data no thrust can carry part of the weight. (With the
# drag polar the aircraft trims at Mach 0.5, alpha 50.5 deg, the thrust carrying part of the
# weight.)
# Expected: every command exits 1 with "no longitudinal trim at n = 1 (1/2 rho V^2 = 986.9 Pa)";
# with --mach 2 they all succeed (R8 trim).
name: "edge case: no trim at its own condition"
description: >-
  R8 aircraft (note 001 fictitious Mach-2 aircraft) with control derivatives added, at Mach 0.5:
  too slow at 65 000 ft for the trim of its linear lift (no drag data: the thrust is not modelled).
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

limits:
  delta_a: 20 deg
  delta_r: 25 deg

condition:
  altitude: 65000 ft
  mach: 0.5
  load_factor: 1
