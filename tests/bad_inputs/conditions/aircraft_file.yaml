# An aircraft file given as a condition file (issue 15 item 16): said once, not once per key.
name: Small aircraft
geometry:
  S: 20 m^2
  l: 4 m
mass:
  m: 5000 kg
  Ix: 4000 kg*m^2
  Iy: 20000 kg*m^2
  Iz: 22000 kg*m^2
aerodynamics:
  CY_beta: -0.6
  Cl_beta: -0.05
  Cl_p: -0.4
  Cl_r: 0.1
  Cn_beta: 0.1
  Cn_p: -0.02
  Cn_r: -0.15
condition:
  altitude: 20000 ft
  mach: 0.7
