"""A bare number for a field of the file means the unit written on that field in the file (else
what a bare number of that field means there: SI, or degrees, or per degree under
``angle_basis: per_deg``) in ``fm sweep --set``, ``fm sweep --sample`` (its truncation bounds
too), the API's ``fields=`` and ``sample=`` and ``load(overrides=)``; the printed table names
the unit of its column; the CSV and JSON keys carry the SI unit and their numbers are in SI.

The instance: ``fm sweep c182.yaml --set mass.Ix=948:949:2`` read 948 as kg*m^2 (roll -17.61)
although the file says ``Ix: 948 slug*ft^2`` (``fm modes``: roll -13.01)."""

from __future__ import annotations

import csv
import io
import json
import math

import numpy as np
import pytest

import flightmech as fm
from flightmech.errors import InputError
from flightmech.loader import bundled_dir
from flightmech.montecarlo import monte_carlo
from tests.conftest import run_fm

SLUG_FT2 = 0.45359237 * 9.80665 / 0.3048 * 0.3048**2  # kg*m^2 in one slug*ft^2 (exact factors)

# (file, field, the file's own number, the unit written on it, SI value of one such unit, key)
FIELDS = [
    ("c182.yaml", "mass.Ix", 948.0, "slug*ft^2", SLUG_FT2, "mass.Ix_kg_m2"),
    ("c182.yaml", "condition.speed", 220.1, "ft/s", 0.3048, "condition.speed_m_s"),
    ("nt33a.yaml", "geometry.b", 37.54, "ft", 0.3048, "geometry.b_m"),  # a longitudinal section
    ("mirage.yaml", "condition.altitude", 30000.0, "ft", 0.3048, "condition.altitude_m"),
    ("airbus.yaml", "lift.alpha_1g", 3.838, "deg", math.pi / 180, "lift.alpha_1g_rad"),
    ("mach2.yaml", "lift.CL_alpha", 0.0333333333333333333, "per deg", 180 / math.pi,
     "lift.CL_alpha_1_rad"),
]  # fmt: skip
COLUMNS = ("path", "field", "own", "unit", "factor", "key")

ROOTS_RTOL = 1e-12
"""The same file values give the same model: the roots of the batched eigvals of a sweep and of
the single-point analysis agree to the round-off of one QR iteration (relative to |root|)."""


def _sorted_roots(roots) -> np.ndarray:
    return np.sort_complex(np.asarray([complex(z) for z in roots]))


def _modes_roots(path: str, **overrides) -> np.ndarray:
    return _sorted_roots(fm.modes(fm.load(path, overrides=overrides or None)).pattern.roots)


@pytest.mark.parametrize(COLUMNS, FIELDS)
def test_api_fields_bare_numbers_are_in_the_files_unit(path, field, own, unit, factor, key):
    bare = fm.sweep(path, fields={field: [own, own * 1.01]})
    stated = fm.sweep(path, fields={field: ([own, own * 1.01], unit)})
    np.testing.assert_array_equal(bare.roots, stated.roots)  # the same loads, bit for bit
    want = _modes_roots(path)  # the file as it is: the first point
    np.testing.assert_allclose(_sorted_roots(bare.roots[0]), want, rtol=ROOTS_RTOL)
    si = bare.parameters[field]  # in SI, whatever the stated unit
    np.testing.assert_allclose(si, [own * factor, own * 1.01 * factor], rtol=1e-15)
    (axis,) = bare.plan.axes
    assert (axis.stated_unit, axis.key) == (unit, key)  # the CSV/JSON key: SI


@pytest.mark.parametrize(COLUMNS, FIELDS)
def test_a_zero_width_sample_is_fm_modes(path, field, own, unit, factor, key):
    r = monte_carlo(path, sample={field: f"normal({own!r}, 0)"}, samples=20, seed=2)
    want = fm.modes(fm.load(path))
    for mode_key in ("spiral", "roll", "dutch_roll"):
        mode = want.mode(mode_key)
        if mode is None:
            continue
        q = r.figure(mode_key, "sigma").quantiles[0]
        assert q[1] == pytest.approx(mode.sigma, rel=ROOTS_RTOL)
    assert r.plan.sampler.distributions[0].unit == unit  # named in the header and the JSON
    assert r.plan.sampled_key(0) == key
    x = r.plan.sampler.draw(0)
    assert r.plan.sampled_si(x)[field] == pytest.approx(own * factor, rel=1e-15)


def test_overrides_of_load_take_the_files_unit():
    assert fm.load("c182.yaml", overrides={"mass.Ix": 949}).mass.Ix == pytest.approx(
        949 * SLUG_FT2, rel=1e-15
    )
    explicit = fm.load("c182.yaml", overrides={"mass.Ix": "949 slug*ft^2"})
    assert fm.load("c182.yaml", overrides={"mass.Ix": "949"}).mass.Ix == explicit.mass.Ix
    si = fm.load("c182.yaml", overrides={"mass.Ix": "1286.67 kg*m^2"})  # a unit given: that one
    assert si.mass.Ix == 1286.67
    bare_field = fm.load("c182.yaml", overrides={"aerodynamics.Cl_p": -0.5})  # written bare
    assert bare_field.aero.Cl_p == pytest.approx(-0.25)  # b/2V -> l/V (l = b): halved


