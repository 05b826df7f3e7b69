"""flightmech: lateral-directional flight mechanics of an aircraft described in a YAML file.

A library of pure functions over frozen dataclasses, SI units and radians inside. The command
line lives in the separate ``flightmech_cli`` package (the ``fm`` command).
"""

__version__ = "0.1.0"
