"""Extreme turn specifications (issue 15, items 18 and 21, and their family).

* Item 18: ``fm turn mirage.yaml --bank 89.99 --model full`` said "no solution of the full
  equations (solver: The solution converged; largest residual 1.4e-10)". The residual is now
  judged against the size of each equation's terms (turning.FULL_TOLERANCE), a solution is
  reported when it exists, and a real failure says why in the tool's words.
* Item 21: ``fm turn airbus.yaml --radius 1e-300`` printed a warning with a 300-digit δa. Every
  figure in a sentence is bounded.
* The family: 1e-300, 1e300, 89.999 deg and negative values of each of --omega, --bank,
  --radius, --load-factor: no internal error, no numpy warning, no unbounded figure, a reason for
  every case without a solution, and a clean usage error (exit 2, naming the option) outside the
  numerical range.
"""

from __future__ import annotations

import csv
import io
import json
import math
import re

import numpy as np
import pytest

from flightmech.errors import InputError
from flightmech.loader import load_aircraft
from flightmech.turning import (
    FULL_TOLERANCE,
    Reason,
    full_residual_scales,
    full_residuals,
    full_turn_data,
    turn,
    turn_rate_range,
)

from .conftest import AIRBUS, MIRAGE, run_fm
from .test_edge_cases import path, run_all_formats

MIN_TURN_RATE = 2.2250738585072014e-308  # the smallest normal double

LONG_NUMBER = re.compile(r"\d{18,}")
"""A run of digits longer than any bounded figure (repr of a float has at most 17)."""
TABLE_WIDTH = 120
"""The tables fit 110 columns where they can (their layout is cli/output.py's); 120 bounds them."""
STDERR_WIDTH = 300


def _rows(out: str) -> dict[tuple[str, str], dict[str, str]]:
    return {(r["case_key"], r["model"]): r for r in csv.DictReader(io.StringIO(out))}


def _bounded(text: str, width: int) -> None:
    assert not LONG_NUMBER.search(text), LONG_NUMBER.search(text)
    for line in text.splitlines():
        assert len(line) <= width, line


# ------------------------------------------------------------------------------------------------
# Item 18: a converged solution is not "no solution"
# ------------------------------------------------------------------------------------------------


def test_item_18_converged_solution_is_judged_not_reported_as_none():
    """Mirage, 89.99 deg, case (a): the solver converges (residual 1.4e-10 where the terms are
    ~1e5); the solution it finds has a sideslip of 17199 deg, which is the reason given."""
    r = run_fm("turn", MIRAGE, "--bank", "89.99", "--model", "full", "-f", "csv")
    assert r.code == 0, r.err
    assert "converged" not in r.out + r.err
    assert "solver:" not in r.out + r.err  # no scipy wording
    a = _rows(r.out)[("a", "full")]
    assert a["solved"] == "False"
    assert a["status"] == (
        "no solution: the solution of the full equations has |β| = 17199.2° ≥ 90°: no steady flight"
    )
    # the core: the reason, the variable it concerns and its value
    res = turn(load_aircraft(MIRAGE).aircraft, bank="89.99 deg", model="full")
    f = res.solution("a", "full").failure
    assert f.reason is Reason.ATTITUDE_BEYOND_90 and f.parameters == ("beta",)
    assert abs(math.degrees(f.value)) == pytest.approx(17199.2, abs=0.05)


