"""AVL stability-derivative files: the parser, the conversion, the loader's ``avl`` form and
``fm import avl`` (docs/avl.md).

Public data: the AVLWrapper project's 737 runs (tests/data/avl/README.md). AVL prints six decimals
in the readable format, so values compared with a readable file hold to 1e-6 absolute (half a
unit of the last printed digit, 5e-7, plus the rounding of the rotation's inputs).
"""

from __future__ import annotations

import json
import math
import re
import shutil
from pathlib import Path

import numpy as np
import pytest

from flightmech import avl
from flightmech import loader as L
from flightmech.errors import InputError
from tests import docexamples as D
from tests.conftest import AIRCRAFT, ROOT, assert_close_tree, run_fm

DATA = ROOT / "tests" / "data" / "avl"
B737, B737_SB, B737_352 = DATA / "b737.st", DATA / "b737.sb", DATA / "avl352" / "b737.st"
BUNDLED = AIRCRAFT / "avl_lightplane.yaml"
MASS = """mass:
  m: 60000 kg
  Ix: 1.0e6 kg*m^2
  Iy: 3.0e6 kg*m^2
  Iz: 3.8e6 kg*m^2
  Ixz: 0 kg*m^2
"""
CONDITION = """condition:
  altitude: 35000 ft
  mach: 0.7
"""


def hook_yaml(
    st: str,
    *,
    extra: str = "",
    controls: str | None = None,
    lift: str = "",
    signs: str = "  aileron: stick_right\n  rudder: left_pedal\n",
) -> str:
    controls = controls or "    aileron: aileron\n    rudder: d5\n"
    return (
        f"name: b737 (AVL)\nconventions:\n{signs}"
        + MASS
        + f"aerodynamics:\n  avl: {st}\n  length_unit: ft\n  controls:\n{controls}"
        + lift
        + CONDITION
        + extra
    )


def write(tmp_path: Path, text: str, name: str = "plane.yaml", st: Path = B737) -> Path:
    shutil.copy(st, tmp_path / st.name)
    p = tmp_path / name
    p.write_text(text)
    return p


def sb_values(path: Path) -> dict[str, float]:
    """The NAME = value pairs of a body-axis SB file (test-side reader, independent)."""
    return {m[0]: float(m[1]) for m in re.findall(r"(\w+)\s*=\s*(-?\d+\.\d+)", path.read_text())}


# ------------------------------------------------------------------------------------------------
# The parser
# ------------------------------------------------------------------------------------------------


def test_readable_b737_header_and_derivatives():
    st = avl.read_st(B737)
    assert st.format is avl.StFormat.READABLE and st.configuration == "Boeing 737-800"
    assert (st.Sref, st.Cref, st.Bref, st.mach) == (1260.0, 11.0, 113.0, 0.7)
    assert st.alpha == pytest.approx(math.radians(1.9184), rel=1e-15)
    assert (st.CLtot, st.CDtot, st.CL_alpha) == (0.54444, 0.01053, 7.299206)
    assert st.value("CYr") == 1.047402 and st.value("Clb") == -0.276089
    assert [(c.name, c.key) for c in st.controls] == [
        ("slat", "d1"),
        ("flap", "d2"),
        ("aileron", "d3"),
        ("elevator", "d4"),
        ("rudder", "d5"),
    ]
    assert st.control("AILERON").Cl == 0.002762 and st.control("d5").Cn == 0.004367
    assert st.control("elevator").deflection == 0.8968
    assert st.control_moment_axes is avl.ControlAxes.BODY
    e = st.entry("Cld3")  # the location of each value, for messages
    assert (e.line, e.text) == (60, "0.002762")
    cl0 = st.CL0
    assert cl0 == pytest.approx(0.54444 - 7.299206 * math.radians(1.9184), rel=1e-15)


def test_primed_labels_name_the_same_derivatives():
    """Some AVL versions print the stability-axis moments as Cl'b, Cn'r: the same labels."""
    primed = B737.read_text().replace("Clb =", "Cl'b =").replace("Cnr =", "Cn'r =")
    a, b = avl.parse_st(primed, "p.st"), avl.read_st(B737)
    assert a.value("Clb") == b.value("Clb") and a.value("Cnr") == b.value("Cnr")


