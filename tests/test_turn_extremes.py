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
    MIN_TURN_RATE,
    Reason,
    full_residual_scales,
    full_residuals,
    full_turn_data,
    turn,
)

from .conftest import AIRBUS, MIRAGE, run_fm
from .test_edge_cases import path, run_all_formats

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
    trim = run_fm("turn", path("trim_drag_polar"), "--bank", "89.99", "--model", "full")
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
    ("--load-factor", "-1e300"),
    ("--load-factor", "1.0000000001"),
]


@pytest.mark.parametrize("file", [str(AIRBUS), str(MIRAGE), path("neutral_spiral")])
@pytest.mark.parametrize(("option", "value"), EXTREMES)
def test_extreme_turns_give_bounded_answers(file, option, value):
    """Every format, with numpy warnings as errors (run_all_formats): exit 0, no NaN or inf
    token, no internal error; bounded lines and figures; a reason for every unsolved case."""
    run_all_formats("turn", file, option, value)
    r = run_fm("turn", file, option, value, "--detail")
    _bounded(r.out, TABLE_WIDTH)
    _bounded(r.err, STDERR_WIDTH)
    rows = _rows(run_fm("turn", file, option, value, "-f", "csv").out)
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


def test_smallest_turn_rate_has_an_infinite_radius():
    """At the smallest normal turn rate, R = V/|Omega| overflows: inf in the core, null in JSON,
    ∞ (with the word infinite) in the table."""
    ac = load_aircraft(AIRBUS).aircraft
    res = turn(ac, omega=MIN_TURN_RATE, model="simplified")
    assert res.radius == math.inf
    assert res.to_dict()["turn"]["radius_m"] is None
    assert res.solution("b").solved
    with pytest.raises(InputError) as exc:
        turn(ac, omega=MIN_TURN_RATE / 2)
    (p,) = exc.value.problems
    assert p.path == "omega" and p.kind == "parameter"
    r = run_fm("turn", AIRBUS, "--omega", f"{MIN_TURN_RATE!r}rad/s")
    assert r.code == 0, r.err
    assert "R = V/|Ω| = ∞ m (infinite" in r.out
    data = json.loads(
        run_fm("turn", AIRBUS, "--omega", f"{MIN_TURN_RATE!r}rad/s", "-f", "json").out
    )
    assert data["turn"]["radius_m"] is None
