"""Tests of flightmech.handling: MIL-F-8785C (5 Nov 1980) lateral-directional Levels.

The expected bounds below are typed again here from the transcription of the specification's
tables, independently of the module's tables, so that a slip in either shows up.
"""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from flightmech_cli.modes_render import grading_note, requirement_note

from flightmech import registry
from flightmech.errors import InputError
from flightmech.handling import (
    AIRCRAFT_CLASSES,
    CATEGORIES,
    REQUIREMENT_NOTES,
    WORSE_THAN_LEVEL_3,
    HandlingQualities,
    Requirement,
    dutch_roll_levels,
    lateral_levels,
    normalise_category,
    normalise_class,
    roll_levels,
    roll_spiral_levels,
    spiral_levels,
)

EPS = 1e-6
CELLS = list(itertools.product(AIRCRAFT_CLASSES, CATEGORIES, (1, 2, 3)))


def table_vi(cls: str, cat: str):
    """MIL-F-8785C Table VI (p. 22): ((zeta, zeta*wn, wn) minima) for Levels 1, 2, 3."""
    if cat == "A":
        level1 = (0.19, 0.35, 1.0) if cls in ("I", "IV") else (0.19, 0.35, 0.4)
    elif cat == "B":
        level1 = (0.08, 0.15, 0.4)
    else:
        level1 = (0.08, 0.15, 1.0) if cls in ("I", "II-C", "IV") else (0.08, 0.10, 0.4)
    return (level1, (0.02, 0.05, 0.4), (0.0, None, 0.4))


def table_vii(cls: str, cat: str):
    """MIL-F-8785C Table VII (p. 23): maximum tau_R [s] for Levels 1, 2, 3."""
    if cat == "B" or cls in ("II-L", "III") or (cat == "A" and cls == "II-C"):
        return (1.4, 3.0, 10.0)
    return (1.0, 1.4, 10.0)


def table_viii(cat: str):
    """MIL-F-8785C Table VIII (p. 23): minimum spiral time to double [s] for Levels 1, 2, 3."""
    return (20.0, 8.0, 4.0) if cat == "B" else (12.0, 8.0, 4.0)


def best_level(bounds, value: float):
    """Best Level whose (strict) minimum ``value`` exceeds (6.7.1); None if none."""
    for lev in (1, 2, 3):
        b = bounds[lev - 1]
        if b is None or value > b:
            return lev
    return None


def check_min_cell(got_above, got_below, bounds, level: int):
    """Just above the cell's bound the cell is met, just below it is not."""
    b = bounds[level - 1]
    assert got_above == best_level(bounds, b + EPS)
    assert got_above <= level  # the cell's Level (or a better one sharing the bound) is reached
    assert got_below == best_level(bounds, b - EPS)
    assert got_below is None or got_below > level


def req(hq: HandlingQualities, symbol: str) -> Requirement:
    (found,) = [r for r in hq.requirements if r.symbol == symbol]
    return found


# --------------------------------------------------------------------------------------------
# 3.3.1.1, Table VI
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize(("cls", "cat", "level"), CELLS)
def test_table_vi_zeta_cell(cls, cat, level):
    """MIL-F-8785C 3.3.1.1, Table VI: zeta_d "shall exceed" the minimum of its cell."""
    bounds = [row[0] for row in table_vi(cls, cat)]
    b = bounds[level - 1]
    above = lateral_levels(cls, cat, dutch_roll=(b + EPS, 5.0, 0.0))
    below = lateral_levels(cls, cat, dutch_roll=(b - EPS, 5.0, 0.0))
    check_min_cell(req(above, "zeta_d").level, req(below, "zeta_d").level, bounds, level)
    assert req(above, "zeta_d").bounds == tuple(bounds)


