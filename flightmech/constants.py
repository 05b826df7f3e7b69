"""Physical constants used throughout flightmech (SI units).

References
----------
docs/model.md §1: g = 9.80665 m/s² throughout; every printed digit of the notes that depends on g
fits it.
"""

G0 = 9.80665
"""Standard acceleration of gravity [m/s²] (exact, CGPM 1901)."""
