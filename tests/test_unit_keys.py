"""Every unit fm prints converts in every unit system, and every key is ASCII snake case.

The family of issue #21 item 2.3: the longitudinal derivatives M_u and M_w are per metre and
second, written ``1/(m*s)``, which the unit grammar did not read (``--units imperial`` then
failed as if the user's input were bad) and whose key ``M_u_1_(m_s)`` broke the scheme; the key
``M_wdot_1_m`` was converted as a length. The tests run every command that takes ``--units`` on
every bundled aircraft (and the dimensional NT-33A), in every unit system and machine format,
and check each key and header; and they check the unit texts of the core's field metadata.
"""

from __future__ import annotations

import csv
import io
import json
import re
from pathlib import Path

import pytest

from flightmech import units as U
from flightmech.condition import CONDITION_QUANTITIES
from flightmech.facts import unit_key
from flightmech.longitudinal import DERIVATIVES
from flightmech.unitsystem import IMPERIAL, SYSTEMS

from .conftest import run_fm

ROOT = Path(__file__).resolve().parents[1]
FILES = sorted(p.name for p in (ROOT / "aircraft").glob("*.yaml"))
FILES_AND_DATA = [*FILES, str(ROOT / "tests" / "data" / "nt33a_derivatives.yaml")]
SNAKE = re.compile(r"^[A-Za-z0-9]+(_[A-Za-z0-9]+)*$")
SI_TOKENS = {"m", "m2", "m3", "kg", "N", "Pa", "kN", "km"}
"""Unit-suffix tokens of SI lengths, masses and forces: none is left in an imperial key."""

COMMANDS = [
    ["derivatives"],
    ["modes"],
    ["tf"],
    ["response", "--input", "aileron", "--duration", "2s"],
    ["sweep", "-n", "1:2:2"],
    ["turn", "--omega", "5deg/s"],
    ["check"],
]


def _keys(data, out: list[str]) -> list[str]:
    if isinstance(data, dict):
        for k, v in data.items():
            out.append(k)
            _keys(v, out)
    elif isinstance(data, list):
        for v in data:
            _keys(v, out)
    return out


def _key_problems(keys: list[str], system: str) -> list[str]:
    bad = [k for k in keys if not SNAKE.match(k)]
    if system == "imperial":
        bad += [k for k in keys if SI_TOKENS & set(k.split("_")[1:])]
    return bad


@pytest.mark.parametrize("system", sorted(SYSTEMS))
@pytest.mark.parametrize("command", COMMANDS, ids=lambda c: c[0])
@pytest.mark.parametrize("file", FILES_AND_DATA, ids=lambda f: Path(f).name)
def test_machine_formats_convert_and_keys_are_snake_case(file, command, system):
    """JSON keys and CSV headers: exit 0, snake case, no SI length or mass left in imperial."""
    base = [command[0], file, *command[1:], "--units", system]
    res = run_fm(*base, "-f", "json")
    assert res.code == 0, res.err
    data = json.loads(res.out)
    data.pop("header", None)  # the header lines as words (label: text), not result fields
    keys = _keys(data, [])
    assert not _key_problems(keys, system), _key_problems(keys, system)
    res = run_fm(*base, "-f", "csv")
    assert res.code == 0, res.err
    header = next(csv.reader(io.StringIO(res.out)))
    assert not _key_problems(header, system), _key_problems(header, system)


@pytest.mark.parametrize("file", FILES_AND_DATA, ids=lambda f: Path(f).name)
def test_tables_show_converted_units(file):
    """The derivative tables in imperial units: no per-metre unit is left, the longitudinal
    M_u, M_w, M_wdot are per foot."""
    from flightmech import load

    res = run_fm("derivatives", file, "--units", "imperial")
    assert res.code == 0, res.err
    assert "1/(m*s)" not in res.out and "1/m " not in res.out
    if load(file).longitudinal is not None:
        assert "1/(ft*s)" in res.out and "1/ft" in res.out