@pytest.mark.parametrize(("cls", "cat", "level"), [c for c in CELLS if c[2] != 3])
def test_table_vi_zeta_omega_cell(cls, cat, level):
    """MIL-F-8785C 3.3.1.1, Table VI: zeta_d*omega_nd "shall exceed" its cell (Level 3 is "-")."""
    bounds = [row[1] for row in table_vi(cls, cat)]
    b = bounds[level - 1]
    zeta = 0.5  # above every zeta_d minimum and below the Class III cap of 0.7
    above = lateral_levels(cls, cat, dutch_roll=(zeta, (b + EPS) / zeta, 0.0))
    below = lateral_levels(cls, cat, dutch_roll=(zeta, (b - EPS) / zeta, 0.0))
    r_above, r_below = req(above, "zeta_d*omega_nd"), req(below, "zeta_d*omega_nd")
    check_min_cell(r_above.level, r_below.level, bounds, level)
    assert req(above, "zeta_d*omega_nd").bounds == tuple(bounds)


@pytest.mark.parametrize(("cls", "cat"), list(itertools.product(AIRCRAFT_CLASSES, CATEGORIES)))
def test_table_vi_level3_has_no_zeta_omega_minimum(cls, cat):
    """MIL-F-8785C 3.3.1.1, Table VI: Level 3 zeta_d*omega_nd is "-" up to omega^2 phi/beta = 20."""
    hq = lateral_levels(cls, cat, dutch_roll=(1e-4, 1.0, 20.0))  # exactly 20: no increase
    r = req(hq, "zeta_d*omega_nd")
    assert r.bounds[2] is None
    assert r.level == 3
    assert r.notes == ()


@pytest.mark.parametrize(("cls", "cat", "level"), CELLS)
def test_table_vi_omega_cell(cls, cat, level):
    """MIL-F-8785C 3.3.1.1, Table VI: omega_nd "shall exceed" the minimum of its cell."""
    bounds = [row[2] for row in table_vi(cls, cat)]
    b = bounds[level - 1]
    above = lateral_levels(cls, cat, dutch_roll=(0.5, b + EPS, 0.0))
    below = lateral_levels(cls, cat, dutch_roll=(0.5, b - EPS, 0.0))
    check_min_cell(req(above, "omega_nd").level, req(below, "omega_nd").level, bounds, level)
    assert req(above, "omega_nd").bounds == tuple(bounds)


def test_table_vi_strict_at_the_bound():
    """MIL-F-8785C 3.3.1.1: "shall exceed" - a value equal to the minimum does not meet it."""
    hq = lateral_levels("I", "B", dutch_roll=(0.08, 5.0, 0.0))
    assert req(hq, "zeta_d").level == 2


def test_phi_beta_increase_worked_number():
    """MIL-F-8785C 3.3.1.1: omega_nd^2|phi/beta|_d > 20 raises the minimum zeta_d*omega_nd.

    omega_nd = 2 rad/s and |phi/beta| = 6 give 24 (rad/s)^2, 4 above 20, so the Category B minima
    0.15 / 0.05 / "-" become 0.15 + 0.014*4 = 0.206, 0.05 + 0.009*4 = 0.086 and 0.005*4 = 0.02.
    zeta_d = 0.1 gives zeta_d*omega_nd = 0.2: Level 2 (it would be Level 1 at |phi/beta| = 1).
    """
    hq = lateral_levels("I", "B", dutch_roll=(0.1, 2.0, 6.0))
    r = req(hq, "zeta_d*omega_nd")
    assert r.value == pytest.approx(0.2)
    assert r.bounds == pytest.approx((0.206, 0.086, 0.02))
    assert r.level == 2
    assert r.notes == ("phi_beta_increase",) and r.phi_beta_product == pytest.approx(24.0)
    assert requirement_note(r, "phi_beta_increase") == (
        "omega_nd^2*|phi/beta|_d = 24 (rad/s)^2 > 20: zeta_d*omega_nd minima raised by "
        "0.014/0.009/0.005*(24-20) = 0.056/0.036/0.02 rad/s (Level 1/2/3)"
    )
    assert hq.level == 2
    unraised = lateral_levels("I", "B", dutch_roll=(0.1, 2.0, 1.0))
    assert req(unraised, "zeta_d*omega_nd").level == 1
    assert req(unraised, "zeta_d*omega_nd").bounds == (0.15, 0.05, None)