def test_dermats_b737_header_and_derivatives():
    st = avl.read_st(B737_352)
    assert (st.format, st.version, st.configuration) == (
        avl.StFormat.DERMATS,
        "1.0",
        "Boeing 737-800",
    )
    assert (st.Sref, st.Cref, st.Bref) == (1260.0, 11.0, 113.0)
    assert st.value("CYr") == 1.027902949218746
    assert st.control("aileron").Cl == 2.76513736338999e-03
    assert st.control("rudder").CY == -9.313123042384316e-03
    assert st.control("elevator").deflection == 8.967974687214668e-01
    assert st.control_moment_axes is avl.ControlAxes.STABILITY


def test_both_formats_give_the_same_model():
    """The same numbers in the two formats (files written for the test) give the same model:
    the coefficients exactly, the converted aircraft exactly. A readable file of AVL <= 3.40
    takes its control moments as body axes; stated as AVL 3.52, it reads them as the DERMATS
    file does."""
    a = avl.read_st(DATA / "pair.st", avl_version=(3, 52))
    b = avl.read_st(DATA / "pair_dermats.st")
    ca = avl.stability_coefficients(a, a.control("aileron"), a.control("rudder"))
    cb = avl.stability_coefficients(b, b.control("aileron"), b.control("rudder"))
    assert ca == cb and a.alpha == b.alpha and a.CL0 == b.CL0
    kw = {"aileron": "stick_right", "rudder": "left_pedal"}
    assert avl.model_aero(ca, a.alpha, **kw) == avl.model_aero(cb, b.alpha, **kw)
    assert avl.geometry(a, 0.3048) == avl.geometry(b, 0.3048)


def test_version_decides_the_control_moment_axes_of_a_readable_file():
    old, new = avl.read_st(DATA / "pair.st"), avl.read_st(DATA / "pair.st", avl_version=(3, 52))
    co = avl.stability_coefficients(old, old.control("aileron"), old.control("rudder"))
    cn = avl.stability_coefficients(new, new.control("aileron"), new.control("rudder"))
    c, s = math.cos(old.alpha), math.sin(old.alpha)
    # body -> stability: (Cl, Cn)_s = R^T (Cl, Cn)_b
    assert co["Cl_delta_a"] == pytest.approx(c * cn["Cl_delta_a"] + s * cn["Cn_delta_a"], rel=1e-14)
    assert co["Cn_delta_a"] == pytest.approx(
        -s * cn["Cl_delta_a"] + c * cn["Cn_delta_a"], rel=1e-14
    )
    assert co["CY_delta_r"] == cn["CY_delta_r"] and co["Cl_beta"] == cn["Cl_beta"]


def test_340_control_moments_are_body_axes_b737_pair():
    """AVL 3.40's b737.st prints the same Cld3, Cnd3 (and Cld5, Cnd5) as its body-axis twin
    b737.sb of the same run, while beta and rate derivatives differ by the rotation through
    Alpha: the control moments are body-axis values. Read as such, the model's body-axis control
    moments are the .sb values, and its beta and rate derivatives match the .sb file's to the
    printed digits (an independent check of the rotation)."""
    st, sb = avl.read_st(B737), sb_values(B737_SB)
    for k in ("Cld3", "Cnd3", "Cld5", "Cnd5", "CYd3", "CYd5"):
        assert st.value(k) == sb[k]
    assert st.value("Clb") != sb["Clv"]
    coeffs = avl.stability_coefficients(st, st.control("aileron"), st.control("rudder"))
    body = avl.model_aero(coeffs, st.alpha, aileron="stick_left", rudder="left_pedal")
    deg = 180 / math.pi
    for key, label in (("Cl_delta_a", "Cld3"), ("Cn_delta_a", "Cnd3"), ("Cl_delta_r", "Cld5")):
        assert getattr(body, key) == pytest.approx(sb[label] * deg, rel=1e-12)
    # beta: per rad both; rates: the model's l = b, p l/V = 2 (p b/2V): C(l/V) = C(b/2V) / 2
    for key, label, f in (
        ("CY_beta", "CYv", 1),
        ("Cl_beta", "Clv", 1),
        ("Cn_beta", "Cnv", 1),
        ("Cl_p", "Clp", 2),
        ("Cl_r", "Clr", 2),
        ("Cn_p", "Cnp", 2),
        ("Cn_r", "Cnr", 2),
        ("CY_p", "CYp", 2),
        ("CY_r", "CYr", 2),
    ):
        assert getattr(body, key) * f == pytest.approx(sb[label], abs=2e-6), key


