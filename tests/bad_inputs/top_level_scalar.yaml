# A plain text where the aircraft mapping belongs.
Test aircraft, S = 260 m^2, l = 6.61 m