def test_phi_beta_increase_reaches_level_3():
    """MIL-F-8785C 3.3.1.1: the Level 3 increase 0.005*(24-20) = 0.02 rad/s is a real minimum."""
    hq = lateral_levels("I", "B", dutch_roll=(0.009, 2.0, 6.0))  # zeta*omega = 0.018 < 0.02
    assert req(hq, "zeta_d").level == 3
    assert req(hq, "zeta_d*omega_nd").level is None
    assert hq.level is None
    just_enough = lateral_levels("I", "B", dutch_roll=(0.0101, 2.0, 6.0))  # 0.0202 > 0.02
    assert req(just_enough, "zeta_d*omega_nd").level == 3


def test_class_iii_zeta_cap():
    """MIL-F-8785C Table VI footnote *: a zeta_d of 0.7 is the maximum required for Class III."""
    # zeta*omega = 0.315 < 0.35 (Category A, Level 1) but zeta_d >= 0.7 satisfies Class III.
    hq = lateral_levels("III", "A", dutch_roll=(0.75, 0.42, 0.0))
    r = req(hq, "zeta_d*omega_nd")
    assert r.level == 1
    assert r.notes == ("class_iii_zeta_cap",)
    assert "footnote *" in requirement_note(r, "class_iii_zeta_cap")
    assert (
        req(lateral_levels("III", "A", dutch_roll=(0.69, 0.42, 0.0)), "zeta_d*omega_nd").level == 2
    )
    assert (
        req(lateral_levels("II-L", "A", dutch_roll=(0.75, 0.42, 0.0)), "zeta_d*omega_nd").level == 2
    )


def test_unstable_dutch_roll_fails_level_3():
    """MIL-F-8785C 3.3.1.1, Table VI: the Level 3 minimum zeta_d is 0, so zeta_d < 0 fails."""
    hq = lateral_levels("IV", "B", dutch_roll=(-0.05, 2.0, 1.0))
    assert req(hq, "zeta_d").level is None
    assert req(hq, "zeta_d").notes == ("unstable_dutch_roll",)
    assert requirement_note(req(hq, "zeta_d"), "unstable_dutch_roll") == (
        "unstable dutch roll (zeta_d < 0)"
    )
    assert hq.level is None


def test_class_iv_category_a_co_ga_row_is_noted():
    """MIL-F-8785C Table VI: the Class IV CO/GA row (zeta_d 0.4) needs the Flight Phase; without
    one it is not applied, and the grading says so."""
    hq = lateral_levels("IV", "A", dutch_roll=(0.3, 2.0, 1.0))
    assert hq.notes == ("co_ga_row_needs_flight_phase",) and hq.flight_phase is None
    assert "CO" in grading_note(hq.notes[0], hq) and "0.4" in grading_note(hq.notes[0], hq)
    assert hq.level == 1


# --------------------------------------------------------------------------------------------
# 3.3.1.2, Table VII; 3.3.1.3, Table VIII; 3.3.1.4
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize(("cls", "cat", "level"), CELLS)
def test_table_vii_cell(cls, cat, level):
    """MIL-F-8785C 3.3.1.2, Table VII: tau_R "shall be no greater than" its cell (inclusive)."""
    bounds = table_vii(cls, cat)
    b = bounds[level - 1]
    for tau in (b - EPS, b):
        assert req(lateral_levels(cls, cat, roll_time_constant=tau), "tau_R").level == level
    worse = req(lateral_levels(cls, cat, roll_time_constant=b + EPS), "tau_R").level
    assert worse == (level + 1 if level < 3 else None)
    assert req(lateral_levels(cls, cat, roll_time_constant=b), "tau_R").bounds == bounds


