"""``--conventions file``: results back in the aircraft file's declared conventions.

The coefficients of ``fm check --detail --conventions file`` are the file's numbers: the inverse of
the loader's conversion (per deg, b/2V, stability axes, control signs) applied to the model.
Tolerance: a round trip of products by exact factors and a rotation by cos/sin of the same angle
loses a few ulps: 1e-12 relative, 1e-15 absolute for the zeros (a zero rotated to body axes and
back is ~1e-18, not 0).
"""

from __future__ import annotations

import dataclasses
import json
import math

import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

import flightmech as fm
from flightmech import conventions as C
from flightmech.model import AERO_KEYS, Conventions, Geometry, LateralAero

from . import docexamples as D
from .conftest import ROOT, close, run_fm

DATA = ROOT / "tests" / "data" / "conventions"
FILES = sorted(p.name for p in DATA.glob("*.yaml"))
REL, ABS = 1e-12, 1e-15


def _load(name: str):
    return fm.load(DATA / name)


def _written(name: str) -> dict[str, float]:
    aero = yaml.safe_load((DATA / name).read_text())["aerodynamics"]
    return {k: float(v) for k, v in aero.items() if k not in ("axes", "axes_alpha")}


@pytest.mark.parametrize("name", FILES)
def test_file_coefficients_are_the_files_numbers(name):
    ac = _load(name)
    back = fm.in_conventions(ac.aero, ac)
    for k, want in _written(name).items():
        assert close(getattr(back, k), want, rel=REL, abs_=ABS), (k, getattr(back, k), want)


@pytest.mark.parametrize("name", FILES)
def test_round_trip_through_notes_coefficients(name):
    ac = _load(name)
    c = ac.conventions
    there = C.file_coefficients(ac.aero, ac.geometry, c)
    again = C.notes_coefficients(there, ac.geometry, c)
    for k in AERO_KEYS:
        assert close(getattr(again, k), getattr(ac.aero, k), rel=REL, abs_=ABS), k


def test_cy_p_cy_r_normalisation_and_axes():
    """CY_p, CY_r change with the rate normalisation (C(l/V) = C(b/2V) b/(2l)) and rotate as a
    vector of rate derivatives; the round trip holds with them (constructed, loader-free)."""
    ac = fm.load(DATA / "b2v_deg_stability_right.yaml")
    c = ac.conventions
    file_aero = dataclasses.replace(
        C.file_coefficients(ac.aero, ac.geometry, c), CY_p=-0.075, CY_r=0.214
    )
    notes = C.notes_coefficients(file_aero, ac.geometry, c)
    b, l, a = ac.geometry.b, ac.geometry.l, c.stability_alpha
    # body axes: (CY_p, CY_r)_b = R (CY_p, CY_r)_s, then l/V = b/2V * b / (2 l)
    k = b / (2 * l)
    want_p = (math.cos(a) * -0.075 - math.sin(a) * 0.214) * k
    want_r = (math.sin(a) * -0.075 + math.cos(a) * 0.214) * k
    assert close(notes.CY_p, want_p, rel=REL, abs_=ABS) and close(
        notes.CY_r, want_r, rel=REL, abs_=ABS
    )
    back = C.file_coefficients(notes, ac.geometry, c)
    assert close(back.CY_p, -0.075, rel=REL, abs_=ABS) and close(
        back.CY_r, 0.214, rel=REL, abs_=ABS
    )


@pytest.mark.parametrize("name", FILES)
def test_fm_check_detail_conventions_file(name):
    _load(name)
    r = run_fm("check", DATA / name, "--detail", "--conventions", "file", "-f", "json")
    assert r.code == 0, r.err
    rows = json.loads(r.out)["tables"]["model"]["rows"]
    got = {
        row["quantity"].split()[1]: row["value"]
        for row in rows
        if row["quantity"].startswith("coefficient")
    }
    for k, want in _written(name).items():
        assert close(got[k], want, rel=REL, abs_=ABS), (k, got[k], want)


def test_notes_is_the_default_and_unchanged():
    a = run_fm("check", DATA / "b2v_deg_stability_right.yaml", "--detail", "-f", "json")
    b = run_fm(
        "check", DATA / "b2v_deg_stability_right.yaml", "--detail", "-f", "json",
        "--conventions", "notes",
    )  # fmt: skip
    assert a.code == b.code == 0 and a.out == b.out
    assert "Resolved model (internal convention)" in a.out


@pytest.fixture(autouse=True)
def _wide(monkeypatch):
    monkeypatch.setenv("COLUMNS", "400")  # one line per header line and note


def test_header_states_the_files_conventions():
    r = run_fm("modes", DATA / "b2v_deg_stability_right.yaml", "--conventions", "file")
    assert r.code == 0, r.err
    line = next(x for x in r.out.splitlines() if "conventions:" in x)
    for word in ("the file's", "stability axes at α 4 deg", "p*b/2V", "per deg"):
        assert word in line
    assert "δa>0 stick right" in r.out and "δr>0 right pedal" in r.out


def test_derivatives_control_signs_follow_the_file():
    name = DATA / "b2v_deg_stability_right.yaml"
    notes = json.loads(run_fm("derivatives", name, "-f", "json").out)
    file = json.loads(run_fm("derivatives", name, "-f", "json", "--conventions", "file").out)
    dn, df = notes["derivatives"], file["derivatives"]
    for k in dn:
        if "delta_a" in k or "delta_r" in k:
            assert df[k] == -dn[k], k
        elif k not in ("A", "B", "condition"):
            assert df[k] == dn[k], k
    assert file["input_matrix"]["B"] == [[-x for x in row] for row in notes["input_matrix"]["B"]]
    assert file["conventions"]["delta_a_positive"] == "stick right"