def _metadata_units() -> set[str]:
    """The units of the core's field metadata: the longitudinal and lateral derivatives, the
    condition, the mode figures."""
    from flightmech import lateral, registry

    units = {q.unit for q in DERIVATIVES} | {u for _k, _n, u in CONDITION_QUANTITIES}
    units |= {f.unit for f in registry.FIGURES}
    units |= {q.unit for q in (*lateral.SIDE_FORCE, *lateral.PRIMED, *lateral.DIMENSIONAL)}
    units |= {u for _k, u in lateral.MASS_QUANTITIES}
    return units


@pytest.mark.parametrize("unit", sorted(_metadata_units()))
def test_metadata_units_convert_in_every_system(unit):
    """Each unit of the metadata parses, converts to each system with the same dimension,
    and gives a snake-case key."""
    for system in SYSTEMS.values():
        shown = system.unit_of(unit)
        factor = system.factor(unit)
        assert U.unit_factor(shown)[1] == U.unit_factor(unit)[1]
        assert factor > 0
        assert SNAKE.match(system.key("x", unit)), system.key("x", unit)


@pytest.mark.parametrize(
    ("unit", "factor"),
    [
        # M_u, M_w [1/(m s)] in 1/(ft s): one per foot is 1/0.3048 per metre
        ("1/(m*s)", 0.3048),
        ("1/m", 0.3048),
        ("m/s", 1 / 0.3048),
        ("m/s^2", 1 / 0.3048),
    ],
)
def test_imperial_factors_of_per_length_units(unit, factor):
    assert IMPERIAL.factor(unit) == pytest.approx(factor, rel=1e-15)


def test_json_keys_of_per_length_derivatives_convert_the_right_way():
    """``M_wdot_1_m`` is per metre: in imperial it is ``M_wdot_1_ft`` times 0.3048, not a length
    divided by 0.3048; ``M_u_1_m_s`` is not a speed."""
    rec = {
        unit_key("M_wdot", "1/m"): 2.0,
        unit_key("M_w", "1/(m*s)"): 3.0,
        unit_key("X_q", "m/s"): 4.0,
    }
    assert list(rec) == ["M_wdot_1_m", "M_w_1_m_s", "X_q_m_s"]
    out = IMPERIAL.convert_record(rec)
    assert out["M_wdot_1_ft"] == pytest.approx(2.0 * 0.3048, rel=1e-15)
    assert out["M_w_1_ft_s"] == pytest.approx(3.0 * 0.3048, rel=1e-15)
    assert out["X_q_ft_s"] == pytest.approx(4.0 / 0.3048, rel=1e-15)


@pytest.mark.parametrize(
    ("text", "si", "dimension"),
    [
        ("1/(m*s)", 1.0, U.Dimension(length=-1, time=-1)),
        ("1/(ft*s)", 1 / 0.3048, U.Dimension(length=-1, time=-1)),
        ("1/(ft s)", 1 / 0.3048, U.Dimension(length=-1, time=-1)),
        ("kg/(m*s^2)", 1.0, U.PRESSURE),
        ("(m/s)^2", 1.0, U.SPEED**2),
        ("slug*(ft/s)^2", U.unit_factor("slug")[0] * 0.3048**2, U.MASS * U.SPEED**2),
    ],
)
def test_parentheses_group(text, si, dimension):
    factor, dim = U.unit_factor(text)
    assert factor == pytest.approx(si, rel=1e-15)
    assert dim == dimension


@pytest.mark.parametrize("text", ["(m", "m)", "()", "1/(m*)", "(m)(s)x^", ")m("])
def test_unpaired_parentheses_are_invalid(text):
    with pytest.raises(U.UnitError, match="invalid unit"):
        U.unit_factor(text)


@pytest.mark.parametrize(
    ("unit", "suffix"), [("1/(m*s)", "1_m_s"), ("kg/(m*s^2)", "kg_m_s2"), ("1/(ft*s)", "1_ft_s")]
)
def test_suffix_of_a_grouped_unit_is_snake_case(unit, suffix):
    assert U.format_unit_suffix(unit) == suffix