@pytest.mark.parametrize("tau", [-0.5, 0.0, math.inf])
def test_unstable_roll_mode_fails(tau):
    """MIL-F-8785C 3.3.1.2: tau_R is positive for a stable roll mode (6.2.6); others fail."""
    assert lateral_levels("I", "B", roll_time_constant=tau).level is None


@pytest.mark.parametrize(("cls", "cat", "level"), CELLS)
def test_table_viii_cell(cls, cat, level):
    """MIL-F-8785C 3.3.1.3, Table VIII: time to double "shall be greater than" its cell."""
    bounds = table_viii(cat)
    b = bounds[level - 1]
    assert req(lateral_levels(cls, cat, spiral_time_to_double=b + EPS), "T2_s").level == level
    for t2 in (b, b - EPS):  # strict: equal to the bound is not enough
        r = req(lateral_levels(cls, cat, spiral_time_to_double=t2), "T2_s")
        assert r.level == (level + 1 if level < 3 else None)
        assert r.bounds == bounds


def test_stable_spiral_is_level_1():
    """MIL-F-8785C 3.3.1.3: a stable spiral never doubles (T2 = inf), Level 1."""
    r = req(lateral_levels("II-C", "B", spiral_time_to_double=math.inf), "T2_s")
    assert r.level == 1
    assert r.value == math.inf
    assert r.notes == ("spiral_never_doubles",)
    assert requirement_note(r, r.notes[0]) == "stable or neutral spiral"


@pytest.mark.parametrize(("cat", "level"), list(itertools.product(("B", "C"), (1, 2, 3))))
def test_roll_spiral_cell(cat, level):
    """MIL-F-8785C 3.3.1.4: zeta_RS*omega_nRS "exceeds" 0.5 / 0.3 / 0.15 rad/s in B and C."""
    b = (0.5, 0.3, 0.15)[level - 1]
    above = lateral_levels("III", cat, roll_spiral=(0.5, (b + EPS) / 0.5))
    below = lateral_levels("III", cat, roll_spiral=(0.5, (b - EPS) / 0.5))
    assert req(above, "zeta_RS*omega_RS").level == level
    assert req(below, "zeta_RS*omega_RS").level == (level + 1 if level < 3 else None)
    assert above.notes == ("roll_spiral_replaces_roll_and_spiral",)
    assert grading_note(above.notes[0]) == (
        "coupled roll-spiral oscillation found: roll and spiral requirements replaced by 3.3.1.4"
    )


def test_roll_spiral_not_permitted_in_category_a():
    """MIL-F-8785C 3.3.1.4: a coupled roll-spiral mode is permitted for Categories B and C only."""
    hq = lateral_levels("I", "A", roll_spiral=(0.9, 5.0))
    r = req(hq, "zeta_RS*omega_RS")
    assert r.level is None
    assert r.bounds == (math.inf, math.inf, math.inf)
    assert r.notes == ("not_permitted_category_a",)
    assert "Category A" in requirement_note(r, r.notes[0])
    assert hq.level is None


def test_roll_spiral_excludes_roll_and_spiral():
    """MIL-F-8785C 3.3.1.4: the coupled pair replaces the separate roll and spiral modes."""
    with pytest.raises(InputError) as exc:
        lateral_levels("I", "B", roll_spiral=(0.5, 2.0), roll_time_constant=0.5)
    assert str(exc.value) == (
        "roll_spiral cannot be given with roll_time_constant or spiral_time_to_double: a "
        "coupled roll-spiral pair replaces the roll and spiral modes (MIL-F-8785C 3.3.1.4)"
    )


# --------------------------------------------------------------------------------------------
# Overall level, structure, errors
# --------------------------------------------------------------------------------------------


