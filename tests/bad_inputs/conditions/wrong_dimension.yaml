# Condition file: a speed where the altitude belongs.
altitude: 250 kt
