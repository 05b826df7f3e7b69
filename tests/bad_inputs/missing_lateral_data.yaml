# Neither aerodynamics nor derivatives.
name: Test aircraft
geometry:
  S: 260 m^2
  l: 6.61 m
mass:
  m: 120000 kg
  Ix: 5.50e6 kg*m^2
  Iy: 9.72e6 kg*m^2
  Iz: 14.50e6 kg*m^2
  Ixz: 0 kg*m^2
lift:
  alpha_1g: 3.838 deg
condition:
  altitude: 30000 ft
  mach: 0.8
