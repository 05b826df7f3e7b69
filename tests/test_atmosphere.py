"""Tests of flightmech.atmosphere (U.S. Standard Atmosphere 1976).

Reference values
----------------
* [US76] U.S. Standard Atmosphere, 1976, NOAA-S/T 76-1562 (NASA-TM-X-74335): layer table
  (bases 0, 11, 20, 32, 47, 51, 71 km geopotential; lapse rates -6.5, 0, +1.0, +2.8, 0, -2.8,
  -2.0 K/km), sea-level values 288.15 K, 101325 Pa, 1.2250 kg/m^3, 340.29 m/s, and table values
  at the layer bases to 5 significant digits (as quoted in the brief; each digit is confirmed by
  [PDAS] and [AV8N] below).
* [PDAS] R. L. Carmichael, Public Domain Aeronautical Software, "A Computer Program for
  Calculating Pressures at the Boundaries of the Layers of the U.S. Standard Atmosphere 1976"
  (PDAS web site; mirrored at github.com/kurtsansom/pdas, docs/source/atmospressure.rst):
  ratios P/P0 and rho/rho0 at the layer bases to 13 digits, computed with g0 = 9.80665,
  M0 = 28.9644, R* = 8.31432; and "A Precise Definition of the U.S. Standard Atmosphere 1976 to
  86 kilometers" (same mirror, docs/source/atmosdef.rst) for the layer table.
* [AV8N] J. S. Denker, "Altimetry", av8n.com/physics/altimetry.htm, table of the ISA layers:
  22632.1 Pa / 0.363918 kg/m^3 at 11 km, 5474.89 / 0.088035 at 20 km, 868.019 / 0.013225 at
  32 km, 110.906 at 47 km, 66.9389 at 51 km, 3.95642 at 71 km.
* [NOTES] The project's worked examples at 30000 ft and 65000 ft (geopotential).
"""

from __future__ import annotations

import math
from decimal import Decimal

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from flightmech.atmosphere import (
    GAMMA,
    H_MAX,
    H_MIN,
    M0,
    P0,
    R_AIR,
    R_EARTH,
    R_STAR,
    T0,
    Z_MAX,
    Z_MIN,
    Atmosphere,
    geometric_to_geopotential,
    geopotential_to_geometric,
    isa,
)
from flightmech.errors import AtmosphereRangeError, InputError

FT = 0.3048


def assert_printed(value: float, printed: str) -> None:
    """Assert that *value* rounds to *printed* (within half a unit of its last digit)."""
    ref = Decimal(printed)
    half_ulp = Decimal(5) * Decimal(10) ** (ref.as_tuple().exponent - 1)
    assert abs(Decimal(repr(float(value))) - ref) <= half_ulp, f"{value!r} does not print {printed}"


# ---------------------------------------------------------------------------------------------
# Constants
# ---------------------------------------------------------------------------------------------


def test_constants():
    assert (H_MIN, H_MAX) == (-5000.0, 84852.0)
    assert (T0, P0, GAMMA, R_EARTH) == (288.15, 101325.0, 1.4, 6356766.0)
    assert (R_STAR, M0) == (8.31432, 0.0289644)
    assert R_AIR == R_STAR / M0
    assert_printed(R_AIR, "287.0531")


# ---------------------------------------------------------------------------------------------
# [NOTES] worked examples
# ---------------------------------------------------------------------------------------------


def test_notes_30000_ft():
    atm = isa(30000 * FT)
    assert_printed(atm.density, "0.45831")
    assert_printed(atm.speed_of_sound, "303.17")
    assert_printed(0.8 * atm.speed_of_sound, "242.54")


def test_notes_65000_ft():
    atm = isa(65000 * FT)
    # The notes print 0.090683; the exact US 1976 model gives 0.0906837 (the notes' last digit
    # matches P(11 km) rounded to 22632 Pa). Accept one unit in the last printed digit and pin
    # the exact-model value.
    assert atm.density == pytest.approx(0.090683, abs=1e-6)
    assert_printed(atm.density, "0.0906837")
    assert_printed(atm.speed_of_sound, "295.07")
    assert_printed(2.0 * atm.speed_of_sound, "590.14")


def test_geometric_65000_ft_is_different():
    geopotential = isa(65000 * FT)
    geometric = isa(65000 * FT, geometric=True)
    assert_printed(geometric.density, "0.0916")
    assert geometric.density > 1.005 * geopotential.density
    assert geometric.altitude == pytest.approx(geometric_to_geopotential(65000 * FT))
    assert geometric.altitude == pytest.approx(19750.44, abs=0.01)


