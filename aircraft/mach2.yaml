# The fictitious Mach-2 aircraft of note 001 (effect of pitch rate, n = 1 and n = -1).
# Full raw data: coefficients, drag polar, thrust line. No control derivatives are given.
name: Fictitious Mach-2 aircraft
description: >-
  Aircraft of note 001 flying at 65 000 ft and Mach 2, with full coefficient, lift, drag and
  thrust-line data; the note trims it at n = 1 and n = -1.
source: >-
  Note 001 §7, "avião fictício": m, inertias (body axes), S, l, drag polar, CL = alpha/30
  (alpha in deg), thrust line alpha_F = 2 deg, lateral coefficients. No corrections to the data;
  altitude taken as geopotential (ISA rho 0.090683, the note rounds to 0.0907: correction 9). The
  note gives no control derivatives: they are zero here, so transfer functions are zero.

conventions:
  rate_normalisation: l/V
  angle_basis: per_rad

geometry:
  S: 25 m^2
  l: 5 m

mass:
  m: 8000 kg
  Ix: 4500 kg*m^2              # 0.45e4
  Iy: 65000 kg*m^2             # 6.5e4
  Iz: 69500 kg*m^2             # 6.95e4
  Ixz: 5750 kg*m^2             # 5.75e3

aerodynamics:
  CY_beta: -0.6
  Cl_beta: -0.03
  Cn_beta: 0.08
  Cl_p: -0.12
  Cn_p: 0.055
  Cl_r: 0.06
  Cn_r: -0.7

lift:
  CL0: 0
  CL_alpha: 0.0333333333333333333 per deg   # CL = alpha / 30, alpha in degrees

drag:
  CD0: 0.0175                  # CD = 0.0175 + 0.4 CL^2
  k: 0.4

thrust:
  angle: 2 deg                 # alpha_F: thrust line at alpha + 2 deg to the velocity

handling:                      # not in the notes: class IV, category B (supersonic cruise)
  class: IV
  category: B

condition:
  altitude: 65000 ft           # ISA geopotential: rho 0.090683 kg/m^3, a 295.07 m/s
  mach: 2                      # V = 590.14 m/s
  load_factor: 1