def test_control_derivatives_per_degree_and_signs():
    st = avl.read_st(B737_352)
    c = avl.stability_coefficients(st, st.control("aileron"), None)
    assert c["Cl_delta_a"] == pytest.approx(2.76513736338999e-03 * 180 / math.pi, rel=1e-15)
    assert c["CY_delta_r"] == c["Cl_delta_r"] == c["Cn_delta_r"] == 0.0  # no rudder mapped
    right = avl.model_aero(c, st.alpha, aileron="stick_right", rudder="left_pedal")
    left = avl.model_aero(c, st.alpha, aileron="stick_left", rudder="left_pedal")
    assert right.Cl_delta_a == -left.Cl_delta_a and right.Cl_delta_a < 0  # the notes' sign


# ------------------------------------------------------------------------------------------------
# Bad files: located problems
# ------------------------------------------------------------------------------------------------


def _bad(tmp_path, text: str, name: str = "bad.st") -> str:
    p = tmp_path / name
    p.write_text(text)
    with pytest.raises(InputError) as e:
        avl.read_st(p, name)
    return str(e.value)


def test_bad_files_are_located(tmp_path):
    text = B737.read_text()
    lines = text.splitlines(keepends=True)
    assert _bad(tmp_path, "".join(lines[:50])).startswith(
        "bad.st:50:1: missing values in the Stability-axis derivatives block (expected CYp, Clp, "
    )
    assert "bad.st:1:1: no Stability-axis derivatives block" in _bad(tmp_path, B737_SB.read_text())
    assert "a body-axis SB file?" in _bad(tmp_path, B737_SB.read_text())
    nan = text.replace("Cld1 =   0.000000", "Cld1 =   NaN     ")
    assert _bad(tmp_path, nan) == (
        'bad.st:60:27: Cld1: not a finite number (expected a finite number, got "NaN")'
    )
    stars = text.replace("Clp =  -0.570732", "Clp = **********")
    assert 'bad.st:52:25: Clp: not a number (expected a number, got "**********")' in _bad(
        tmp_path, stars
    )
    nolabel = text.replace("Clb =  -0.276089", "Clb =           ")
    assert _bad(tmp_path, nolabel).startswith(
        'bad.st:44:39: Clb: a label without a value (expected a number after "Clb =", got the '
        "end of the line)"
    )
    v2 = B737_352.read_text().replace("VERSION 1.0", "VERSION 2.0")
    assert _bad(tmp_path, v2) == (
        "bad.st:2:9: VERSION: unsupported DERMATS format version (expected 1.0, got 2.0)"
    )
    short = B737_352.read_text().replace(
        "  1.260000000000000E+03  1.100000000000000E+01  1.130000000000000E+02", "  1.26E+03"
    )
    assert "bad.st:8:25: Cref: a label without a value" in _bad(tmp_path, short)
    assert "bad.st:1:1: no Stability-axis derivatives block" in _bad(tmp_path, "")


@pytest.mark.parametrize(
    "edit, expected",
    [
        (lambda t: "".join(t.splitlines(keepends=True)[:50]), "b737.st:50:1: missing values"),
        (lambda t: t.replace("Cnd3 =   0.000178", "Cnd3 =   nan     "), "b737.st:62:67: Cnd3:"),
        (lambda t: t.replace("Cnr =  -0.491477", "Cnr =           "), "b737.st:54:59: Cnr:"),
    ],
)
def test_bad_st_through_the_aircraft_file_exit_2(tmp_path, edit, expected):
    st = tmp_path / "b737.st"
    p = write(tmp_path, hook_yaml("b737.st"))
    st.write_text(edit(B737.read_text()))
    r = run_fm("modes", p)
    assert r.code == 2 and expected in r.err and "Traceback" not in r.err
    r = run_fm("import", "avl", st, "--length-unit", "ft")
    assert r.code == 2 and expected.split(":", 1)[1] in r.err


def test_bad_hook_fields_are_located(tmp_path):
    text = hook_yaml("b737.st", controls="    aileron: ailron\n    rudder: d5\n")
    text = text.replace("  length_unit: ft\n", "")
    text = text.replace("  rudder: left_pedal\n", "") + "geometry:\n  S: 1 m^2\n"
    r = run_fm("check", write(tmp_path, text))
    assert r.code == 2
    err = r.err
    assert "plane.yaml:10:1: aerodynamics.length_unit: missing (expected a text" in err
    assert "plane.yaml:13:14: aerodynamics.controls.aileron: no such control in" in err
    assert (
        "b737.st (expected an AVL control name or dN, one of slat (d1), flap (d2), aileron (d3), "
        'elevator (d4), rudder (d5), or none, got "ailron")'
    ) in err
    assert "plane.yaml:14:13: aerodynamics.controls.rudder: sign not stated" in err
    assert "geometry" not in err  # compared with AVL's once the length unit is known
    r = run_fm("check", write(tmp_path, hook_yaml("missing.st")))
    assert r.code == 2 and "missing.st: no such file (expected an existing AVL ST file)" in r.err