def test_overall_level_is_the_worst():
    """MIL-F-8785C 6.7.1: the airplane is at the worst Level of its requirements."""
    hq = lateral_levels(
        "I",
        "B",
        dutch_roll=(0.3, 2.0, 1.0),  # Level 1
        roll_time_constant=2.0,  # Level 2 (Table VII, B: 1.4 / 3.0 / 10)
        spiral_time_to_double=5.0,  # Level 3 (Table VIII, B: 20 / 8 / 4)
    )
    assert [r.level for r in hq.requirements] == [1, 1, 1, 2, 3]
    assert hq.level == 3
    assert (hq.aircraft_class, hq.category) == ("I", "B")
    failing = lateral_levels("I", "B", dutch_roll=(0.3, 2.0, 1.0), roll_time_constant=11.0)
    assert failing.level is None


def test_requirement_fields():
    """MIL-F-8785C 3.3.1.1-3.3.1.3: keys, families, symbols, units and references."""
    hq = lateral_levels(
        "ii-l", " c ", dutch_roll=(0.2, 1.5, 2.0), roll_time_constant=1.0, spiral_time_to_double=30
    )
    got = [(r.key, r.family, r.symbol, r.unit, r.kind, r.reference) for r in hq.requirements]
    vi, dr = "MIL-F-8785C 3.3.1.1, Table VI", "dutch_roll"
    assert got == [
        ("dutch_roll_zeta", dr, "zeta_d", "", "min", vi),
        ("dutch_roll_zeta_omega_n", dr, "zeta_d*omega_nd", "rad/s", "min", vi),
        ("dutch_roll_omega_n", dr, "omega_nd", "rad/s", "min", vi),
        ("roll_time_constant", "roll", "tau_R", "s", "max", "MIL-F-8785C 3.3.1.2, Table VII"),
        ("spiral_t_double", "spiral", "T2_s", "s", "min", "MIL-F-8785C 3.3.1.3, Table VIII"),
    ]
    assert {r.family for r in hq.requirements} <= set(registry.requirement_keys("lateral"))
    for r in hq.requirements:  # every note code has words in the command line
        for code in r.notes:
            assert code in REQUIREMENT_NOTES and requirement_note(r, code)
    assert (hq.aircraft_class, hq.category) == ("II-L", "C")
    with pytest.raises(AttributeError):
        hq.level = 1  # frozen


def test_nothing_to_grade():
    """lateral_levels needs at least one mode to grade."""
    with pytest.raises(InputError) as exc:
        lateral_levels("I", "A")
    assert str(exc.value) == (
        "nothing to grade: give at least one of dutch_roll, roll_time_constant, "
        "spiral_time_to_double, roll_spiral"
    )


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"dutch_roll": (0.1, -1.0, 1.0)}, "dutch roll omega_n must be positive (got -1.0)"),
        ({"dutch_roll": (0.1, 1.0, -2.0)}, "dutch roll |phi/beta| must be non-negative (got -2.0)"),
        ({"dutch_roll": (math.nan, 1.0, 1.0)}, "dutch roll zeta must be finite (got nan)"),
        (
            {"dutch_roll": (0.1, 1.0)},
            "dutch_roll must be a tuple (zeta, omega_n, |phi/beta|) of 3 numbers (got (0.1, 1.0))",
        ),
        ({"roll_time_constant": math.nan}, "roll time constant must be a number (got nan)"),
        (
            {"spiral_time_to_double": -3.0},
            "spiral time to double must be positive (math.inf for a stable spiral) (got -3.0)",
        ),
        ({"roll_spiral": (0.5, 0.0)}, "roll-spiral omega_n must be positive (got 0.0)"),
    ],
)
def test_bad_values(kwargs, message):
    """Out-of-domain values raise InputError rather than becoming a Level."""
    with pytest.raises(InputError) as exc:
        lateral_levels("I", "B", **kwargs)
    assert str(exc.value) == message


