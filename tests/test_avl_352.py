"""Real AVL 3.52 output, side by side with AVL itself.

tests/data/avl/avl352/supra.st (readable), supra_dermats.st (DERMATS) and supra.sb (body axes)
are the ST and SB output of one AVL 3.52 run of AVL's Supra sailplane, and supra_modes.txt AVL's
own eigenvalues of that run with the run case's parameters; its header states the program
(OptVL 2.5.0, AVL 3.52 in double precision), the input geometry, the run case and the command
sequence. Tolerances: the readable files print six decimals (half a unit of the last printed
digit, :func:`flightmech.avl.half_unit`, plus the rounding of a rotation's inputs), the DERMATS
file sixteen significant digits.
"""

from __future__ import annotations

import json
import math
import re
from pathlib import Path

import numpy as np
import pytest

from flightmech import avl
from flightmech import loader as L
from tests.conftest import ROOT, run_fm

DATA = ROOT / "tests" / "data" / "avl" / "avl352"
ST, DERMATS, SB, MODES = (
    DATA / n for n in ("supra.st", "supra_dermats.st", "supra.sb", "supra_modes.txt")
)
SIGNS = ("--aileron-positive", "stick_left", "--rudder-positive", "left_pedal")
MAPPED = ("--aileron", "aileron", "--rudder", "rudder", *SIGNS)
ELEVATOR = ("--elevator", "elevator", "--elevator-positive", "trailing_edge_down")


def run_case() -> tuple[dict[str, float], list[complex]]:
    """The run case's parameters (``# key = value``) and AVL's eigenvalues of supra_modes.txt."""
    params, roots = {}, []
    for line in MODES.read_text().splitlines():
        m = re.fullmatch(r"# (\w+) = (\S+)", line)
        if m:
            params[m.group(1)] = float(m.group(2))
        elif line.strip() and not line.startswith("#"):
            re_, im = (float(x) for x in line.split())
            roots.append(complex(re_, im))
    return params, roots


def sb_values(path=SB) -> dict[str, float]:
    """The NAME = value pairs of the SB file (a test-side reader, independent of fm's)."""
    return {m[0]: float(m[1]) for m in re.findall(r"(\w+)\s*=\s*(-?\d+\.\d+)", path.read_text())}


def template(tmp_path, alpha_text: str) -> str:
    """The run's mass and condition as an fm template: AVL's mass properties about the c.g.
    (fm's Ixz = -AVL's Izx), V, rho, g, AVL's Alpha and elevation angle theta = 0."""
    p, _ = run_case()
    t = tmp_path / "supra_template.yaml"
    t.write_text(
        "name: Supra (AVL 3.52)\n"
        f"mass:\n  m: {p['mass_kg']!r} kg\n  Ix: {p['Ixx_kg_m2']!r} kg*m^2\n"
        f"  Iy: {p['Iyy_kg_m2']!r} kg*m^2\n  Iz: {p['Izz_kg_m2']!r} kg*m^2\n"
        f"  Ixz: {-p['Izx_kg_m2']!r} kg*m^2\n"
        f"condition:\n  speed: {p['V_m_s']!r} m/s\n  density: {p['rho_kg_m3']!r} kg/m^3\n"
        f"  g: {p['g_m_s2']!r} m/s^2\n  alpha: {alpha_text} deg\n  theta: {p['theta_deg']!r} deg\n"
    )
    return str(t)


def imported(tmp_path, st=DERMATS, *extra: str) -> str:
    st_obj = avl.read_st(st)
    tpl = template(tmp_path, st_obj.entry("Alpha").text)
    out = tmp_path / f"{st.stem}.yaml"
    r = run_fm("import", "avl", st, "--length-unit", "in", *MAPPED, *extra, "--template", tpl,
               "-o", out)  # fmt: skip
    assert r.code == 0, r.err
    return str(out)


def fm_roots(path: str, axis: str = "both") -> list[complex]:
    """fm's roots of a file (``axis``: ``lateral``, ``longitudinal`` or both), pairs as two."""
    r = run_fm("modes", path, "-f", "json")
    assert r.code == 0, r.err
    d = json.loads(r.out)
    axes = {"lateral": [d["modes"]], "longitudinal": [d["longitudinal"]["modes"]]}
    out = []
    for modes in axes.get(axis, axes["lateral"] + axes["longitudinal"]):
        for m in modes.values():
            z = complex(m["root"]["re"], m["root"]["im"])
            out += [z, z.conjugate()] if z.imag else [z]
    return out


def nearest(z: complex, roots: list[complex]) -> complex:
    return min(roots, key=lambda w: abs(w - z))


# ------------------------------------------------------------------------------------------------
# Reading AVL 3.52's files
# ------------------------------------------------------------------------------------------------


