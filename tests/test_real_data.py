"""Real aircraft data typed in as printed (issue 11): CY_p and CY_r, weights, one alpha for data in
stability axes, the file's condition that cannot be resolved, the alpha an option or a sweep
drops, the aliases of the coefficients.

The bundled American example is aircraft/c182.yaml: J. Roskam, Airplane Flight Dynamics and
Automatic Flight Controls, Part I, Appendix B, Table B1 (Airplane A, Cessna 182, cruise), as
transcribed in FlightGear/flightgear src/FDM/SP/AISim.cpp and in zeta-plusplus/AircraftDynamics
RigidBodyFDM/Components/LateralLTISS00.mo (the file's header cites the commits). Unit factors are
exact definitions (ft = 0.3048 m, lbf = 0.45359237 kg * 9.80665 m/s^2), so conversions are
checked to rounding (1e-12 relative).
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
import yaml

import flightmech as fm
from flightmech.axes import aero_to_body, aero_to_stability, inertia_to_body
from flightmech.errors import InputError
from flightmech.lateral import lateral_derivatives
from flightmech.loader import AERO_ALIASES, bundled_dir, load_aircraft
from flightmech.model import AERO_KEYS, LateralAero, MassProperties

from .conftest import run_fm

FT = 0.3048
LBF = 0.45359237 * 9.80665
SLUG_FT2 = LBF * FT  # slug*ft^2 = lbf*s^2*ft [kg*m^2]
DEG = math.pi / 180
C182 = bundled_dir() / "c182.yaml"

TRANSCRIPTION = {
    "CY_beta": -0.393,
    "CY_p": -0.075,
    "CY_r": 0.214,
    "CY_delta_a": 0.0,
    "CY_delta_r": 0.187,
    "Cl_beta": -0.0923,
    "Cl_p": -0.484,
    "Cl_r": 0.0798,
    "Cl_delta_a": 0.229,
    "Cl_delta_r": 0.0147,
    "Cn_beta": 0.0587,
    "Cn_p": -0.0278,
    "Cn_r": -0.0937,
    "Cn_delta_a": -0.0216,
    "Cn_delta_r": -0.0645,
}
"""Roskam Table B1, Airplane A, cruise: the lateral derivatives as printed (stability axes, per
rad, rates p b/2V, r b/2V, the book's control signs), identical in both transcriptions."""


@pytest.fixture(scope="module")
def c182():
    return fm.load("c182.yaml")


@pytest.fixture(scope="module")
def c182_doc() -> dict:
    return yaml.safe_load(C182.read_text())


def load_doc(tmp_path, doc: dict, name: str = "variant.yaml"):
    path = tmp_path / name
    path.write_text(yaml.safe_dump(doc, sort_keys=False, allow_unicode=True))
    return load_aircraft(path).aircraft, path


def roots(ac, spec=None):
    d, _ = lateral_derivatives(ac, spec)
    return np.sort_complex(np.linalg.eigvals(d.state_matrix()))


# ------------------------------------------------------------------------------------------------
# The bundled American example
# ------------------------------------------------------------------------------------------------


def test_c182_holds_the_transcribed_numbers(c182_doc):
    """The file's aerodynamics are the transcription's fifteen derivatives, under their aliases
    where the file uses them; W, inertias and span as printed."""
    aero = c182_doc["aerodynamics"]
    written = {AERO_ALIASES.get(k, k): v for k, v in aero.items() if k != "axes"}
    assert written == TRANSCRIPTION
    assert c182_doc["mass"] == {
        "W": "2650 lbf",
        "Ix": "948 slug*ft^2",
        "Iy": "1346 slug*ft^2",
        "Iz": "1967 slug*ft^2",
        "Ixz": "0 slug*ft^2",
    }
    assert c182_doc["geometry"] == {"S": "174 ft^2", "b": "36 ft", "c": "4.9 ft"}
    assert c182_doc["conventions"]["rate_normalisation"] == "b/2V"
    assert "Roskam" in c182_doc["source"] and "AISim.cpp" in c182_doc["source"]


def test_c182_loads_to_the_converted_model(c182):
    """b/2V with l = b: C(l/V) = C(b/2V) / 2 for the p, r moment and side-force derivatives
    (b^2/(2 l^2) and b/(2 l)), unchanged for beta and controls; stick_right flips delta_a; the
    stability axes are those of the trimmed cruise (alpha_e within 1e-4 deg of the book's 0)."""
    assert c182.warnings == ()
    b = 36 * FT
    assert c182.geometry.l == pytest.approx(b, rel=1e-15)
    assert c182.mass.m == pytest.approx(2650 * LBF / 9.80665, rel=1e-15)
    assert c182.mass.m == pytest.approx(2650 * 0.45359237, rel=1e-15)  # lbf / g0 = lbm
    assert c182.mass.Ix == pytest.approx(948 * SLUG_FT2, rel=1e-12)
    alpha = c182.conventions.aero_alpha
    assert abs(alpha) < 1e-4 * DEG and c182.conventions.axes_alpha_stated is False
    given = dict(TRANSCRIPTION)
    for k in ("Cl_p", "Cl_r", "Cn_p", "Cn_r", "CY_p", "CY_r"):
        given[k] /= 2
    for k in ("CY_delta_a", "Cl_delta_a", "Cn_delta_a"):
        given[k] = -given[k]
    expected = aero_to_body(LateralAero(**given), alpha)
    for k in AERO_KEYS:
        assert getattr(c182.aero, k) == pytest.approx(getattr(expected, k), rel=1e-12, abs=1e-15)
    assert c182.aero.CY_p == pytest.approx(-0.0375, rel=1e-3)  # rotated by 2e-5 deg only


def test_c182_runs_through_every_command(tmp_path):
    for args in (
        ["check", "c182.yaml"],
        ["check", "c182.yaml", "--detail"],
        ["derivatives", "c182.yaml"],
        ["modes", "c182.yaml"],
        ["modes", "c182.yaml", "-n", "2"],
        ["tf", "c182.yaml"],
        ["response", "c182.yaml", "-i", "aileron", "--duration", "10s"],  # |phi| < 60 deg
        ["turn", "c182.yaml", "--omega", "10deg/s"],
        ["sweep", "c182.yaml", "--speed", "40:80:5", "-f", "csv"],
    ):
        r = run_fm(*args)
        assert r.code == 0, (args, r.err)
        assert r.err == "", (args, r.err)


def test_c182_check_states_the_weight_and_the_axes():
    r = run_fm("check", "c182.yaml", "-f", "json")
    assert r.code == 0, r.err
    data = json.loads(r.out)
    rows = {row["path"]: row for row in data["tables"]["values"]["rows"]}
    assert rows["mass.W"]["from"] == "2650 lbf" and rows["mass.W"]["unit"] == "N"
    m = rows["mass.m"]
    assert m["from"] == "W: 2650 lbf" and m["unit"] == "kg"
    assert "g0 = 9.80665 m/s^2" in m["note"]
    for key in ("CY_p", "CY_r"):
        assert rows[f"aerodynamics.{key}"]["value"] == TRANSCRIPTION[key]
    summary = run_fm("check", "c182.yaml").out
    assert "W: 2650 lbf" in summary and "aerodynamics.axes_alpha" in summary


def test_every_bundled_file_loads_and_checks():
    for name in fm.bundled_aircraft():
        ac = fm.load(name)
        assert ac.warnings == (), name
        r = run_fm("check", name)
        assert r.code == 0 and r.err == "", (name, r.err)
    assert "c182.yaml" in fm.bundled_aircraft()


# ------------------------------------------------------------------------------------------------
# One alpha: the stability axes of the file's own condition, rotated once
# ------------------------------------------------------------------------------------------------


def _stability_doc(c182_doc, alpha_deg: float, *, lift: bool) -> dict:
    """The C182 data in stability axes at a condition of alpha_deg (stated, or trimmed from a
    lift line through it), inertias in stability axes too."""
    doc = json.loads(json.dumps(c182_doc))
    doc["mass"].update(axes="stability", Ixz="60 slug*ft^2")
    doc["condition"] = {"altitude": "5000 ft", "speed": "150 ft/s"}
    if lift:
        doc["lift"] = {"CL0": 0.0, "CL_alpha": 4.41}  # trims at about 8 deg at 150 ft/s
    else:
        doc.pop("lift")
        doc["condition"]["alpha"] = f"{alpha_deg} deg"
    return doc


def _body_doc(stab_doc: dict, ac) -> dict:
    """The same aircraft written in body axes: the loaded (rotated) model, written back."""
    doc = json.loads(json.dumps(stab_doc))
    doc["conventions"] = {"rate_normalisation": "l/V", "angle_basis": "per_rad"}
    doc["geometry"] = {"S": f"{ac.geometry.S!r} m^2", "l": f"{ac.geometry.l!r} m"}
    m = ac.mass
    doc["mass"] = {
        "m": f"{m.m!r} kg",
        **{k: f"{getattr(m, k)!r} kg*m^2" for k in ("Ix", "Iy", "Iz", "Ixz")},
    }
    doc["aerodynamics"] = {k: getattr(ac.aero, k) for k in AERO_KEYS}
    return doc


@pytest.mark.parametrize("lift", [False, True])
def test_stability_axes_at_alpha_equal_the_body_axes_file(tmp_path, c182_doc, lift):
    """A file in stability axes at its condition's alpha (stated 8 deg, or trimmed) and the same
    data rotated by hand to body axes give the same roots to 1e-9, at the file's condition and
    at other load factors and speeds: the rotation is made once, body-fixed."""
    stab, _ = load_doc(tmp_path, _stability_doc(c182_doc, 8.0, lift=lift), "stab.yaml")
    alpha = stab.conventions.aero_alpha
    assert alpha == pytest.approx(8 * DEG, rel=1e-12) if not lift else alpha > 7 * DEG
    assert stab.conventions.stability_alpha == alpha
    raw = _stability_doc(c182_doc, 8.0, lift=lift)
    given = dict(TRANSCRIPTION)
    for k in ("Cl_p", "Cl_r", "Cn_p", "Cn_r", "CY_p", "CY_r"):
        given[k] /= 2
    for k in ("CY_delta_a", "Cl_delta_a", "Cn_delta_a"):
        given[k] = -given[k]
    by_hand = aero_to_body(LateralAero(**given), alpha)
    for k in AERO_KEYS:
        assert getattr(stab.aero, k) == pytest.approx(getattr(by_hand, k), rel=1e-12, abs=1e-15)
    assert raw["mass"]["axes"] == "stability"
    body, _ = load_doc(tmp_path, _body_doc(raw, stab), "body.yaml")
    specs = [None]
    if lift:
        specs += [stab.condition.replace(load_factor=n) for n in (0.5, 2.0, 3.5)]
    specs += [stab.condition.replace(speed=f"{v} ft/s") for v in (120, 200, 260)]
    for spec in specs:
        assert roots(stab, spec) == pytest.approx(roots(body, spec), rel=1e-9, abs=1e-12)
    a = body.condition.alpha if not lift else None
    assert a is None or a == pytest.approx(8 * DEG)


def test_the_rotation_is_not_redone_at_another_load_factor(tmp_path, c182_doc):
    """At n = 2 the trimmed alpha changes, the model does not: the analysis at n = 2 uses the
    body axes of the file's condition (as the body-axis file does), not the stability axes of
    n = 2."""
    stab, _ = load_doc(tmp_path, _stability_doc(c182_doc, 8.0, lift=True))
    d1, c1 = lateral_derivatives(stab)
    d2, c2 = lateral_derivatives(stab, stab.condition.replace(load_factor=2))
    assert c2.alpha > c1.alpha + 5 * DEG
    assert stab.aero == fm.load(stab.files[0]).aero  # one model, whatever the condition
    swept = fm.sweep(stab, load_factor=np.array([1.0, 2.0]))
    for i, d in enumerate((d1, d2)):
        direct = np.sort_complex(np.linalg.eigvals(d.state_matrix()))
        assert np.sort_complex(swept.roots[i]) == pytest.approx(direct, rel=1e-9)


def test_inertias_in_stability_axes_default_to_the_condition_alpha(tmp_path, c182_doc):
    doc = _stability_doc(c182_doc, 6.0, lift=False)
    ac, _ = load_doc(tmp_path, doc)
    given = MassProperties(
        m=2650 * 0.45359237,
        Ix=948 * SLUG_FT2,
        Iy=1346 * SLUG_FT2,
        Iz=1967 * SLUG_FT2,
        Ixz=60 * SLUG_FT2,
    )
    expected = inertia_to_body(given, 6 * DEG)
    for k in ("Ix", "Iz", "Ixz"):
        assert getattr(ac.mass, k) == pytest.approx(getattr(expected, k), rel=1e-12)
    assert ac.conventions.stability_alpha == pytest.approx(6 * DEG, rel=1e-12)


def test_derivatives_in_stability_axes_default_to_the_condition_alpha(tmp_path):
    """The Mirage's primed list in stability axes without axes_alpha: the axes of its condition,
    alpha_e = 3.838 deg (fitted lift), the same model as with axes_alpha: 3.838 deg."""
    doc = yaml.safe_load((bundled_dir() / "mirage.yaml").read_text())
    doc["derivatives"]["axes"] = "stability"
    default, _ = load_doc(tmp_path, doc, "default.yaml")
    doc["derivatives"]["axes_alpha"] = "3.838 deg"
    stated, _ = load_doc(tmp_path, doc, "stated.yaml")
    assert default.conventions.aero_alpha == pytest.approx(3.838 * DEG, rel=1e-9)
    for k in AERO_KEYS:
        assert getattr(default.aero, k) == pytest.approx(
            getattr(stated.aero, k), rel=1e-8, abs=1e-12
        )
    assert stated.warnings == () and default.warnings == ()


def test_axes_alpha_conflict_is_one_located_warning(tmp_path, c182_doc):
    doc = _stability_doc(c182_doc, 8.0, lift=False)
    doc["aerodynamics"]["axes_alpha"] = "0 deg"
    ac, path = load_doc(tmp_path, doc)
    (w,) = ac.warnings
    assert w.severity == "warning" and w.path == "aerodynamics.axes_alpha"
    assert w.file == str(path) and w.line > 0
    lines = path.read_text().splitlines()
    assert lines[w.line - 1].strip().startswith("axes_alpha:")
    alpha_line = next(i for i, t in enumerate(lines, 1) if t.strip().startswith("alpha:"))
    assert "alpha_e = 8 deg stated at condition.alpha, line " + str(alpha_line) in w.message
    assert "got 0 deg at line " + str(w.line) in w.message
    doc["aerodynamics"]["axes_alpha"] = "8.09 deg"  # within 0.1 deg: no warning
    assert load_doc(tmp_path, doc)[0].warnings == ()
    doc["mass"]["axes_alpha"] = "2 deg"
    (w,) = load_doc(tmp_path, doc)[0].warnings
    assert w.path == "mass.axes_alpha" and "got 2 deg" in w.message


def test_axes_alpha_conflict_with_a_trimmed_alpha_names_the_lift_section(tmp_path, c182_doc):
    doc = _stability_doc(c182_doc, 8.0, lift=True)
    doc["aerodynamics"]["axes_alpha"] = "0 deg"
    ac, _ = load_doc(tmp_path, doc)
    (w,) = ac.warnings
    assert "trimmed at the file's condition from the lift section, line" in w.message


# ------------------------------------------------------------------------------------------------
# A condition that cannot be resolved; an alpha dropped by an option or a sweep
# ------------------------------------------------------------------------------------------------


def _no_alpha_doc(c182_doc) -> dict:
    doc = json.loads(json.dumps(c182_doc))
    doc.pop("lift")
    doc["aerodynamics"]["axes"] = "body"
    return doc


def test_unresolvable_condition_is_a_located_error_everywhere(tmp_path, c182_doc):
    _, path = load_doc(tmp_path, _no_alpha_doc(c182_doc), "noalpha.yaml")
    line = path.read_text().splitlines().index("condition:") + 1
    want = (
        f"{path}:{line}:1: condition: alpha_e cannot be resolved (expected condition.alpha, e.g. "
        "alpha: 2 deg, or a lift section to trim it, e.g. lift: {CL_alpha: 5.0, CL0: 0.3}, got "
        "neither)\n"
    )
    for cmd in ("check", "modes", "derivatives", "tf"):
        r = run_fm(cmd, str(path))
        assert r.code == 2 and r.err == want and r.out == "", (cmd, r.err)
    ac = fm.load(path)
    with pytest.raises(InputError) as info:
        fm.modes(ac)
    (p,) = info.value.problems
    assert (p.file, p.line, p.column, p.path) == (str(path), line, 1, "condition")
    assert run_fm("modes", str(path), "--alpha", "1").code == 0


def test_check_of_several_files_reports_the_unresolvable_one(tmp_path, c182_doc):
    _, path = load_doc(tmp_path, _no_alpha_doc(c182_doc), "noalpha.yaml")
    r = run_fm("check", "airbus.yaml", str(path))
    assert r.code == 2 and "alpha_e cannot be resolved" in r.err
    assert "fm check: Airbus" in r.out and "Cessna" not in r.out


def _stated_alpha_doc(c182_doc) -> dict:
    doc = _no_alpha_doc(c182_doc)
    doc["condition"]["alpha"] = "1.5 deg"
    return doc


DROPPED = (
    "takes the stated alpha of 1.5 deg, which holds at n = 1, to another load factor, where it "
    "moves with the lift model's trim, and the aircraft file has no lift section (expected an "
    "alpha given with the load factor, or a lift section in the aircraft file, got neither)"
)


def test_load_factor_option_that_drops_alpha_says_so(tmp_path, c182_doc):
    _, path = load_doc(tmp_path, _stated_alpha_doc(c182_doc))
    for cmd in (["modes"], ["derivatives"], ["tf"], ["response", "-i", "rudder"]):
        r = run_fm(*cmd, str(path), "-n", "1.5")
        assert r.code == 2 and r.err == f"--load-factor: {DROPPED}\n", (cmd, r.err)
        # at the condition's own load factor the stated alpha holds: nothing to move
        same = run_fm(*cmd, str(path), "-n", "1")
        assert same.code == 0 and same.out == run_fm(*cmd, str(path)).out, (cmd, same.err)
    assert run_fm("modes", str(path), "-n", "1.5", "--alpha", "3").code == 0
    assert run_fm("modes", str(path)).code == 0


def test_load_factor_parameter_that_drops_alpha_says_so(tmp_path, c182_doc):
    """The API user gets the same problem: a parameter problem naming load_factor."""
    ac, _ = load_doc(tmp_path, _stated_alpha_doc(c182_doc))
    for call in (
        lambda: fm.modes(ac, ac.condition.replace(load_factor=1.5)),
        lambda: fm.derivatives(ac, ac.condition.replace(load_factor="1.5")),
        lambda: fm.sweep(ac, load_factor=np.linspace(1, 2, 3)),
    ):
        with pytest.raises(InputError) as info:
            call()
        (p,) = info.value.problems
        assert (p.kind, p.path, p.message) == ("parameter", "load_factor", DROPPED)
    fm.modes(ac, ac.condition.replace(load_factor=1.5, alpha="2 deg"))  # alpha given: fine


def test_sweep_over_the_load_factor_that_drops_alpha_names_the_option(tmp_path, c182_doc):
    _, path = load_doc(tmp_path, _stated_alpha_doc(c182_doc))
    r = run_fm("sweep", str(path), "-n", "1:2:3")
    assert r.code == 2 and r.err == f"--load-factor: {DROPPED}\n"


def test_condition_file_that_drops_alpha_is_located(tmp_path, c182_doc):
    _, path = load_doc(tmp_path, _stated_alpha_doc(c182_doc))
    cond = tmp_path / "pullup.yaml"
    cond.write_text("load_factor: 2\n")
    r = run_fm("modes", str(path), "--condition", str(cond))
    assert r.code == 2 and r.err == f"{cond}:1:14: load_factor: {DROPPED}\n"


def test_speed_sweep_holding_a_stated_alpha_says_so_once(tmp_path, c182_doc):
    ac, path = load_doc(tmp_path, _stated_alpha_doc(c182_doc))
    r = fm.sweep(ac, speed=np.linspace(40, 80, 5))
    (w,) = r.plan.warnings
    assert (w.severity, w.kind, w.path) == ("warning", "parameter", "speed")
    assert "holds the stated alpha of 1.5 deg at every point" in w.message
    assert "a lift section" in w.message
    out = run_fm("sweep", str(path), "--speed", "40:80:5", "-f", "csv")
    assert out.code == 0
    assert out.err.splitlines() == [
        "warning: --speed: holds the stated alpha of 1.5 deg at every point (expected a lift "
        "section, to trim alpha at each point, got a stated alpha)"
    ]
    for kw in ({"mach": np.linspace(0.1, 0.2, 3)}, {"altitude": np.linspace(0, 3000, 3)}):
        (w,) = fm.sweep(ac, **kw).plan.warnings
        assert w.path == next(iter(kw))
    assert fm.sweep(fm.load("c182.yaml"), speed=np.linspace(40, 80, 5)).plan.warnings == ()


def test_turn_says_where_the_full_models_alpha_came_from(tmp_path, c182_doc):
    """fm turn --detail: "α from the lift data" only when there are lift data."""
    _, path = load_doc(tmp_path, _stated_alpha_doc(c182_doc))
    held = " ".join(run_fm("turn", str(path), "--omega", "10deg/s", "--detail").out.split())
    assert "from the lift data" not in held
    assert "α held at the stated α_e = 1.5° (no lift data to trim it" in held
    trimmed = " ".join(run_fm("turn", "c182.yaml", "--omega", "10deg/s", "--detail").out.split())
    assert "α from the lift data at the turn's load factor" in trimmed


# ------------------------------------------------------------------------------------------------
# Weights, CY_p and CY_r, the dimensional Y_p and Y_r, the aliases
# ------------------------------------------------------------------------------------------------


def test_weight_in_newton_and_lbf(tmp_path, c182_doc):
    doc = json.loads(json.dumps(c182_doc))
    doc["mass"]["W"] = "11787.8 N"
    ac, _ = load_doc(tmp_path, doc)
    assert ac.mass.m == pytest.approx(11787.8 / 9.80665, rel=1e-15)
    assert ac.conventions.weight is True
    del doc["mass"]["W"]
    doc["mass"]["m"] = "82.37 slug"
    ac, _ = load_doc(tmp_path, doc)
    assert ac.conventions.weight is False


def test_mass_and_weight_problems(tmp_path, c182_doc):
    doc = json.loads(json.dumps(c182_doc))
    doc["mass"] = {"m": "1202 kg", "W": "2650 lbf", **{k: v for k, v in doc["mass"].items()}}
    with pytest.raises(InputError) as info:
        load_doc(tmp_path, doc)
    (p,) = info.value.problems
    assert p.path == "mass.W" and "got m at line" in p.message and "and W at line" in p.message
    doc["mass"] = {"m": "2650 lbf", **{k: v for k, v in c182_doc["mass"].items() if k != "W"}}
    with pytest.raises(InputError) as info:
        load_doc(tmp_path, doc)
    (p,) = info.value.problems
    assert p.message == (
        'wrong dimension (expected mass [kg], got force [N] from "2650 lbf": a weight, write it '
        "as W: 2650 lbf)"
    )
    doc["mass"].pop("m")
    with pytest.raises(InputError) as info:
        load_doc(tmp_path, doc)
    (p,) = info.value.problems
    assert p.message == "missing (expected m [kg] or the weight W [N], got nothing)"


def test_side_force_rate_coefficients_in_every_form(tmp_path, c182_doc):
    """CY_p, CY_r: per unit of the rate (a "per rad" unit accepted), b/2V -> l/V with b/(2 l),
    rotated with the moment columns between stability and body axes, never sign-flipped."""
    doc = json.loads(json.dumps(c182_doc))
    doc["geometry"]["l"] = "4.9 ft"  # moments on the chord: b/(2 l) = 36/9.8
    doc["conventions"].update(aileron="stick_left", rudder="right_pedal")
    doc["aerodynamics"]["CY_p"] = "-0.075 per rad"
    ac, _ = load_doc(tmp_path, doc)
    a = ac.conventions.aero_alpha
    c, s = math.cos(a), math.sin(a)
    p, r = -0.075 * 36 / 9.8, 0.214 * 36 / 9.8
    assert ac.aero.CY_p == pytest.approx(c * p - s * r, rel=1e-12)
    assert ac.aero.CY_r == pytest.approx(s * p + c * r, rel=1e-12)
    stab = aero_to_stability(ac.aero, a)
    assert (stab.CY_p, stab.CY_r) == pytest.approx((p, r), rel=1e-12)


def test_dimensional_side_force_rate_derivatives(tmp_path):
    """derivatives.Y_p, Y_r [m/s] or Y_p_V, Y_r_V [-]: the coefficient Y_x m V / (q S l)."""
    doc = yaml.safe_load((bundled_dir() / "mirage.yaml").read_text())
    doc["derivatives"].update(Y_p="-2.5 m/s", Y_r_V=0.012)
    ac, _ = load_doc(tmp_path, doc)
    d, cond = lateral_derivatives(ac)
    rho, V = cond.density, cond.speed
    assert ac.aero.CY_p == pytest.approx(-2.5 / (0.5 * rho * V), rel=1e-12)
    assert ac.aero.CY_r == pytest.approx(0.012 * V / (0.5 * rho * V), rel=1e-12)
    doc["derivatives"]["Y_p_V"] = 0.1
    with pytest.raises(InputError, match=r"derivatives.Y_p: given twice"):
        load_doc(tmp_path, doc)
    prov = {p.path for p in ac.provenance}
    assert {"derivatives.Y_p", "derivatives.Y_r_V"} <= prov


@pytest.mark.parametrize("alias", sorted(AERO_ALIASES))
def test_each_alias_is_its_full_name(tmp_path, alias):
    doc = yaml.safe_load((bundled_dir() / "airbus.yaml").read_text())
    full = AERO_ALIASES[alias]
    doc["aerodynamics"][alias] = doc["aerodynamics"].pop(full)
    ac, _ = load_doc(tmp_path, doc)
    assert ac.aero == fm.load("airbus.yaml").aero
    assert f"aerodynamics.{alias}" in {p.path for p in ac.provenance}


def test_alias_and_full_name_together_name_both(tmp_path):
    doc = yaml.safe_load((bundled_dir() / "airbus.yaml").read_text())
    doc["aerodynamics"]["Cn_b"] = 1.7
    with pytest.raises(InputError) as info:
        load_doc(tmp_path, doc)
    (p,) = info.value.problems
    assert p.path == "aerodynamics.Cn_b"
    assert p.message.startswith("Cn_beta given twice (expected Cn_beta or its alias Cn_b, got ")
    assert "Cn_beta at line" in p.message and "Cn_b at line" in p.message


def test_key_suggestions_prefer_the_aliases():
    from flightmech.loader import SECTION_KEYS, did_you_mean

    keys = SECTION_KEYS["aerodynamics"]
    assert did_you_mean("Cl_dA", keys, prefer=AERO_ALIASES) == "Cl_da"
    assert did_you_mean("cn_DR", keys, prefer=AERO_ALIASES) == "Cn_dr"
    assert did_you_mean("Cl_delta_ail", keys, prefer=AERO_ALIASES) == "Cl_delta_a"
    assert did_you_mean("CY_beat", keys, prefer=AERO_ALIASES) == "CY_beta"
    r = run_fm("check", "c182.yaml", "--format", "json")
    assert r.code == 0  # Cl_da, Cn_dr, ... are keys, not typos of Cl_r


def test_a_condition_built_by_the_caller_without_alpha_names_the_parameter(tmp_path, c182_doc):
    ac, _ = load_doc(tmp_path, _no_alpha_doc(c182_doc))
    with pytest.raises(InputError) as info:
        fm.modes(ac, fm.ConditionSpec(altitude=1000.0, speed=60.0))
    (p,) = info.value.problems
    assert (p.kind, p.path, p.file) == ("parameter", "condition", "")


@pytest.mark.parametrize("name", ["c182.yaml", "avl_lightplane.yaml"])
def test_check_in_the_files_conventions_gives_the_numbers_as_printed(name):
    """Stability-axis data without a stated axes_alpha (the C182: the axes of its trimmed
    condition; the AVL file: its Alpha): --conventions file rotates back with the alpha the loader
    recorded for the aerodynamics (Conventions.aero_alpha), and the C182 comes back as printed."""
    ac = fm.load(name)
    assert ac.conventions.aero_alpha is not None
    r = run_fm("check", name, "--conventions", "file", "--detail", "-f", "json")
    assert r.code == 0, r.err
    if name == "c182.yaml":
        back = fm.in_conventions(ac.aero, ac)
        for k, v in TRANSCRIPTION.items():
            assert getattr(back, k) == pytest.approx(v, rel=1e-12, abs=1e-15), k