@pytest.mark.parametrize(
    ("text", "expected"),
    [("I", "I"), ("ii-c", "II-C"), (" II-L ", "II-L"), ("iii", "III"), ("Iv", "IV")],
)
def test_normalise_class_accepts(text, expected):
    """MIL-F-8785C 1.3 Classes, case-insensitive."""
    assert normalise_class(text) == expected


EXPECTED_CLASSES = "(expected one of I, II-C, II-L, III, IV)"


@pytest.mark.parametrize(
    ("text", "message"),
    [
        (
            "II",
            "aircraft class 'II' is ambiguous: MIL-F-8785C 1.3.1 splits Class II into "
            "carrier-based and land-based; did you mean 'II-C' or 'II-L'?",
        ),
        (
            "ii",
            "aircraft class 'ii' is ambiguous: MIL-F-8785C 1.3.1 splits Class II into "
            "carrier-based and land-based; did you mean 'II-C' or 'II-L'?",
        ),
        (
            "4",
            "aircraft class '4' not recognised: MIL-F-8785C classes are roman numerals; "
            f"did you mean 'IV'? {EXPECTED_CLASSES}",
        ),
        (
            "2",
            "aircraft class '2' not recognised: MIL-F-8785C classes are roman numerals; "
            f"did you mean 'II-C' or 'II-L'? {EXPECTED_CLASSES}",
        ),
        (
            "2-L",
            "aircraft class '2-L' not recognised: MIL-F-8785C classes are roman numerals; "
            f"did you mean 'II-L'? {EXPECTED_CLASSES}",
        ),
        ("IIC", f"aircraft class 'IIC' not recognised; did you mean 'II-C'? {EXPECTED_CLASSES}"),
        ("V", f"aircraft class 'V' not recognised; did you mean 'IV'? {EXPECTED_CLASSES}"),
        ("fighter", f"aircraft class 'fighter' not recognised {EXPECTED_CLASSES}"),
        (4, "aircraft class must be a string such as 'IV' (got 4)"),
    ],
)
def test_normalise_class_errors(text, message):
    """MIL-F-8785C 1.3 and 1.3.1: roman numerals only, Class II needs its -C or -L suffix."""
    with pytest.raises(InputError) as exc:
        normalise_class(text)
    assert str(exc.value) == message


@pytest.mark.parametrize(("text", "expected"), [("a", "A"), (" B", "B"), ("c", "C")])
def test_normalise_category_accepts(text, expected):
    """MIL-F-8785C 1.4 Flight Phase Categories, case-insensitive."""
    assert normalise_category(text) == expected


@pytest.mark.parametrize(
    ("text", "message"),
    [
        (
            "CR",
            "flight phase category 'CR' not recognised: CR is the Flight Phase cruise, which "
            "MIL-F-8785C 1.4 puts in Category B; did you mean 'B'? (expected one of A, B, C)",
        ),
        (
            "pa",
            "flight phase category 'pa' not recognised: PA is the Flight Phase approach, which "
            "MIL-F-8785C 1.4 puts in Category C; did you mean 'C'? (expected one of A, B, C)",
        ),
        (
            "Cat A",
            "flight phase category 'Cat A' not recognised; did you mean 'A'? "
            "(expected one of A, B, C)",
        ),
        ("E", "flight phase category 'E' not recognised (expected one of A, B, C)"),
        (None, "flight phase category must be a string such as 'B' (got None)"),
    ],
)
def test_normalise_category_errors(text, message):
    """MIL-F-8785C 1.4: Categories A, B, C; Flight Phase codes get a did-you-mean."""
    with pytest.raises(InputError) as exc:
        normalise_category(text)
    assert str(exc.value) == message


def test_bad_class_in_lateral_levels_and_vectorised():
    """The Class and Category are checked on every entry point."""
    with pytest.raises(InputError, match="ambiguous"):
        lateral_levels("II", "B", roll_time_constant=1.0)
    with pytest.raises(InputError, match="Category B"):
        roll_levels(1.0, "I", "CR")


