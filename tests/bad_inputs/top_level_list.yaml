# A YAML list where the aircraft mapping belongs.
- name: Test aircraft
- geometry: {S: 260, l: 6.61}