# ------------------------------------------------------------------------------------------------
# The loader's form: aerodynamics: {avl: FILE, ...}
# ------------------------------------------------------------------------------------------------


def test_hook_model_geometry_provenance_and_files(tmp_path):
    ac = L.load(write(tmp_path, hook_yaml("b737.st")))
    st = avl.read_st(B737)
    area = ac.geometry.S
    assert area == pytest.approx(1260 * 0.3048**2, rel=1e-15)
    assert ac.geometry.l == ac.geometry.b == pytest.approx(113 * 0.3048, rel=1e-15)
    coeffs = avl.stability_coefficients(st, st.control("aileron"), st.control("rudder"))
    assert ac.aero == avl.model_aero(coeffs, st.alpha, aileron="stick_right", rudder="left_pedal")
    assert ac.aero.CY_r != 0  # carried into the model
    c = ac.conventions
    assert (c.rate_normalisation, c.angle_basis, c.aero_axes) == ("b/2V", "per_rad", "stability")
    assert ac.files[1] == str((tmp_path / "b737.st").resolve())
    rows = {p.path: p for p in ac.provenance}
    assert rows["aerodynamics.Cl_delta_a"].text == "Cld3 = 0.002762"
    assert "AVL <= 3.40" in rows["aerodynamics.Cl_delta_a"].note
    assert rows["geometry.S"].text == "Sref = 1260.0 ft^2"


def test_unmapped_rudder_gives_zero_derivatives_and_a_note(tmp_path):
    text = hook_yaml("b737.st", controls="    aileron: d3\n", signs="  aileron: stick_right\n")
    ac = L.load(write(tmp_path, text))
    assert ac.aero.CY_delta_r == ac.aero.Cl_delta_r == ac.aero.Cn_delta_r == 0.0
    rows = {p.path: p for p in ac.provenance}
    assert rows["aerodynamics.Cn_delta_r"].text == "not mapped"


def test_beta_and_alpha_warnings(tmp_path):
    shutil.copy(B737, tmp_path / "b737.st")
    (tmp_path / "b737.st").write_text(
        B737.read_text().replace("Beta  =   0.00000", "Beta  =   2.00000")
    )
    lift = "lift:\n  CL0: 0.3\n  CL_alpha: 7.3\n"
    p = tmp_path / "plane.yaml"
    p.write_text(hook_yaml("b737.st", lift=lift))
    ac = L.load(p)
    texts = [str(w) for w in ac.warnings]
    assert any("b737.st:17:13: warning: Beta: sideslip in the run case" in t for t in texts)
    alpha = [t for t in texts if "aerodynamics.avl" in t]
    assert len(alpha) == 1 and "AVL's Alpha = 1.91840 deg (" in alpha[0]
    assert "b737.st:16:13)" in alpha[0]
    assert "trimmed alpha_e" in alpha[0]
    p.write_text(hook_yaml("b737.st", extra="  alpha: 1.95 deg\n"))  # within 0.1 deg
    assert not [w for w in L.load(p).warnings if w.path == "aerodynamics.avl"]


# ------------------------------------------------------------------------------------------------
# fm import avl
# ------------------------------------------------------------------------------------------------

IMPORT = ("--length-unit", "ft", "--aileron", "aileron", "--aileron-positive", "stick_right")
IMPORT += ("--rudder", "d5", "--rudder-positive", "left_pedal")


def _import(tmp_path, st=B737, template=True) -> Path:
    tpl = tmp_path / "template.yaml"
    tpl.write_text("name: b737 (AVL)\n" + MASS + CONDITION)
    out = tmp_path / "imported.yaml"
    args = ["import", "avl", st, *IMPORT, "-o", out]
    r = run_fm(*args, *(["--template", tpl] if template else []))
    assert r.code == 0, r.err
    return out


