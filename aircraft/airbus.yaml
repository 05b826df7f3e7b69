# Airbus of the steady-turn note (note 000), also used in note 001 (simplified and complete
# lateral motion). Every number below is from note 000's example table unless a comment says
# otherwise; corrections are those of docs/reference-cases.md.
name: Airbus (turn note)
description: >-
  Transport aircraft of the steady-turn example ("AIRBUS em curva padrão"), cruising at
  30 000 ft and Mach 0.8. Raw coefficient table, reference length l = 6.61 m (not the span).
source: >-
  Note 000, example table (coefficients, geometry, mass, inertias); note 001 §7 (alpha_e, F_e).
  Corrections applied: Cl_p = -13 (the table prints -1.3: correction 1 — the printed l_p = -1.492
  and L_p = -8.2079e6 need -13); Ix = 5.50e6 and Iz = 14.50e6 kg*m^2 (the table prints 5.55e6
  and 14.51e6, but every printed Airbus derivative list was computed with 5.50e6 / 14.50e6:
  docs/reference-cases.md, case R1 and correction 12). Ixz = 0 as note 000 states ("apenas nesse caso"); the complete
  motion list of note 001 implies Ixz ≈ -3.30e4 kg*m^2 (docs/reference-cases.md, case R5). Control limits and the
  handling-qualities class are not in the notes: typical transport values, stated as such.

conventions:
  rate_normalisation: l/V      # the notes: rates as p*l/V, r*l/V; moments on l
  angle_basis: per_rad
  aileron: stick_left          # delta_a > 0 is stick to the left (Cl_delta_a < 0)
  rudder: left_pedal           # delta_r > 0 is left pedal (Cn_delta_r < 0)

geometry:
  S: 260 m^2                   # note 000 table
  l: 6.61 m                    # note 000 table: reference length of the lateral coefficients

mass:
  m: 120000 kg                 # note 000 table
  Ix: 5.50e6 kg*m^2            # docs/reference-cases.md, case R1: the printed derivatives need 5.50e6 (table: 5.55e6)
  Iy: 9.72e6 kg*m^2            # note 000 table
  Iz: 14.50e6 kg*m^2           # docs/reference-cases.md, case R1: the printed derivatives need 14.50e6 (table: 14.51e6)
  Ixz: 0 kg*m^2                # note 000: "I_xz = 0 (apenas nesse caso)"

aerodynamics:                  # note 000 table, body axes, per rad
  CY_beta: -1.5
  CY_delta_a: 0.05
  CY_delta_r: 0.3
  Cl_beta: -1.3
  Cl_p: -13                    # correction 1: printed -1.3
  Cl_r: 2.9
  Cl_delta_a: -0.33
  Cl_delta_r: 0.25
  Cn_beta: 1.75
  Cn_p: -1.5
  Cn_r: -7.5
  Cn_delta_a: -0.125
  Cn_delta_r: -1.00

lift:
  # The notes give no Airbus lift data, only alpha_e = theta_e = 3.838 deg in level flight at the
  # condition below (note 001 §7). A lift curve through the origin is fitted to it, so alpha_e at
  # load factor n is n * 3.838 deg at this condition (documented as fitted).
  alpha_1g: 3.838 deg

limits:                        # not in the notes: typical transport-aircraft travel
  delta_a: 25 deg
  delta_r: 30 deg

handling:                      # not in the notes: MIL-F-8785C class III (large transport),
  class: III                   # category B (cruise)
  category: B

condition:
  altitude: 30000 ft           # ISA geopotential: rho 0.45831 kg/m^3, a 303.17 m/s
  mach: 0.8                    # V = 242.54 m/s (note 000 prints 242.84: correction 9)
  load_factor: 1
  thrust: 85057 N              # note 001 §7, F_e (stated; the notes give no Airbus drag)
