# Condition file: a typo of altitude.
altitud: 20000 ft
mach: 0.7