def test_import_writes_the_explicit_file(tmp_path):
    text = _import(tmp_path).read_text()
    assert "  CY_p: 0.079192  # CYp = 0.079192" in text and "  CY_r: 1.047402" in text
    assert "  axes_alpha: 1.91840 deg" in text and "  S: 1260.0 ft^2" in text
    assert "rotated from body to stability axes (AVL <= 3.40)" in text
    assert "  m: 60000 kg" in text and "# mass:" not in text
    placeholders = _import(tmp_path, template=False).read_text()
    assert "# mass:" in placeholders and "# condition:" in placeholders
    lift = re.search(r"CL0: (\S+)", text).group(1)
    assert float(lift) == pytest.approx(0.54444 - 7.299206 * math.radians(1.9184), rel=1e-15)


def test_import_option_errors_exit_2(tmp_path):
    r = run_fm("import", "avl", B737, "--length-unit", "kg", "--aileron", "ail")
    assert r.code == 2 and "--length-unit: not a length unit" in r.err
    assert (
        "--aileron: no such control in" in r.err and "--aileron-positive: sign not stated" in r.err
    )
    r = run_fm("import", "avl", B737)
    assert r.code == 2 and "--length-unit" in r.err


def test_import_round_trip_coefficients(tmp_path):
    """The imported explicit file loads to the hook's model: geometry, lift, every coefficient
    to 1e-12, CY_p and CY_r included."""
    imported = _import(tmp_path)
    hook = L.load(write(tmp_path, hook_yaml("b737.st", lift=_lift_of(imported))))
    explicit = L.load(imported)
    area = explicit.geometry.S
    assert area == pytest.approx(hook.geometry.S, rel=1e-15)
    assert explicit.geometry.l == pytest.approx(hook.geometry.l, rel=1e-15)
    assert explicit.lift == hook.lift
    for k, v in hook.aero.__dict__.items():
        assert getattr(explicit.aero, k) == pytest.approx(v, rel=1e-12, abs=1e-15), k


def _lift_of(imported: Path) -> str:
    m = re.search(r"\nlift:.*?\n(  CL0: \S+).*?\n(  CL_alpha: \S+)", imported.read_text(), re.S)
    return f"lift:\n{m.group(1)}\n{m.group(2)}\n"


def test_import_round_trip_modes(tmp_path):
    """fm modes on the imported file = fm modes on the referencing file: the printed table and
    the JSON to 1e-12."""
    imported = _import(tmp_path)
    hook = write(tmp_path, hook_yaml("b737.st", lift=_lift_of(imported)))
    a, b = run_fm("modes", imported), run_fm("modes", hook)
    assert a.code == b.code == 0, a.err + b.err
    assert _tables(a.out) == _tables(b.out)
    ja = json.loads(run_fm("modes", imported, "-f", "json").out)
    jb = json.loads(run_fm("modes", hook, "-f", "json").out)
    assert ja["header"].pop("file") != jb["header"].pop("file")
    assert_close_tree(ja, jb, rel=1e-12, abs_=1e-15)


def _tables(text: str) -> list[str]:
    return [ln for ln in text.splitlines() if not ln.strip().startswith(("file", "fm modes"))]


