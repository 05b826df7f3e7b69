"""U.S. Standard Atmosphere 1976 up to 86 km geometric (84.852 km geopotential).

The model is defined on geopotential altitude ``h`` by seven layers of linear temperature
(lapse rates -6.5, 0, +1.0, +2.8, 0, -2.8, -2.0 K/km from 0, 11, 20, 32, 47, 51 and 71 km), the
sea-level values T0 = 288.15 K and P0 = 101325 Pa, and the constants g0 = 9.80665 m/s^2,
R* = 8.31432 J/(mol*K) and M0 = 0.0289644 kg/mol. Pressure follows the barometric formula in
each layer; the pressures at the layer bases are derived from those constants, not tabulated.
Density is ``P / (R T)`` with ``R = R*/M0`` and the speed of sound ``sqrt(gamma R T)``. The first
layer is extended down to -5 km as in the standard.

Altitudes are geopotential by default; ``isa(z, geometric=True)`` first converts a geometric
altitude with ``h = r0 z / (r0 + z)``, r0 = 6356766 m. (At 65000 ft the two differ by 62 m, and
the density by 1 %.)

References
----------
U.S. Standard Atmosphere, 1976, NOAA-S/T 76-1562 (NASA-TM-X-74335), U.S. Government Printing
Office, Washington, D.C., 1976.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from flightmech.constants import G0
from flightmech.errors import AtmosphereRangeError, Problem

__all__ = [
    "H_MIN",
    "H_MAX",
    "Z_MIN",
    "Z_MAX",
    "R_STAR",
    "M0",
    "R_AIR",
    "GAMMA",
    "T0",
    "P0",
    "R_EARTH",
    "Atmosphere",
    "isa",
    "geometric_to_geopotential",
    "geopotential_to_geometric",
]

H_MIN = -5000.0
"""Lowest geopotential altitude of the model [m]."""
H_MAX = 84852.0
"""Highest geopotential altitude of the model [m] (86 km geometric)."""
Z_MIN = -5000.0
"""Lowest geometric altitude accepted with ``geometric=True`` [m]."""
Z_MAX = 86000.0
"""Highest geometric altitude accepted with ``geometric=True`` [m]."""

R_STAR = 8.31432
"""Universal gas constant as adopted by US 1976 [J/(mol*K)]."""
M0 = 0.0289644
"""Mean molar mass of sea-level air [kg/mol]."""
R_AIR = R_STAR / M0
"""Specific gas constant of air, R*/M0 = 287.05307 [J/(kg*K)]."""
GAMMA = 1.4
"""Ratio of specific heats of air [-]."""
T0 = 288.15
"""Sea-level temperature [K]."""
P0 = 101325.0
"""Sea-level pressure [Pa]."""
R_EARTH = 6356766.0
"""Effective Earth radius for geopotential altitude [m]."""

# Layer bases: geopotential altitude [m] and lapse rate [K/m].
_H_BASE = np.array([0.0, 11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0])
_LAPSE = np.array([-6.5, 0.0, 1.0, 2.8, 0.0, -2.8, -2.0]) * 1e-3
_GMR = G0 / R_AIR  # hydrostatic constant g0 M0 / R* [K/m]


def _layer_bases() -> tuple[np.ndarray, np.ndarray]:
    """Temperature [K] and pressure [Pa] at the base of each layer, from the definition."""
    t_base = np.empty_like(_H_BASE)
    p_base = np.empty_like(_H_BASE)
    t_base[0], p_base[0] = T0, P0
    for i in range(1, len(_H_BASE)):
        dh = _H_BASE[i] - _H_BASE[i - 1]
        lapse, t = _LAPSE[i - 1], t_base[i - 1]
        t_base[i] = t + lapse * dh
        if lapse == 0.0:
            p_base[i] = p_base[i - 1] * np.exp(-_GMR * dh / t)
        else:
            p_base[i] = p_base[i - 1] * (t / t_base[i]) ** (_GMR / lapse)
    return t_base, p_base


_T_BASE, _P_BASE = _layer_bases()


@dataclass(frozen=True)
class Atmosphere:
    """Standard-atmosphere state at one altitude or an array of altitudes.

    Attributes
    ----------
    altitude : float or numpy.ndarray
        Geopotential altitude [m] (converted from geometric if ``isa(..., geometric=True)``).
    temperature : float or numpy.ndarray
        Static temperature [K].
    pressure : float or numpy.ndarray
        Static pressure [Pa].
    density : float or numpy.ndarray
        Density [kg/m^3].
    speed_of_sound : float or numpy.ndarray
        Speed of sound [m/s].
    """

    altitude: float | np.ndarray
    temperature: float | np.ndarray
    pressure: float | np.ndarray
    density: float | np.ndarray
    speed_of_sound: float | np.ndarray


def geometric_to_geopotential(z):
    """Geopotential altitude of a geometric altitude.

    Parameters
    ----------
    z : float or array_like
        Geometric altitude above mean sea level [m].

    Returns
    -------
    float or numpy.ndarray
        Geopotential altitude ``r0 z / (r0 + z)`` [m].
    """
    z_arr = np.asarray(z, dtype=float)
    h = R_EARTH * z_arr / (R_EARTH + z_arr)
    return float(h) if h.ndim == 0 else h


def geopotential_to_geometric(h):
    """Geometric altitude of a geopotential altitude.

    Parameters
    ----------
    h : float or array_like
        Geopotential altitude [m].

    Returns
    -------
    float or numpy.ndarray
        Geometric altitude ``r0 h / (r0 - h)`` [m].
    """
    h_arr = np.asarray(h, dtype=float)
    z = R_EARTH * h_arr / (R_EARTH - h_arr)
    return float(z) if z.ndim == 0 else z


def _format_m(x: float) -> str:
    return f"{x:.10g} m" if np.isfinite(x) else f"{x}"


def _check_range(alt: np.ndarray, low: float, high: float, kind: str) -> None:
    with np.errstate(invalid="ignore"):
        bad = ~((alt >= low) & (alt <= high))  # also catches nan
    if not np.any(bad):
        return
    index = tuple(int(i) for i in np.argwhere(bad)[0])
    got = _format_m(float(alt[index]))
    if alt.ndim == 1:
        got += f" at index {index[0]}"
    elif alt.ndim > 1:
        got += f" at index {index}"
    raise AtmosphereRangeError(
        Problem(
            "altitude outside the atmosphere model "
            f"(expected {low:.0f} m to {high:.0f} m {kind}, got {got})"
        )
    )


def isa(altitude, *, geometric: bool = False) -> Atmosphere:
    """US Standard Atmosphere 1976 at the given altitude(s).

    Parameters
    ----------
    altitude : float or array_like
        Altitude above mean sea level [m], geopotential unless *geometric* is true.
    geometric : bool, optional
        Take *altitude* as geometric and convert it to geopotential first (default False).

    Returns
    -------
    Atmosphere
        Geopotential altitude [m], temperature [K], pressure [Pa], density [kg/m^3] and speed
        of sound [m/s]. Python floats for scalar input, arrays of the input's shape otherwise.

    Raises
    ------
    AtmosphereRangeError
        If an altitude is not finite or outside -5000 m to 84852 m geopotential (-5000 m to
        86000 m geometric), with the message ``altitude outside the atmosphere model (expected
        -5000 m to 84852 m geopotential, got 90000 m)`` (``got 90000 m at index 3`` for arrays).

    Examples
    --------
    >>> round(isa(9144.0).density, 5)
    0.45831
    """
    alt = np.asarray(altitude, dtype=float)
    if geometric:
        _check_range(alt, Z_MIN, Z_MAX, "geometric")
        h = R_EARTH * alt / (R_EARTH + alt)
    else:
        _check_range(alt, H_MIN, H_MAX, "geopotential")
        h = alt

    layer = np.clip(np.searchsorted(_H_BASE, h, side="right") - 1, 0, len(_H_BASE) - 1)
    h_b, lapse, t_b, p_b = _H_BASE[layer], _LAPSE[layer], _T_BASE[layer], _P_BASE[layer]
    temperature = t_b + lapse * (h - h_b)
    isothermal = lapse == 0.0
    safe_lapse = np.where(isothermal, 1.0, lapse)
    pressure = np.where(
        isothermal,
        p_b * np.exp(-_GMR * (h - h_b) / t_b),
        p_b * (t_b / temperature) ** (_GMR / safe_lapse),
    )
    density = pressure / (R_AIR * temperature)
    speed_of_sound = np.sqrt(GAMMA * R_AIR * temperature)

    if alt.ndim == 0:
        return Atmosphere(
            float(h), float(temperature), float(pressure), float(density), float(speed_of_sound)
        )
    return Atmosphere(np.asarray(h, dtype=float), temperature, pressure, density, speed_of_sound)