# --------------------------------------------------------------------------------------------
# Vectorised functions
# --------------------------------------------------------------------------------------------


def _as_code(level):
    return WORSE_THAN_LEVEL_3 if level is None else level


@pytest.mark.parametrize(("cls", "cat"), list(itertools.product(AIRCRAFT_CLASSES, CATEGORIES)))
def test_vectorised_equals_scalar(cls, cat):
    """MIL-F-8785C 3.3.1.1-3.3.1.4: the array functions agree with lateral_levels point by point."""
    rng = np.random.default_rng(3 * AIRCRAFT_CLASSES.index(cls) + CATEGORIES.index(cat))
    n = 150
    zeta = rng.uniform(-0.1, 0.9, n)
    omega = rng.uniform(0.05, 3.0, n)
    phi_beta = rng.uniform(0.0, 10.0, n)
    tau = rng.uniform(-1.0, 12.0, n)
    t2 = np.where(rng.random(n) < 0.1, np.inf, rng.uniform(0.5, 30.0, n))
    zeta_rs = rng.uniform(-0.2, 1.0, n)
    omega_rs = rng.uniform(0.05, 2.0, n)

    dr = dutch_roll_levels(zeta, omega, phi_beta, cls, cat)
    rl = roll_levels(tau, cls, cat)
    sp = spiral_levels(t2, cls, cat)
    rs = roll_spiral_levels(zeta_rs, omega_rs, cat)
    for arr in (dr, rl, sp, rs):
        assert arr.shape == (n,)
        assert np.issubdtype(arr.dtype, np.integer)
    for i in range(n):
        hq = lateral_levels(
            cls,
            cat,
            dutch_roll=(zeta[i], omega[i], phi_beta[i]),
            roll_time_constant=tau[i],
            spiral_time_to_double=t2[i],
        )
        dutch = max(_as_code(r.level) for r in hq.requirements[:3])
        assert dr[i] == dutch
        assert rl[i] == _as_code(req(hq, "tau_R").level)
        assert sp[i] == _as_code(req(hq, "T2_s").level)
        coupled = lateral_levels(cls, cat, roll_spiral=(zeta_rs[i], omega_rs[i]))
        assert rs[i] == _as_code(coupled.level)
    # the random draws straddle the boundaries: every code occurs somewhere
    assert set(np.unique(np.concatenate([dr, rl, sp]))) == {1, 2, 3, 4}


def test_vectorised_broadcasting_and_size():
    """The array functions broadcast and handle a 10^6-point sweep without a per-point loop."""
    zeta = np.linspace(-0.1, 0.5, 1000)[:, None]
    omega = np.linspace(0.1, 3.0, 1000)[None, :]
    levels = dutch_roll_levels(zeta, omega, 2.0, "IV", "A")
    assert levels.shape == (1000, 1000)
    assert levels[0, 0] == WORSE_THAN_LEVEL_3
    assert levels[-1, -1] == 1
    assert roll_levels(np.array([0.5, 1.2, 2.0, 20.0]), "I", "A").tolist() == [1, 2, 3, 4]
    assert spiral_levels([np.inf, 13.0, 9.0, 5.0, 1.0], "III", "C").tolist() == [1, 1, 2, 3, 4]


def test_vectorised_rejects_nan():
    """NaN is refused, not graded."""
    with pytest.raises(InputError) as exc:
        dutch_roll_levels([0.1, np.nan, np.nan], 1.0, 1.0, "I", "B")
    assert str(exc.value) == "dutch roll zeta must be finite (got nan and 1 more)"
    with pytest.raises(InputError) as exc:
        spiral_levels([10.0, -1.0], "I", "B")
    assert str(exc.value) == (
        "spiral time to double must be positive (math.inf for a stable spiral) (got -1.0)"
    )