def test_derivative_level_file_changes_control_signs_only(tmp_path):
    text = (ROOT / "aircraft" / "mirage.yaml").read_text()
    p = tmp_path / "mirage_right.yaml"
    p.write_text(text.replace("aileron: stick_left", "aileron: stick_right"))
    ac = fm.load(p)
    back = fm.in_conventions(ac.aero, ac)
    assert back.Cl_delta_a == -ac.aero.Cl_delta_a and back.Cl_p == ac.aero.Cl_p
    r = run_fm("derivatives", p, "--conventions", "file")
    assert r.code == 0, r.err
    assert "only the signs follow it" in r.out and "δa>0 stick right" in r.out


def test_turn_controls_and_readings_in_the_files_signs():
    name = DATA / "b2v_deg_stability_right.yaml"
    args = ("turn", name, "--bank", "20", "-f", "json")
    notes, file = (json.loads(run_fm(*args, *x).out) for x in ((), ("--conventions", "file")))
    for sn, sf in zip(notes["solutions"], file["solutions"], strict=True):
        for k in ("delta_a_rad", "delta_r_rad"):
            if k in sn:
                assert sf[k] == -sn[k]
        assert sf["phi_rad"] == sn["phi_rad"]
    table = run_fm("turn", name, "--bank", "20", "--conventions", "file").out
    assert "δa > 0: stick to the RIGHT; δr > 0: RIGHT pedal (the file's signs)" in table


def test_tf_gains_in_the_files_signs():
    name = DATA / "b2v_deg_stability_right.yaml"
    notes = fm.transfer_functions(fm.load(name))
    file = fm.transfer_functions(C.with_file_signs(fm.load(name)))
    for out in ("phi", "beta", "p", "r"):
        for u in ("delta_a", "delta_r"):
            assert file.tf(out, u).static_gain == pytest.approx(-notes.tf(out, u).static_gain)
    r = run_fm("tf", name, "--conventions", "file", "-f", "csv")
    assert r.code == 0, r.err


def test_response_amplitude_in_the_files_sign():
    """+1 deg of a stick-right aileron is -1 deg of the notes' one: every state the opposite."""
    name = DATA / "b2v_deg_stability_right.yaml"
    base = ("response", name, "--input", "delta_a", "--amplitude", "1deg", "-f", "json")
    notes = json.loads(run_fm(*base).out)
    file = json.loads(run_fm(*base, "--conventions", "file").out)
    assert file["header"]["input"].endswith("(δa>0 stick right, δr>0 right pedal)")
    assert file["header"]["input"].startswith(notes["header"]["input"])
    for state, figures in notes["summary"].items():
        for key, value in figures.items():
            if key.startswith(("final", "end")):
                assert file["summary"][state][key] == pytest.approx(-value, rel=1e-12), key
    r = run_fm(*base[:-2], "--conventions", "file")
    assert r.code == 0, r.err


def test_bad_choice_is_a_usage_error():
    r = run_fm("modes", "airbus.yaml", "--conventions", "mine")
    assert r.code == 2 and "--conventions" in r.err


# ------------------------------------------------------------------------------------------------
# docs/conventions.md: every example is run
# ------------------------------------------------------------------------------------------------

EXAMPLES = D.examples("docs/conventions.md")


def test_the_page_has_examples():
    kinds = [e.kind for e in EXAMPLES]
    assert kinds.count("console") >= 5 and kinds.count("script") == 1
    assert all(e.shown for e in EXAMPLES)


@pytest.mark.parametrize("example", EXAMPLES, ids=str)
def test_doc_example(example, tmp_path):
    D.verify(example, tmp_path)


# ------------------------------------------------------------------------------------------------
# The inverse for any declared convention (property test against the forward conversion)
# ------------------------------------------------------------------------------------------------

_COEF = st.floats(-20, 20, allow_nan=False).filter(lambda x: x == 0 or abs(x) > 1e-6)


@settings(max_examples=200, deadline=None)
@given(
    values=st.lists(_COEF, min_size=15, max_size=15),
    rates=st.sampled_from(("l/V", "b/2V")),
    basis=st.sampled_from(("per_rad", "per_deg")),
    axes=st.sampled_from(("body", "stability")),
    alpha=st.floats(-0.3, 0.5),
    aileron=st.sampled_from(("stick_left", "stick_right")),
    rudder=st.sampled_from(("left_pedal", "right_pedal")),
    l=st.floats(0.5, 10),
    b=st.floats(5, 60),
)
def test_file_coefficients_inverts_notes_coefficients(
    values, rates, basis, axes, alpha, aileron, rudder, l, b
):
    """notes_coefficients (the loader's conversion) then file_coefficients gives the file's
    numbers back; each is a rotation by alpha and products by exact factors: 1e-12 relative to
    the largest coefficient of its rotation pair (a small one beside a large one keeps the
    large one's absolute rounding)."""
    names = [f.name for f in dataclasses.fields(LateralAero)]
    file_aero = LateralAero(**dict(zip(names, values, strict=True)))
    c = Conventions(
        rate_normalisation=rates, angle_basis=basis, aero_axes=axes,
        aero_alpha=alpha if axes == "stability" else None, aileron=aileron, rudder=rudder,
    )  # fmt: skip
    geometry = Geometry(S=16.0, l=l, b=b)
    back = C.file_coefficients(C.notes_coefficients(file_aero, geometry, c), geometry, c)
    scale = max(abs(v) for v in values) or 1.0
    for k in names:
        assert abs(getattr(back, k) - getattr(file_aero, k)) <= 1e-12 * scale, k


def test_in_conventions_refuses_results_it_cannot_convert_by_name(airbus):
    with pytest.raises(TypeError, match="with_file_signs"):
        fm.in_conventions(fm.transfer_functions(airbus), airbus)