def test_readable_352_zero_padded_indices_and_design_variables():
    """AVL 3.52's readable ST prints ``elevator d03`` and ``Cmd03 =``, the drag rows and the
    design variable's columns (``twist g01``, ``CLg01``): all read; d3 and d03 name one control."""
    st = avl.read_st(ST)
    assert st.format is avl.StFormat.READABLE and st.padded_indices
    assert st.control_moment_axes is avl.ControlAxes.STABILITY
    assert [(c.name, c.key) for c in st.controls] == [
        ("flap", "d01"),
        ("aileron", "d02"),
        ("elevator", "d03"),
        ("rudder", "d04"),
    ]
    assert st.control("d3") is st.control("d03") is st.control("Elevator")
    elevator = st.control("d03")
    assert (elevator.CL, elevator.CD, elevator.Cm) == (0.007116, 0.000089, -0.030467)
    assert elevator.deflection == 0.17315
    assert st.designs == ("twist",) and st.value("CLg01") == 0.023614
    assert (st.value("CDa"), st.value("CDq"), st.CDvis) == (0.086802, 0.112222, 0.015)
    assert st.entry("Cmd03").line == 64


def test_dermats_352_design_variables_and_every_value_as_the_readable_file():
    """The DERMATS file with a design variable (the CLg* rows) is read; every value the two
    files share agrees to the readable file's printed digits."""
    a, b = avl.read_st(ST), avl.read_st(DERMATS)
    assert b.format is avl.StFormat.DERMATS and b.designs == ("twist",)
    assert b.value("CLg1") == 2.361397629386577e-02 and b.value("eg1") == 3.029911461377433e-03
    assert [c.name for c in b.controls] == [c.name for c in a.controls]
    dermats = {e.label: e.value for e in b.entries}
    shared = 0
    for e in a.entries:
        label = re.sub(r"([dg])0(\d)$", r"\1\2", e.label)  # Cmd03 -> Cmd3, CLg01 -> CLg1
        if label in dermats:
            assert abs(dermats[label] - e.value) <= avl.half_unit(e.text) * (1 + 1e-9), label
            shared += 1
    needed = {*avl.LATERAL, *avl.LONGITUDINAL, "CDa", "CDq", "Sref", "Cref", "Bref", "Alpha"}
    needed |= {f"{m}d0{k}" for m in ("CL", "CY", "CD", "Cl", "Cm", "Cn") for k in range(1, 5)}
    assert needed <= {e.label for e in a.entries} and shared >= len(needed)


def test_352_readable_control_moments_are_stability_axes_sb_twin():
    """supra.sb (body axes) of the same run prints Cnd02 = 0.000070 where supra.st prints
    -0.000063: AVL 3.52 rotates the control moments. Read as stability axes (the zero-padded
    layout), fm's body-axis control moments are the SB values to the printed digits."""
    st, sb = avl.read_st(ST), sb_values()
    assert st.value("Cnd02") != sb["Cnd02"]
    coeffs = avl.stability_coefficients(st, st.control("aileron"), st.control("rudder"))
    body = avl.model_aero(coeffs, st.alpha, aileron="stick_left", rudder="left_pedal")
    deg = 180 / math.pi
    for key, label in (
        ("Cl_delta_a", "Cld02"),
        ("Cn_delta_a", "Cnd02"),
        ("Cl_delta_r", "Cld04"),
        ("Cn_delta_r", "Cnd04"),
    ):
        assert getattr(body, key) == pytest.approx(sb[label] * deg, abs=2e-6 * deg), key
    with pytest.raises(Exception) as exc:  # a version before 3.52 stated for this layout
        avl.read_st(ST, "supra.st", avl_version=(3, 40))
    assert "supra.st:58:19: flap: AVL 3.52's layout, zero-padded control indices (d01)" in str(
        exc.value
    )
    assert "got 3.40" in str(exc.value)


def test_sb_side_force_has_the_profile_drag():
    """AVL's body-axis CYv of the run includes the profile drag's side force, its ST CYb does
    not: CYv = CYb - CDo (CDo = CDvis = 0.015 here, the geometry's CDo), to the printed digits."""
    st, sb = avl.read_st(ST), sb_values()
    cdo = avl.profile_drag(st)
    assert cdo.source is avl.CDoSource.CDVIS and cdo.value == 0.015
    coeffs = avl.stability_coefficients(st, None, None, cdo.value)
    assert coeffs["CY_beta"] == pytest.approx(sb["CYv"], abs=1e-6)  # two values of 6 decimals
    assert st.value("CYb") - sb["CYv"] == pytest.approx(0.015, abs=1e-6)


# ------------------------------------------------------------------------------------------------
# fm's modes and AVL's own
# ------------------------------------------------------------------------------------------------


