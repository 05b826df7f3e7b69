"""``--units imperial``: dimensional results against hand conversions with the exact factors.

ft = 0.3048 m, lbf = 0.45359237 kg * 9.80665 m/s^2, slug = lbf s^2/ft (definitions; the factors
of flightmech/units.py). A value converted by one product and one quotient of these factors
agrees with the hand conversion to a few ulps: rel 1e-12.
"""

from __future__ import annotations

import csv
import io
import json

import pytest

from flightmech import units as U
from flightmech.unitsystem import IMPERIAL, SI

from .conftest import fm_json, run_fm

FT = 0.3048
LBF = 0.45359237 * 9.80665
SLUG = LBF / FT
REL = 1e-12
COMMANDS = ("aircraft", "check", "derivatives", "turn", "modes", "tf", "response", "sweep")


@pytest.fixture(autouse=True)
def _wide(monkeypatch):
    monkeypatch.setenv("COLUMNS", "400")


def test_the_factors_are_the_definitions():
    assert IMPERIAL.factor("m") == pytest.approx(1 / FT, rel=REL)
    assert IMPERIAL.factor("N") == pytest.approx(1 / LBF, rel=REL)
    assert IMPERIAL.factor("kg") == pytest.approx(1 / SLUG, rel=REL)
    assert IMPERIAL.factor("kg*m^2") == pytest.approx(1 / (SLUG * FT**2), rel=REL)
    assert IMPERIAL.factor("kg/m^3") == pytest.approx(FT**3 / SLUG, rel=REL)
    assert IMPERIAL.factor("Pa") == pytest.approx(FT**2 / LBF, rel=REL)
    assert IMPERIAL.factor("N*m*s/rad") == pytest.approx(1 / (LBF * FT), rel=REL)
    for unit in ("s", "1/s", "1/s^2", "rad/s", "deg", "", "1/rad"):
        assert IMPERIAL.unit_of(unit) == unit and IMPERIAL.factor(unit) == 1.0


def test_units_of_each_dimension():
    want = {
        U.LENGTH: "ft", U.SPEED: "ft/s", U.MASS: "slug", U.FORCE: "lbf",
        U.FORCE * U.LENGTH: "lbf*ft", U.INERTIA: "slug*ft^2", U.DENSITY: "slug/ft^3",
        U.PRESSURE: "lbf/ft^2", U.ACCELERATION: "ft/s^2",
    }  # fmt: skip
    for dim, unit in want.items():
        assert IMPERIAL.unit(dim) == unit
        assert U.unit_factor(unit)[1] == dim
    assert IMPERIAL.unit_of("m/s^2/rad") == "ft/s^2/rad"  # Y_beta
    assert SI.unit_of("m/s^2/rad") == "m/s^2/rad" and SI.convert(3.0, "m") == 3.0


def test_derivatives_in_imperial_units():
    si = fm_json("derivatives", "airbus.yaml")["derivatives"]
    imp = fm_json("derivatives", "airbus.yaml", "--units", "imperial")["derivatives"]
    c, ci = si["condition"], imp["condition"]
    assert ci["V_ft_s"] == pytest.approx(c["V_m_s"] / FT, rel=REL)
    assert ci["altitude_ft"] == pytest.approx(30000.0, rel=REL)
    assert ci["rho_slug_ft3"] == pytest.approx(c["rho_kg_m3"] * FT**3 / SLUG, rel=REL)
    assert ci["qbar_lbf_ft2"] == pytest.approx(c["qbar_Pa"] * FT**2 / LBF, rel=REL)
    assert ci["g_ft_s2"] == pytest.approx(9.80665 / FT, rel=REL)
    assert imp["m_slug"] == pytest.approx(120000 / SLUG, rel=REL)
    assert imp["Ix_slug_ft2"] == pytest.approx(5.5e6 / (SLUG * FT**2), rel=REL)
    assert imp["Y_beta_ft_s2"] == pytest.approx(si["Y_beta_m_s2"] / FT, rel=REL)
    assert imp["L_beta_lbf_ft"] == pytest.approx(si["L_beta_N_m"] / (LBF * FT), rel=REL)
    assert imp["L_p_lbf_ft_s"] == pytest.approx(si["L_p_N_m_s"] / (LBF * FT), rel=REL)
    for k in ("l_beta_1_s2", "Yv_beta_1_s", "l_p_1_s", "n_r_1_s"):
        assert imp[k] == si[k]  # per second and per second^2: unchanged
    assert "V_m_s" not in ci and "m_kg" not in imp


