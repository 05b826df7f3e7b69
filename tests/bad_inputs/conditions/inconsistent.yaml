# Condition file: Mach and speed disagree.
condition:
  altitude: 20000 ft
  mach: 0.7
  speed: 300 kt