def test_fm_reproduces_avl_eigenvalues(tmp_path):
    """fm import avl of the DERMATS file with --elevator and the run's mass and condition
    (theta = 0, AVL's elevation angle): fm's eight roots are AVL's (apparent mass off, see
    supra_modes.txt). The lateral ones to 1e-9 of each root: 16-digit inputs, round-off
    amplified at most by |roll|/|spiral| ~ 4e4 (observed 2e-12). The longitudinal ones to 1e-6 of
    each root: AVL's printed CLa and CDa leave out the change of the fuselage body's force
    direction with alpha that its eigenmode analysis includes (docs/avl.md; observed 6e-7)."""
    _p, avl_roots = run_case()
    path = imported(tmp_path, DERMATS, *ELEVATOR)
    lateral, longitudinal = fm_roots(path, "lateral"), fm_roots(path, "longitudinal")
    assert len(lateral) == len(longitudinal) == 4 and len(avl_roots) == 8
    matched = set()
    for z in avl_roots:
        w = nearest(z, lateral + longitudinal)
        tol = 1e-9 if w in lateral else 1e-6
        assert abs(w - z) <= tol * abs(z), (z, w)
        matched.add(w)
    assert len(matched) == 8  # each of AVL's roots is another of fm's


def test_without_cdo_or_cd_q_fm_departs_from_avl(tmp_path):
    """The two terms that make the agreement: without CDo (--cdo 0) the spiral root moves by
    0.55 % and the dutch roll's real part by 1.8 %; without CD_q the phugoid's real part by
    0.6 % (thousands of times the tolerances above)."""
    _p, avl_roots = run_case()
    spiral, dutch, phugoid = avl_roots[3], avl_roots[1], avl_roots[6]
    no_cdo = fm_roots(imported(tmp_path, DERMATS, *ELEVATOR, "--cdo", "0"))
    assert abs(nearest(spiral, no_cdo) - spiral) > 3e-3 * abs(spiral)
    assert abs(nearest(dutch, no_cdo).real - dutch.real) > 1e-2 * abs(dutch.real)
    path = Path(imported(tmp_path, DERMATS, *ELEVATOR))
    text = path.read_text()
    assert re.search(r"\n  CD_q: 0\.1122224882640987  # CDq = ", text)
    path.write_text(re.sub(r"\n  CD_q: .*", "", text))
    no_cdq = fm_roots(str(path))
    assert abs(nearest(phugoid, no_cdq).real - phugoid.real) > 5e-3 * abs(phugoid.real)


def test_avl_form_with_a_longitudinal_section_equals_the_import(tmp_path):
    """The aircraft file that references supra_dermats.st, with the imported file's lift, drag
    and longitudinal sections and no geometry (AVL's Sref, Cref serve the longitudinal section),
    gives the imported file's model and roots (1e-12)."""
    path = imported(tmp_path, DERMATS, *ELEVATOR)
    text = Path(path).read_text()
    sections = re.findall(r"\n((?:lift|drag|longitudinal):.*?)(?=\n\n|\Z)", text, re.S)
    assert len(sections) == 3
    tpl = Path(template(tmp_path, avl.read_st(DERMATS).entry("Alpha").text)).read_text()
    hook = tmp_path / "hook.yaml"
    hook.write_text(
        "name: Supra (AVL form)\nconventions:\n  aileron: stick_left\n  rudder: left_pedal\n"
        + tpl.split("\n", 1)[1]
        + f"aerodynamics:\n  avl: {DERMATS}\n  length_unit: in\n"
        + "  controls:\n    aileron: aileron\n    rudder: rudder\n"
        + "\n".join(sections)
        + "\n"
    )
    a, b = L.load(path), L.load(hook)
    assert b.geometry.c == pytest.approx(7.6 * 0.0254, rel=1e-15)
    assert a.longitudinal == b.longitudinal
    for k, v in a.aero.__dict__.items():
        assert getattr(b.aero, k) == pytest.approx(v, rel=1e-12, abs=1e-15), k
    for z in fm_roots(str(path)):
        assert abs(nearest(z, fm_roots(str(hook))) - z) <= 1e-12 * abs(z)


def test_readable_and_dermats_give_the_same_model_to_the_printed_digits(tmp_path):
    """The two formats of the run through fm import avl --elevator: every coefficient of the
    readable one within the round-off of its six printed decimals of the DERMATS one (5e-7 per
    value, times 180/pi for a control derivative per degree, 0.5e-5 relative on S and b)."""
    a = L.load(imported(tmp_path, ST, *ELEVATOR))
    b = L.load(imported(tmp_path, DERMATS, *ELEVATOR))
    for k, v in b.aero.__dict__.items():
        tol = 5e-7 * 180 / math.pi * 2 if "delta" in k else 2e-6
        assert getattr(a.aero, k) == pytest.approx(v, abs=tol), k
    for k in ("Cm_alpha", "Cm_q", "CL_q", "CD_q", "CD_alpha"):
        assert getattr(a.longitudinal, k) == pytest.approx(getattr(b.longitudinal, k), abs=5e-7)
    assert np.isclose(a.geometry.S, b.geometry.S, rtol=5e-5)