# ---------------------------------------------------------------------------------------------
# Published table points [US76], [PDAS], [AV8N]
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("h", "temperature", "pressure", "density"),
    [
        (0.0, "288.15", "101325", "1.2250"),
        (11000.0, "216.65", "22632", "0.36392"),
        (20000.0, "216.65", "5474.9", "0.088035"),
        (32000.0, "228.65", "868.02", "0.013225"),
        (47000.0, "270.65", "110.91", "1.4275e-3"),
    ],
)
def test_us76_table(h, temperature, pressure, density):
    atm = isa(h)
    assert_printed(atm.temperature, temperature)
    assert_printed(atm.pressure, pressure)
    assert_printed(atm.density, density)


def test_sea_level_speed_of_sound():
    assert_printed(isa(0.0).speed_of_sound, "340.29")
    assert_printed(isa(0.0).speed_of_sound, "340.294")


@pytest.mark.parametrize(
    ("h", "temperature", "pressure_ratio", "density_ratio"),
    [
        (11000.0, 216.65, 0.2233611050922, 0.2970759401445),
        (20000.0, 216.65, 0.0540329501078, 0.0718651953546),
        (32000.0, 228.65, 0.0085666783593, 0.0107959255160),
        (47000.0, 270.65, 0.0010945601338, 0.0011653334659),
        (51000.0, 270.65, 0.0006606353133, 0.0007033514337),
        (71000.0, 214.65, 0.0000390468337, 0.0000524171681),
    ],
)
def test_layer_bases_pdas(h, temperature, pressure_ratio, density_ratio):
    atm, sea_level = isa(h), isa(0.0)
    assert atm.temperature == pytest.approx(temperature, rel=1e-14)
    assert atm.pressure / P0 == pytest.approx(pressure_ratio, rel=1e-11)
    assert atm.density / sea_level.density == pytest.approx(density_ratio, rel=1e-11)


def test_top_of_model_pdas():
    # [PDAS] at 84.852 km geopotential: T = 186.946 K, P/P0 = 0.0000036850095.
    atm = isa(H_MAX)
    assert atm.temperature == pytest.approx(186.946, abs=1e-9)
    assert atm.pressure / P0 == pytest.approx(3.6850095e-6, rel=1e-7)


@pytest.mark.parametrize(
    ("h", "pressure", "density"),
    [
        (11000.0, "22632.1", "0.363918"),
        (20000.0, "5474.89", "0.088035"),
        (32000.0, "868.019", "0.013225"),
        (47000.0, "110.906", None),
        (51000.0, "66.9389", None),
        (71000.0, "3.95642", None),
    ],
)
def test_av8n_table(h, pressure, density):
    atm = isa(h)
    assert_printed(atm.pressure, pressure)
    if density is not None:
        assert_printed(atm.density, density)


# ---------------------------------------------------------------------------------------------
# Consistency
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("boundary", [11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0])
def test_continuity_at_layer_boundaries(boundary):
    below, at, above = (isa(boundary + d) for d in (-1e-6, 0.0, 1e-6))
    for name in ("temperature", "pressure", "density", "speed_of_sound"):
        b, a, c = getattr(below, name), getattr(at, name), getattr(above, name)
        assert b == pytest.approx(a, rel=1e-9), name
        assert c == pytest.approx(a, rel=1e-9), name


def test_lapse_rates():
    layers = [
        (0.0, 11000.0, -6.5),
        (11000.0, 20000.0, 0.0),
        (20000.0, 32000.0, 1.0),
        (32000.0, 47000.0, 2.8),
        (47000.0, 51000.0, 0.0),
        (51000.0, 71000.0, -2.8),
        (71000.0, H_MAX, -2.0),
    ]
    for lo, hi, rate in layers:
        mid = 0.5 * (lo + hi)
        slope = (isa(mid + 100.0).temperature - isa(mid - 100.0).temperature) / 200.0
        assert slope * 1000.0 == pytest.approx(rate, abs=1e-9)


def test_below_sea_level_extends_the_troposphere():
    atm = isa(H_MIN)
    assert atm.temperature == pytest.approx(288.15 + 6.5 * 5.0)
    assert atm.pressure > P0


@given(h=st.floats(min_value=H_MIN, max_value=H_MAX))
def test_state_relations(h):
    atm = isa(h)
    assert atm.altitude == h
    assert atm.density == pytest.approx(atm.pressure / (R_AIR * atm.temperature), rel=1e-14)
    assert atm.speed_of_sound == pytest.approx(math.sqrt(GAMMA * R_AIR * atm.temperature))
    assert isa(min(h + 10.0, H_MAX)).pressure <= atm.pressure