def test_the_issue_instance_on_the_command_line():
    swept = run_fm("sweep", "c182.yaml", "--set", "mass.Ix=948:949:2", "-f", "csv")
    assert swept.code == 0, swept.err
    rows = list(csv.DictReader(io.StringIO(swept.out)))
    roll = [r for r in rows if r["mode"] == "roll"]
    want = fm.modes(fm.load("c182.yaml")).roll.sigma  # -13.014, not -17.61
    assert float(roll[0]["sigma_1_s"]) == pytest.approx(want, rel=ROOTS_RTOL)
    assert [float(r["mass.Ix_kg_m2"]) for r in roll] == pytest.approx(
        [948 * SLUG_FT2, 949 * SLUG_FT2], rel=1e-15
    )
    sampled = run_fm("sweep", "c182.yaml", "--sample", "mass.Ix=normal(948, 0)",
                     "--samples", "5", "-f", "json")  # fmt: skip
    assert sampled.code == 0, sampled.err
    js = json.loads(sampled.out)
    roll = js["summary"][0]["modes"]["roll"]["figures"]["sigma"]
    assert roll["q50_1_s"] == pytest.approx(want, rel=ROOTS_RTOL)
    (dist,) = js["sampled"]
    assert (dist["key"], dist["unit"], dist["mean"]) == ("mass.Ix_kg_m2", "slug*ft^2", 948.0)


def test_the_table_names_the_unit_of_each_column():
    r = run_fm("sweep", "c182.yaml", "--set", "mass.Ix=948:949:2")
    assert r.code == 0, r.err
    assert "Ix 948 to 949 slug*ft^2 = 1285.32 to 1286.67 kg*m^2 (2 points)" in r.out
    assert "[kg*m^2]" in r.out and "1285.3" in r.out
    imperial = run_fm("sweep", "c182.yaml", "--set", "mass.Ix=948:949:2", "--units", "imperial")
    assert "[slug*ft^2]" in imperial.out and "948 " in imperial.out
    mc = run_fm("sweep", "c182.yaml", "--sample", "mass.Ix=uniform(940, 950)", "--samples", "50",
                "--set", "mass.Iz=1967:1970:2")  # fmt: skip
    assert mc.code == 0, mc.err
    assert "mass.Ix ~ uniform(940, 950) slug*ft^2" in mc.out
    assert "mass.Iz 1967 to 1970 slug*ft^2 = " in mc.out


def test_truncation_bounds_are_in_the_distributions_unit():
    bare = "normal(948, 10%, min=930, max=960)"
    r = run_fm("sweep", "c182.yaml", "--sample", f"mass.Ix={bare}", "--samples", "400", "-f", "csv")
    assert r.code == 0, r.err
    ix = np.array([float(row["mass.Ix_kg_m2"]) for row in csv.DictReader(io.StringIO(r.out))])
    assert ix.min() >= 930 * SLUG_FT2 * (1 - 1e-15) and ix.max() <= 960 * SLUG_FT2 * (1 + 1e-15)
    kw = dict(samples=400, seed=4)
    one = monte_carlo("c182.yaml", sample={"mass.Ix": bare}, **kw).to_dict()
    two = monte_carlo("c182.yaml", sample={"mass.Ix": f"{bare} slug*ft^2"}, **kw).to_dict()
    assert json.dumps(one, sort_keys=True) == json.dumps(two, sort_keys=True)


def _write(tmp_path, text: str):
    f = tmp_path / "ac.yaml"
    f.write_text(text)
    return str(f)


def test_a_bare_field_in_a_per_degree_file_is_per_degree(tmp_path):
    """A coefficient written bare under angle_basis: per_deg is per degree: so is a bare --set
    value; the CSV column is per radian (SI)."""
    text = (bundled_dir() / "airbus.yaml").read_text()
    assert "angle_basis: per_rad" in text and "  Cn_beta: 1.75\n" in text
    text = text.replace("angle_basis: per_rad", "angle_basis: per_deg")
    text = text.replace("  Cn_beta: 1.75\n", "  Cn_beta: 0.0305\n")
    path = _write(tmp_path, text)
    try:
        want = _modes_roots(path)
    except InputError:  # pragma: no cover - the other derivatives per degree: refused
        pytest.skip("the per-degree variant of the file is refused")
    s = fm.sweep(path, fields={"aerodynamics.Cn_beta": [0.0305, 0.031]})
    np.testing.assert_allclose(_sorted_roots(s.roots[0]), want, rtol=ROOTS_RTOL)
    assert s.plan.axes[0].key == "aerodynamics.Cn_beta_1_rad"
    assert s.parameters["aerodynamics.Cn_beta"][0] == pytest.approx(0.0305 * 180 / math.pi)


def test_a_field_written_as_a_flight_level_takes_feet(tmp_path):
    text = (bundled_dir() / "mirage.yaml").read_text()
    old = "  altitude: 30000 ft"
    assert old in text
    path = _write(tmp_path, text.replace(old, "  altitude: FL300"))
    s = fm.sweep(path, fields={"condition.altitude": [30000.0, 31000.0]})
    np.testing.assert_allclose(_sorted_roots(s.roots[0]), _modes_roots(path), rtol=ROOTS_RTOL)
    assert s.parameters["condition.altitude"] == pytest.approx([9144.0, 9448.8], rel=1e-15)
