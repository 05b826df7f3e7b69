# Mirage III of note 001 (simplified and complete lateral-directional motion, transfer
# functions, the effect of pitch rate at n = 4). The notes give only dimensional derivatives,
# no geometry, mass or lift data: this is a derivative-level file.
name: Mirage III
description: >-
  Fighter of note 001 at 30 000 ft, Mach 0.8: primed (Ixz-coupled) derivative list of the
  complete motion, usable at any load factor through the pitch-rate terms.
source: >-
  Note 001 §7 "Aplicação ao Mirage" (primed derivatives, alpha_e = 3.838 deg); inertias from
  docs/reference-cases.md, case R6 (Ix 9000, Iy 54000, Iz 60000, Ixz 1800 kg*m^2: printed nowhere, but consistent
  with every Mirage list in the notes — the I_xz-free list of §6 within 0.03 % and the n = 4
  list of §7 within 0.1 %). Corrections applied (docs/reference-cases.md, correction 6): n_p = +4.6235e-3 (printed
  x10^3), n_r = -0.6362 (printed +0.6362). Lift curve fitted (docs/reference-cases.md, case R7): linear in
  (alpha - alpha_0) with alpha_0 = 0.01733 deg, which gives 3.838 deg at n = 1 and 15.3 deg at
  n = 4 as the notes print. Control limits and handling class: not in the notes (typical
  fighter values, stated as such).

conventions:
  angle_basis: per_rad
  aileron: stick_left
  rudder: left_pedal

mass:
  # m is not given by the notes; for a derivative-level file it cancels (side force is given
  # per unit mass), so it is omitted and a unit mass is used internally.
  Ix: 9000 kg*m^2              # docs/reference-cases.md, case R6 (inferred)
  Iy: 54000 kg*m^2             # docs/reference-cases.md, case R6 (inferred)
  Iz: 60000 kg*m^2             # docs/reference-cases.md, case R6 (inferred)
  Ixz: 1800 kg*m^2             # docs/reference-cases.md, case R6 (inferred)

derivatives:
  primed: true                 # note 001 §7 lists the Ixz-coupled l_x, n_x
  # reference: the condition below (level flight, q_e = 0), so p and r derivatives are aerodynamic
  Y_beta_V: -0.16223 1/s
  l_beta: -12.988 1/s^2
  n_beta: 5.9807 1/s^2
  l_p: -1.531 1/s
  n_p: 4.6235e-3 1/s           # correction 6: printed 4.6235 x 10^3
  l_r: 0.24042 1/s
  n_r: -0.6362 1/s             # correction 6: printed +0.6362
  Y_delta_a_V: 2.7039e-3 1/s
  l_delta_a: -85.438 1/s^2
  n_delta_a: -2.5631 1/s^2
  Y_delta_r_V: 2.0279e-2 1/s
  l_delta_r: 4.4001 1/s^2
  n_delta_r: -3.4773 1/s^2

lift:
  alpha_1g: 3.838 deg          # note 001 §7: alpha_e = theta_e = 3.838 deg at n = 1
  alpha_zero_lift: 0.01733 deg # docs/reference-cases.md, case R7: fitted so that alpha_e(n = 4) = 15.3 deg

limits:                        # not in the notes: typical fighter travel
  delta_a: 20 deg
  delta_r: 25 deg

handling:                      # not in the notes: class IV (high-manoeuvrability), category A
  class: IV
  category: A

condition:
  altitude: 30000 ft           # note 001 prints "9120 m"; it is 30 000 ft (correction 9)
  mach: 0.8                    # V = 242.54 m/s (printed 242.5)
  load_factor: 1