# ---------------------------------------------------------------------------------------------
# Scalars and arrays
# ---------------------------------------------------------------------------------------------


def test_scalar_in_float_out():
    for value in (0, 1000.0, np.float64(9144.0), np.array(9144.0)):
        atm = isa(value)
        assert isinstance(atm, Atmosphere)
        for field in (atm.altitude, atm.temperature, atm.pressure, atm.density):
            assert type(field) is float
        assert type(atm.speed_of_sound) is float


def test_array_equals_scalar_loop():
    h = np.linspace(H_MIN, H_MAX, 1001)
    atm = isa(h)
    for name in ("altitude", "temperature", "pressure", "density", "speed_of_sound"):
        values = getattr(atm, name)
        assert isinstance(values, np.ndarray)
        assert values.shape == h.shape
        loop = np.array([getattr(isa(float(x)), name) for x in h])
        np.testing.assert_allclose(values, loop, rtol=1e-14, atol=0.0)


def test_array_shape_and_list_input():
    h = np.array([[0.0, 11000.0], [20000.0, 32000.0]])
    atm = isa(h)
    assert atm.density.shape == (2, 2)
    assert atm.density[1, 0] == pytest.approx(isa(20000.0).density, rel=1e-14)
    listed = isa([0.0, 9144.0])
    assert isinstance(listed.density, np.ndarray)
    np.testing.assert_allclose(listed.density, [isa(0.0).density, isa(9144.0).density])


def test_geometric_array_equals_scalar_loop():
    z = np.linspace(Z_MIN, Z_MAX, 101)
    atm = isa(z, geometric=True)
    loop = np.array([isa(float(x), geometric=True).pressure for x in z])
    np.testing.assert_allclose(atm.pressure, loop, rtol=1e-14)


# ---------------------------------------------------------------------------------------------
# Geometric and geopotential altitude
# ---------------------------------------------------------------------------------------------


def test_86_km_geometric_is_84852_m_geopotential():
    assert geometric_to_geopotential(86000.0) == pytest.approx(84852.0, abs=0.1)
    assert geopotential_to_geometric(84852.0) == pytest.approx(86000.0, abs=0.1)
    assert geometric_to_geopotential(0.0) == 0.0


@given(h=st.floats(min_value=-5000.0, max_value=90000.0))
def test_altitude_conversion_round_trip(h):
    assert geometric_to_geopotential(geopotential_to_geometric(h)) == pytest.approx(
        h, rel=1e-12, abs=1e-9
    )


def test_conversion_of_arrays():
    z = np.array([0.0, 10000.0, 86000.0])
    h = geometric_to_geopotential(z)
    assert isinstance(h, np.ndarray)
    np.testing.assert_allclose(geopotential_to_geometric(h), z, rtol=1e-13)
    assert type(geometric_to_geopotential(10000.0)) is float


# ---------------------------------------------------------------------------------------------
# Range errors
# ---------------------------------------------------------------------------------------------


def range_message(exc_info: pytest.ExceptionInfo) -> str:
    err = exc_info.value
    assert isinstance(err, AtmosphereRangeError)
    assert isinstance(err, InputError) and isinstance(err, ValueError)
    assert len(err.problems) == 1
    return err.problems[0].message


@pytest.mark.parametrize(
    ("altitude", "got"),
    [
        (90000.0, "90000 m"),
        (84852.5, "84852.5 m"),
        (-5001.0, "-5001 m"),
        (float("nan"), "nan"),
        (float("inf"), "inf"),
        (float("-inf"), "-inf"),
        ([0.0, 1000.0, 1e5], "100000 m at index 2"),
        ([[0.0, 1000.0], [np.nan, 0.0]], "nan at index (1, 0)"),
    ],
)
def test_out_of_range_geopotential(altitude, got):
    with pytest.raises(AtmosphereRangeError) as exc_info:
        isa(altitude)
    assert range_message(exc_info) == (
        f"altitude outside the atmosphere model (expected -5000 m to 84852 m geopotential, "
        f"got {got})"
    )


def test_out_of_range_geometric():
    with pytest.raises(AtmosphereRangeError) as exc_info:
        isa(86001.0, geometric=True)
    assert range_message(exc_info) == (
        "altitude outside the atmosphere model (expected -5000 m to 86000 m geometric, got 86001 m)"
    )


def test_range_limits_are_inclusive():
    isa(H_MIN)
    isa(H_MAX)
    isa(Z_MIN, geometric=True)
    top = isa(Z_MAX, geometric=True)
    assert top.altitude == pytest.approx(H_MAX, abs=0.1)