def test_item_18_solution_with_large_terms_is_reported():
    """neutral_spiral.yaml at 89.999 deg (Omega = 1327 rad/s): case (c) of the full model
    converges to a residual of 1.8e-10 absolute where the rolling moment's terms sum to 125
    1/s^2; it is a solution (before: 'no solution ... largest residual 1.8e-10')."""
    r = run_fm("turn", path("neutral_spiral"), "--bank", "89.999", "--model", "full", "-f", "csv")
    assert r.code == 0, r.err
    c = _rows(r.out)[("c", "full")]
    assert c["solved"] == "True", c["status"]
    assert float(c["phi_deg"]) == pytest.approx(89.999, abs=1e-4)
    # the solution satisfies every equation to FULL_TOLERANCE of the size of its terms
    ac = load_aircraft(path("neutral_spiral")).aircraft
    result = turn(ac, bank="89.999 deg", model="full")
    s = result.solution("c", "full")
    assert s.solved and s.residual <= FULL_TOLERANCE
    from flightmech.lateral import lateral_derivatives

    d, _ = lateral_derivatives(ac)
    data = full_turn_data(ac, d, ac.condition)
    args = (s.beta, s.phi, s.delta_a, s.delta_r, s.theta, s.alpha)
    res = np.abs(full_residuals(data, result.omega, *args))
    size = np.array(full_residual_scales(data, result.omega, *args))
    assert np.all(res <= FULL_TOLERANCE * np.maximum(1.0, size))
    # the rolling moment's terms sum to ~125 1/s^2 and its residual is 1.8e-10: above the old
    # absolute 1e-10, but 1.4e-12 of the terms, their rounding
    assert np.max(res) > 1e-10 and np.max(size) > 100
    assert float(c["delta_a_deg"]) == pytest.approx(math.degrees(s.delta_a), rel=1e-12)


def test_item_18_a_real_failure_says_why():
    """No scipy message: a stalled solver, an overflow, a missing trim each in the tool's words."""
    r = run_fm("turn", path("neutral_spiral"), "--bank", "89.9999", "--model", "full")
    assert r.code == 0, r.err
    assert "no solution of the full equations found: the solver stopped at a residual of" in r.err
    assert "maxfev" not in r.err and "progress" not in r.err
    big = run_fm("turn", AIRBUS, "--radius", "1e-300", "--model", "full")
    assert "their terms overflow at this turn rate" in big.err
    # a linear lift curve without drag has no trim at n = 1/cos(89.99 deg) (with a drag polar a
    # thrust-borne trim exists there: the trim brackets the physical range)
    trim = run_fm("turn", path("trim_fitted_lift"), "--bank", "89.99", "--model", "full")
    assert "no solution: no longitudinal trim at n = 5729.58" in trim.err


# ------------------------------------------------------------------------------------------------
# Item 21: bounded figures
# ------------------------------------------------------------------------------------------------


def test_item_21_radius_1e_300_prints_bounded_figures():
    r = run_fm("turn", AIRBUS, "--radius", "1e-300")
    assert r.code == 0, r.err
    _bounded(r.err, STDERR_WIDTH)
    _bounded(r.out, TABLE_WIDTH)
    assert "|δa| 3.328e+303° exceeds the limit 25°; |δr| 2.84e+303° exceeds the limit 30°" in r.err
    # the core keeps the number
    res = turn(load_aircraft(AIRBUS).aircraft, radius=1e-300, model="simplified")
    (e, _) = res.solution("b").exceeded
    assert e.control == "delta_a" and math.degrees(e.value) == pytest.approx(3.328e303, rel=1e-3)
    assert e.beyond_travel


# ------------------------------------------------------------------------------------------------
# The family
# ------------------------------------------------------------------------------------------------

EXTREMES = [
    ("--omega", "1e-300"),
    ("--omega", "-1e-300"),
    ("--omega", "1e300"),
    ("--omega", "-1e300"),
    ("--bank", "89.999"),
    ("--bank", "-89.999"),
    ("--bank", "89.9999999"),
    ("--bank", "1e-300"),
    ("--radius", "1e-300"),
    ("--radius", "-1e-300"),
    ("--radius", "1e300"),
    ("--load-factor", "1e300"),
    ("--load-factor", "1e300", "--direction", "left"),
    ("--load-factor", "1.0000000001"),
]


@pytest.mark.parametrize("file", [str(AIRBUS), str(MIRAGE), path("neutral_spiral")])
@pytest.mark.parametrize("spec", EXTREMES, ids=" ".join)
def test_extreme_turns_give_bounded_answers(file, spec):
    """Every format, with numpy warnings as errors (run_all_formats): exit 0, no NaN or inf
    token, no internal error; bounded lines and figures; a reason for every unsolved case."""
    run_all_formats("turn", file, *spec)
    r = run_fm("turn", file, *spec, "--detail")
    _bounded(r.out, TABLE_WIDTH)
    _bounded(r.err, STDERR_WIDTH)
    rows = _rows(run_fm("turn", file, *spec, "-f", "csv").out)
    for row in rows.values():
        if row["solved"] == "False":
            assert row["status"].startswith("no solution: ") and len(row["status"]) > 20
            assert "solver:" not in row["status"]
        else:
            assert row["beta_deg"] != ""