def test_derivatives_table_and_csv():
    r = run_fm("derivatives", "airbus.yaml", "--units", "imperial")
    assert r.code == 0, r.err
    assert "unit system: imperial" in r.out
    assert "ft/s^2/rad" in r.out and "lbf*ft*s/rad" in r.out and "slug/ft^3" in r.out
    rows = list(csv.DictReader(io.StringIO(run_fm(
        "derivatives", "airbus.yaml", "--units", "imperial", "-f", "csv").out)))  # fmt: skip
    assert float(rows[0]["F_lbf"]) == pytest.approx(85057 / LBF, rel=REL)
    assert float(rows[0]["altitude_ft"]) == pytest.approx(30000, rel=REL)


def test_modes_condition_line():
    si = fm_json("modes", "airbus.yaml")
    r = run_fm("modes", "airbus.yaml", "--units", "imperial")
    V = si["derivatives"]["condition"]["V_m_s"] if "derivatives" in si else 242.53894215749028
    kt = 1852 / 3600
    assert f"condition: V {V / FT:.5g} ft/s ({V / kt:.5g} kt)," in r.out
    rows = list(csv.DictReader(io.StringIO(run_fm(
        "modes", "airbus.yaml", "--units", "imperial", "-f", "csv").out)))  # fmt: skip
    assert float(rows[0]["V_ft_s"]) == pytest.approx(V / FT, rel=REL)
    si_csv = list(csv.DictReader(io.StringIO(run_fm("modes", "airbus.yaml", "-f", "csv").out)))
    assert rows[0]["sigma_1_s"] == si_csv[0]["sigma_1_s"]


def test_turn_radius_and_speed():
    si = fm_json("turn", "airbus.yaml", "--bank", "30")
    imp = fm_json("turn", "airbus.yaml", "--bank", "30", "--units", "imperial")
    R = si["turn"]["radius_m"]
    assert imp["turn"]["radius_ft"] == pytest.approx(R / FT, rel=REL)
    V = si["condition"]["speed_m_s"]
    assert imp["condition"]["speed_ft_s"] == pytest.approx(V / FT, rel=REL)
    r = run_fm("turn", "airbus.yaml", "--bank", "30", "--units", "imperial")
    assert f"V = {V / FT:.5g} ft/s" in r.out and f"R = V/|Ω| = {R / FT:.5g} ft" in r.out
    r = run_fm("turn", "airbus.yaml", "--bank", "30", "--units", "imperial", "-f", "csv")
    rows = list(csv.DictReader(io.StringIO(r.out)))
    assert float(rows[0]["radius_ft"]) == pytest.approx(R / FT, rel=REL)


@pytest.mark.parametrize(
    ("option", "values", "key", "factor"),
    [("--speed", "150:250:3", "V_ft_s", 1 / FT), ("--altitude", "0:9000:3", "altitude_ft", 1 / FT)],
)
def test_sweep_csv_headers(option, values, key, factor):
    r = run_fm("sweep", "airbus.yaml", option, values, "--units", "imperial", "-f", "csv")
    assert r.code == 0, r.err
    rows = list(csv.DictReader(io.StringIO(r.out)))
    got = sorted({float(row[key]) for row in rows})
    lo, hi = (float(x) for x in values.split(":")[:2])
    assert got[0] == pytest.approx(lo * factor, rel=REL, abs=1e-12)
    assert got[-1] == pytest.approx(hi * factor, rel=REL)
    r = run_fm("sweep", "airbus.yaml", option, values, "--units", "imperial", "-f", "json")
    head = json.loads(r.out)
    assert head["parameters"][0]["key"] == key and key in head["points"][0]


