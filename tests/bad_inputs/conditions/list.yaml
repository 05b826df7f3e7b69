# Condition file: a list where the mapping belongs.
- altitude: 20000 ft
- mach: 0.7