@pytest.mark.parametrize(
    ("option", "value", "says"),
    [
        ("--radius", "5e-324", "outside the numerical range"),
        ("--omega", "1e-320", "outside the numerical range"),
        ("--omega", "-1e-320rad/s", "outside the numerical range"),
        ("--load-factor", "1e-300", "load factor out of range"),
        ("--load-factor", "-1", "load factor out of range"),
        ("--bank", "1e300", "bank out of range"),
        ("--bank", "-90", "bank out of range"),
        ("--omega", "inf", "--omega"),
        ("--radius", "nan", "--radius"),
    ],
)
def test_out_of_range_turns_are_clean_usage_errors(option, value, says):
    r = run_fm("turn", AIRBUS, option, value)
    assert r.code == 2
    assert r.out == ""
    assert r.err.startswith(f"{option}: ") and says in r.err
    assert "internal error" not in r.err
    _bounded(r.err, STDERR_WIDTH)


@pytest.mark.parametrize("scale", [1.0, 1.5, 10.0])
def test_the_numerical_range_of_the_turn_rate(airbus, scale):
    """From V/1.8e308 (R finite) to 1.8e308/V (Omega V finite): inside, every format gives
    bounded, finite figures (an overflowing one is a reason, not an inf); outside, a usage error
    naming the parameter or the option."""
    lo, hi = turn_rate_range(242.53894215749028, 9.80665)
    assert lo == pytest.approx(1.349e-306, rel=1e-3) and hi == pytest.approx(7.412e305, rel=1e-3)
    for om in (lo * scale, -hi / scale):
        res = turn(airbus, omega=om)
        assert math.isfinite(res.radius) and math.isfinite(res.load_factor_coordinated)
        json.dumps(res.to_dict(), allow_nan=False)
        run_all_formats("turn", str(AIRBUS), "--omega", f"{om!r}rad/s")
        r = run_fm("turn", str(AIRBUS), "--omega", f"{om!r}rad/s", "--detail")
        _bounded(r.out, TABLE_WIDTH)
        _bounded(r.err, STDERR_WIDTH)
    for om in (lo / (2 * scale), -hi * 2 * scale, MIN_TURN_RATE):
        with pytest.raises(InputError) as exc:
            turn(airbus, omega=om)
        (p,) = exc.value.problems
        assert p.path == "omega" and p.kind == "parameter"
        assert "outside the numerical range" in p.message
        r = run_fm("turn", str(AIRBUS), "--omega", f"{om!r}rad/s")
        assert r.code == 2 and r.err.startswith("--omega: the turn rate is outside")


def test_an_overflowing_figure_is_a_reason(airbus):
    """At 7e305 rad/s the wings-level sideslip overflows; the coordinated case's deflections are
    finite and flagged: each in words, no inf anywhere."""
    _lo, hi = turn_rate_range(242.53894215749028, 9.80665)
    res = turn(airbus, omega=hi, model="simplified")
    assert res.solution("a").failure.reason is Reason.SIDESLIP_BEYOND_90
    for s in res.solutions:
        assert s.solved or s.failure is not None
        assert all(math.isfinite(getattr(s, k)) for k in ("beta", "delta_a") if s.solved)


def test_an_overflowing_deflection_is_a_reason():
    """A deflection of the simplified model beyond the largest double: NOT_FINITE, naming it."""
    from flightmech.turning import TurnCoefficients, simplified_turn

    c = TurnCoefficients(
        V=100.0, g=9.81, Y_beta=-50.0, l_beta=-1.0, l_r=1e10, l_delta_a=-1e-10, n_beta=1.0,
        n_r=-1.0, n_delta_r=-1.0,
    )  # fmt: skip
    s = simplified_turn(c, 1e300, "b")  # delta_a = -l_r Omega / l_delta_a = 1e320
    assert not s.solved and math.isnan(s.delta_a)
    assert s.failure.reason is Reason.NOT_FINITE and s.failure.parameters == ("delta_a",)