def test_check_model_condition_and_values():
    tables = fm_json("check", "airbus.yaml", "--units", "imperial")["tables"]
    by = {row["quantity"]: row for row in tables["model"]["rows"] + tables["condition"]["rows"]}
    assert by["geometry.S"]["value"] == pytest.approx(260 / FT**2, rel=REL)
    assert by["geometry.S"]["unit"] == "ft^2"
    assert by["mass.m"]["value"] == pytest.approx(120000 / SLUG, rel=REL)
    assert by["mass.Iz (body)"]["unit"] == "slug*ft^2"
    assert by["thrust"]["value"] == pytest.approx(85057 / LBF, rel=REL)
    assert by["density"]["unit"] == "slug/ft^3" and by["alpha_e"]["unit"] == "rad"
    assert by["coefficient Cl_p"]["value"] == -13  # coefficients carry no unit of length
    values = {row["path"]: row for row in tables["values"]["rows"]}
    assert values["mass.Ix"]["value"] == pytest.approx(5.5e6 / (SLUG * FT**2), rel=REL)


def test_check_summary_table():
    r = run_fm("check", "airbus.yaml", "--units", "imperial")
    line = next(x for x in r.out.splitlines() if x.strip().startswith("thrust F"))
    assert f"{85057 / LBF:.5g}" in line and "lbf" in line


def test_aircraft_accepts_both():
    r = run_fm("aircraft", "--units", "imperial", "--conventions", "file")
    assert r.code == 0 and "airbus.yaml" in r.out


@pytest.mark.parametrize("command", COMMANDS)
def test_every_command_has_both_options(command):
    r = run_fm(command, "--help")
    assert r.code == 0
    text = " ".join(r.out.split())
    assert "--conventions" in text and "--units" in text
    assert "imperial (ft, ft/s, slug, lbf" in text


def test_default_output_unchanged():
    for args in (("modes", "airbus.yaml"), ("derivatives", "mirage.yaml", "-f", "csv")):
        a = run_fm(*args)
        b = run_fm(*args, "--units", "si", "--conventions", "notes")
        assert a.out == b.out and "unit system" not in a.out


def test_bad_units_is_a_usage_error():
    r = run_fm("modes", "airbus.yaml", "--units", "cgs")
    assert r.code == 2 and "--units" in r.err


def _metadata_units() -> set[str]:
    """The SI units of the analyses' field metadata (the one source of every key's unit)."""
    from flightmech import lateral, registry, turning
    from flightmech.condition import CONDITION_QUANTITIES

    out = {q.unit for q in lateral.SIDE_FORCE + lateral.PRIMED + lateral.DIMENSIONAL}
    out |= {u for _k, u in lateral.MASS_QUANTITIES}
    out |= {u for _k, _n, u in CONDITION_QUANTITIES}
    out |= {f.unit for f in turning.SOLUTION_FIGURES} | {f.unit for f in registry.FIGURES}
    return out


def test_every_dimensional_key_of_the_metadata_is_converted():
    from flightmech.facts import unit_key

    for unit in _metadata_units():
        dim = U.unit_factor(unit)[1]
        key, value = IMPERIAL.convert_key(unit_key("x", unit), 2.0)
        if dim.length or dim.mass:
            assert key == unit_key("x", IMPERIAL.unit_of(unit)) and key != unit_key("x", unit)
            assert value == pytest.approx(2.0 * IMPERIAL.factor(unit), rel=REL)
        else:
            assert (key, value) == (unit_key("x", unit), 2.0)


SI_SUFFIXES = ("_m", "_m_s", "_m_s2", "_kg", "_N", "_N_m", "_N_m_s", "_kg_m2", "_kg_m3", "_Pa")


@pytest.mark.parametrize(
    "args",
    [
        ("derivatives", "airbus.yaml"),
        ("modes", "mirage.yaml", "--detail"),
        ("turn", "airbus.yaml", "--bank", "30"),
        ("tf", "airbus.yaml"),
        ("response", "airbus.yaml", "--input", "delta_r"),
        ("check", "mirage.yaml"),
        ("sweep", "airbus.yaml", "--altitude", "0:9000:2"),
    ],
    ids=lambda a: a[0],
)
def test_no_si_key_is_left_in_imperialfm_json(args):
    doc = fm_json(*args, "--units", "imperial")
    keys: list[str] = []

    def walk(x):
        if isinstance(x, dict):
            keys.extend(k for k in x if isinstance(k, str))
            for v in x.values():
                walk(v)
        elif isinstance(x, list):
            for v in x:
                walk(v)

    walk(doc)
    left = [k for k in keys if k.endswith(SI_SUFFIXES)]
    assert not left, left


def test_column_dimension():
    from flightmech_cli.output import Column

    assert Column("V", unit="m/s").dimension == U.SPEED
    assert Column("note", unit="Ixz-free").dimension is None