# ------------------------------------------------------------------------------------------------
# The bundled example
# ------------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "args",
    [
        ("check", "--detail"),
        ("derivatives",),
        ("modes",),
        ("turn", "--bank", "30"),
        ("tf",),
        ("response", "--input", "aileron", "--duration", "10s"),  # |phi| < 60 deg: no warning
        ("sweep", "--load-factor", "1:2:3"),
    ],
)
def test_bundled_example_runs_through_every_command(args, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # the bare name resolves to the bundled file and its .st
    r = run_fm(args[0], "avl_lightplane.yaml", *args[1:])
    assert r.code == 0, r.err
    assert r.err == "" and "Light aircraft (AVL example)" in r.out


def test_bundled_example_listed_and_trimmed_at_avl_alpha():
    r = run_fm("aircraft", "--format", "csv")
    assert r.code == 0 and "avl_lightplane.yaml" in r.out
    ac = L.load(BUNDLED)
    assert ac.warnings == ()
    from flightmech.condition import resolve_condition

    assert math.degrees(resolve_condition(ac).alpha) == pytest.approx(2.0, abs=1e-3)
    assert np.isclose(ac.aero.Cl_delta_a, -0.003997 * 180 / math.pi, rtol=2e-3)  # stick_right


# ------------------------------------------------------------------------------------------------
# docs/avl.md: every example is run
# ------------------------------------------------------------------------------------------------

DOC = ROOT / "docs" / "avl.md"
EXAMPLES = D.examples("docs/avl.md")


def test_the_page_has_examples():
    kinds = [e.kind for e in EXAMPLES]
    assert kinds.count("console") == 2 and kinds.count("doctest") == 1


@pytest.mark.parametrize("example", EXAMPLES, ids=str)
def test_doc_example(example, tmp_path):
    D.verify(example, tmp_path)


def test_doc_error_examples_are_the_real_messages(tmp_path):
    """The located messages shown in docs/avl.md are those of the files they describe."""
    doc = DOC.read_text(encoding="utf-8")
    text = B737.read_text()
    nan = _bad(tmp_path, text.replace("Cld1 =   0.000000", "Cld1 =   NaN     "), "plane.st")
    assert nan in doc
    blank = _bad(tmp_path, text.replace("Clb =  -0.276089", "Clb =           "), "plane.st")
    assert blank in doc
    light = (ROOT / "aircraft" / "avl" / "lightplane.st").read_text()
    negative = _bad(tmp_path, light.replace("Sref =  174.00", "Sref = -174.00"), "plane.st")
    assert negative in doc
    pair = (DATA / "pair.st").read_text()
    head = pair.replace("elevator     d3     rudder       d4 ", "elevator     d3 ")
    assert _bad(tmp_path, head, "plane.st") in doc


def test_hook_conventions_version_and_unit_checks(tmp_path):
    bad = hook_yaml("b737.st").replace("  length_unit: ft", "  length_unit: kg")
    bad = bad.replace("conventions:\n", "conventions:\n  rate_normalisation: l/V\n")
    r = run_fm("check", write(tmp_path, bad))
    assert r.code == 2
    assert "aerodynamics.length_unit: not a length unit" in r.err
    assert "conventions.rate_normalisation: does not apply to AVL data (expected b/2V" in r.err
    r = run_fm("check", write(tmp_path, hook_yaml("b737.st", lift='  avl_version: "3.x"\n')))
    assert r.code == 2 and "aerodynamics.avl_version: not an AVL version" in r.err
    old = L.load(write(tmp_path, hook_yaml("b737.st")))
    new = L.load(write(tmp_path, hook_yaml("b737.st", lift='  avl_version: "3.52"\n')))
    assert old.aero.Cl_beta == new.aero.Cl_beta and old.aero.Cl_delta_a != new.aero.Cl_delta_a
    # stated as 3.52, the printed values are stability axes: body = R (Cl, Cn)_s
    st = avl.read_st(B737)
    c, s = math.cos(st.alpha), math.sin(st.alpha)
    k = -180 / math.pi  # per deg -> per rad; stick_right -> the notes' sign
    expected = k * (c * st.value("Cld3") - s * st.value("Cnd3"))
    assert new.aero.Cl_delta_a == pytest.approx(expected, rel=1e-12)


def test_import_notes_template_and_inputs_never_overwritten(tmp_path):
    st = tmp_path / "b737.st"
    shutil.copy(B737, st)
    r = run_fm("import", "avl", st, "--length-unit", "ft", "--aileron", "d3")
    assert r.code == 2 and "--aileron-positive: sign not stated" in r.err
    r = run_fm("import", "avl", st, "--length-unit", "ft")
    assert r.code == 0
    assert "note: no aileron mapped: its control derivatives are zero" in r.err
    assert "note: no rudder mapped" in r.err and "body-axis control moment derivatives" in r.err
    assert "  Cl_delta_r: 0.0  # no rudder mapped: zero" in r.out
    r = run_fm("import", "avl", st, "--length-unit", "ft", "-o", st)
    assert r.code == 2 and st.read_text() == B737.read_text()
    tpl = tmp_path / "t.yaml"
    tpl.write_text("name: mine\n" + MASS + "limits:\n  delta_a: 20 deg\n" + CONDITION)
    r = run_fm("import", "avl", B737_352, "--length-unit", "ft", "--template", tpl, "-o", tpl)
    assert r.code == 2 and tpl.read_text().startswith("name: mine")
    r = run_fm("import", "avl", B737_352, "--length-unit", "ft", "--template", tpl)
    assert r.code == 0 and "limits:\n  delta_a: 20 deg" in r.out and "name: mine" in r.out
    assert "DERMATS format 1.0, AVL 3.52" in r.out and "rotated" not in r.out
