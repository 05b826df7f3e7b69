"""AVL stability files: what is refused and how it is located, in both formats, through the
parser, the aircraft file's ``aerodynamics: {avl: ...}`` form and ``fm import avl``.

The rules (docs/avl.md): every AVL value gets the checks of its YAML twin, located in the ST
file; nothing is given twice (run case, label, control); a number beyond a float is not finite;
every text of the ST file and its name is written so that the imported YAML reads back; a
byte-order mark or blank lines before the first line change nothing; a control's sign goes with
its control, an AVL control maps to one role, ``none`` maps nothing; AVL's reference values
serve a longitudinal section and a ``geometry`` given with them must agree.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
import yaml

from flightmech import avl
from flightmech import loader as L
from flightmech.errors import InputError
from tests.conftest import AIRCRAFT, ROOT, run_fm

DATA = ROOT / "tests" / "data" / "avl"
PAIR, PAIR_DERMATS, B737 = DATA / "pair.st", DATA / "pair_dermats.st", DATA / "b737.st"
BUNDLED, LIGHTPLANE = AIRCRAFT / "avl_lightplane.yaml", AIRCRAFT / "avl" / "lightplane.st"
IMPORT = ("--length-unit", "ft")


def located(text: str, needle: str, offset: int = 0) -> tuple[int, int]:
    """1-based line and column of ``needle`` (+ offset characters) in ``text`` (test-side)."""
    before = text[: text.index(needle) + offset]
    return before.count("\n") + 1, len(before) - before.rfind("\n")


def bad(tmp_path: Path, text: str, name: str = "bad.st") -> str:
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    with pytest.raises(InputError) as e:
        avl.read_st(p, name)
    return str(e.value)


def plane(tmp_path: Path, st_text: str, extra: str = "", aero: str = "") -> Path:
    """The bundled avl_lightplane.yaml in tmp_path, its ST file replaced by ``st_text``."""
    (tmp_path / "avl").mkdir(exist_ok=True)
    (tmp_path / "avl" / "lightplane.st").write_text(st_text, encoding="utf-8")
    line = "    rudder: d4                 # ... or by its number dN\n"
    text = BUNDLED.read_text().replace(line, line + aero)
    p = tmp_path / "plane.yaml"
    p.write_text(text + extra)
    return p


# ------------------------------------------------------------------------------------------------
# 3.1 Every AVL value gets its YAML twin's checks, located in the ST file
# ------------------------------------------------------------------------------------------------

REFERENCE_EDITS = [
    (PAIR, "Sref =  174.00", "Sref = -174.00", "Sref", "-174.00"),
    (PAIR, "Sref =  174.00", "Sref =    0.00", "Sref", "0.00"),
    (PAIR, "Bref =  35.800", "Bref =   0.000", "Bref", "0.000"),
    (PAIR, "Cref =  4.9000", "Cref = -4.9000", "Cref", "-4.9000"),
    (PAIR_DERMATS, "  1.740000000000000E+02  4.9", " -1.740000000000000E+02  4.9", "Sref", None),
    (PAIR_DERMATS, "E+02  4.900000000000000E+00", "E+02  0.000000000000000E+00", "Cref", None),
]


@pytest.mark.parametrize("path, old, new, label, shown", REFERENCE_EDITS)
def test_reference_values_must_be_positive(tmp_path, path, old, new, label, shown):
    """Sref, Cref, Bref > 0 (geometry.S, c, b in YAML): an error at the value, through the
    parser, fm check of a file that references it and fm import avl (nothing written)."""
    text = path.read_text().replace(old, new)
    assert text != path.read_text()
    value = new.split("=")[-1].strip() if shown else new.split()[{"Sref": 0, "Cref": 1}[label]]
    line, col = located(text, new, len(new) - len(new.lstrip()) if not shown else new.index(value))
    if not shown:
        col = text.splitlines()[line - 1].index(value) + 1
    expected = f"bad.st:{line}:{col}: {label}: must be positive (expected a value > 0, got {value})"
    assert expected in bad(tmp_path, text)
    r = run_fm("check", plane(tmp_path, text))
    assert r.code == 2 and f"lightplane.st:{line}:{col}: {label}: must be positive" in r.err
    st = tmp_path / "bad.st"
    r = run_fm("import", "avl", st, *IMPORT)
    assert r.code == 2 and r.out == "" and f"{label}: must be positive" in r.err


@pytest.mark.parametrize(
    "old, new, label, coefficient",
    [
        ("Clp =  -0.484000", "Clp =   0.484000", "Clp", "Cl_p"),
        ("CYb =  -0.393000", "CYb =   0.393000", "CYb", "CY_beta"),
        ("Cnb =   0.058700", "Cnb =  -0.058700", "Cnb", "Cn_beta"),
    ],
)
def test_sign_checks_are_warnings_located_in_the_st_file(tmp_path, old, new, label, coefficient):
    """The sign checks of the YAML coefficients, on the model as for YAML, warn at the AVL
    value (fm check and fm import avl alike); the file is still read (exit 0)."""
    text = LIGHTPLANE.read_text().replace(old, new)
    line, col = located(text, new, new.index(new.split("=")[-1].strip()))
    r = run_fm("check", plane(tmp_path, text))
    assert r.code == 0, r.err
    where = f"lightplane.st:{line}:{col}: warning: {label}: implausible sign:"
    assert where in r.err and f"(expected {coefficient} " in r.err
    r = run_fm("import", "avl", tmp_path / "avl" / "lightplane.st", *IMPORT)
    assert r.code == 0 and where in r.err
    r = run_fm("check", BUNDLED)
    assert "implausible" not in r.err


def test_cdo_stated_checked_and_from_cdvis(tmp_path):
    """CDo: stated (>= 0, finite, as drag.CD0), else the file's CDvis, located when negative;
    CY_beta = CYb - CDo in AVL's stability axes (then rotated to the model as any coefficient)."""
    text = LIGHTPLANE.read_text()
    ac = L.load(plane(tmp_path, text, aero="  CDo: 0.02\n"))
    st = avl.read_st(LIGHTPLANE)
    coeffs = avl.stability_coefficients(st, st.control("aileron"), st.control("d4"), 0.02)
    assert coeffs["CY_beta"] == st.value("CYb") - 0.02
    expected = avl.model_aero(coeffs, st.alpha, aileron="stick_right", rudder="left_pedal")
    assert ac.aero == expected
    rows = {p.path: p for p in ac.provenance}
    assert rows["aerodynamics.CDo"].value == 0.02 and "as stated" in rows["aerodynamics.CDo"].text
    assert "CY_beta = CYb - CDo" in rows["aerodynamics.CY_beta"].note
    for value, message in (("-0.01", "must not be negative"), ("1e400", "not a finite number")):
        p = plane(tmp_path, text, aero=f"  CDo: {value}\n")
        line, col = located(p.read_text(), f"CDo: {value}", 5)
        r = run_fm("check", p)
        assert r.code == 2 and f"plane.yaml:{line}:{col}: aerodynamics.CDo: {message}" in r.err
    cdvis = text.replace("CDvis =   0.00000", "CDvis =   0.01200")
    ac = L.load(plane(tmp_path, cdvis))
    coeffs = avl.stability_coefficients(st, st.control("aileron"), st.control("d4"), 0.012)
    assert ac.aero.CY_beta == pytest.approx(
        avl.model_aero(coeffs, st.alpha, aileron="stick_right", rudder="left_pedal").CY_beta,
        rel=1e-15,
    )
    negative = text.replace("CDvis =   0.00000", "CDvis =  -0.01200")
    line, col = located(negative, "-0.01200")
    r = run_fm("check", plane(tmp_path, negative))
    assert r.code == 2 and f"lightplane.st:{line}:{col}: CDvis: must not be negative" in r.err
    assert run_fm("check", plane(tmp_path, negative, aero="  CDo: 0\n")).code == 0  # not used
    for value, message in (("-1", "must not be negative"), ("1e400", "not a finite number")):
        r = run_fm("import", "avl", LIGHTPLANE, *IMPORT, "--cdo", value)
        assert r.code == 2 and f"--cdo: {message}" in r.err


# ------------------------------------------------------------------------------------------------
# 3.2 Nothing given twice
# ------------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "first, second", [(PAIR, PAIR), (PAIR_DERMATS, PAIR_DERMATS), (PAIR, PAIR_DERMATS)]
)
def test_two_run_cases_in_one_file_are_refused(tmp_path, first, second):
    text = first.read_text() + second.read_text()
    marker = "Vortex Lattice Output"
    l1, _ = located(text, marker)
    l2, c2 = located(text[text.index(marker) + 1 :], marker)
    l2 += l1 - 1
    got = bad(tmp_path, text)
    assert got == (
        f"bad.st:{l2}:{c2}: a second run case (expected one run case per ST file, as AVL's ST "
        f'command writes it, got "{marker}" at line {l1} and again at line {l2}: split the file)'
    )
    r = run_fm("import", "avl", tmp_path / "bad.st", *IMPORT)
    assert r.code == 2 and "a second run case" in r.err


def test_a_label_given_twice_is_refused_with_both_places(tmp_path):
    text = PAIR.read_text()
    row = " x' mom.  Cl'|    Cla =   0.000000    Clb =  -0.092300\n"
    twice = text.replace(row, row + " x' mom.  Cl'|    Cl'a =   0.000000    Cl'b =  -0.100000\n")
    l1, c1 = located(twice, "-0.092300")
    l2, c2 = located(twice, "-0.100000")
    got = bad(tmp_path, twice)
    assert (
        f"bad.st:{l2}:{c2}: Clb: given twice (expected one value of Clb, got one at line "
        f"{l1}:{c1} and another at line {l2}:{c2})"
    ) in got
    assert f"bad.st:{l2}:" in got and "Cla: given twice" in got
    rows = PAIR_DERMATS.read_text()
    dermats_row = " -0.000000000000000E+00 -3.930000000000000E-01  | y force CY   : CYa, CYb\n"
    got = bad(tmp_path, rows.replace(dermats_row, dermats_row * 2))
    assert "CYb: given twice (expected one value of CYb" in got


def test_two_controls_of_one_name_are_refused(tmp_path):
    """AVL merges the controls of one name into one variable: a file with two is edited, and
    --aileron aileron must not pick the first (Cl_delta_a = 0) silently."""
    text = PAIR.read_text().replace("elevator     d3", "aileron      d3")
    l1, c1 = located(text, "aileron      d2")
    l2, c2 = located(text, "aileron      d3")
    got = bad(tmp_path, text)
    assert (
        f"bad.st:{l2}:{c2}: aileron: a second control named aileron (expected one control of "
        "each name and index, as AVL merges the controls of one name into one variable, got d2 "
        f"at line {l1}:{c1} and d3 at line {l2}:{c2})"
    ) in got
    r = run_fm("import", "avl", tmp_path / "bad.st", *IMPORT, "--aileron", "aileron",
               "--aileron-positive", "stick_right")  # fmt: skip
    assert r.code == 2 and "a second control named aileron" in r.err
    dermats = PAIR_DERMATS.read_text().replace("\nelevator        \n", "\naileron         \n")
    assert "a second control named aileron" in bad(tmp_path, dermats)


# ------------------------------------------------------------------------------------------------
# 3.3 Numbers beyond a float
# ------------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "path, old, new",
    [
        (PAIR, "Clb =  -0.092300", "Clb =  1e400    "),
        (PAIR, "Cld2 =   0.003997", "Cld2 =  -1.0D+999"),
        (PAIR_DERMATS, "-9.230000000000000E-02", "1.7E+400"),
        (PAIR_DERMATS, "3.997000000000000E-03", "-1.7E+400"),
    ],
)
def test_numbers_beyond_a_float_are_not_finite(tmp_path, path, old, new):
    text = path.read_text().replace(old, new)
    number = new.split("=")[-1].strip()
    line, col = located(text, new, new.index(number))
    label = old.split()[0] if "=" in old else {"-9.23": "Clb", "3.997": "Cld2"}[old[:5].rstrip("0")]
    assert bad(tmp_path, text) == (
        f"bad.st:{line}:{col}: {label}: not a finite number (expected a finite number, got "
        f'"{number}", beyond the range of a float)'
    )
    r = run_fm("import", "avl", tmp_path / "bad.st", *IMPORT)
    assert r.code == 2 and r.out == "" and "inf" not in r.err.replace("finite", "")


# ------------------------------------------------------------------------------------------------
# 3.4 Texts of the ST file and its name in the imported YAML
# ------------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "name",
    [
        "two\nlines.st",
        'quote " and # hash.st',
        "tab\tand\\backslash.st",
        "del\x7f é ✓.st",
        ": key.st",
    ],
)
def test_imported_yaml_reads_back_whatever_the_names(tmp_path, name):
    """A file name with a newline (or a tab, quote, hash, backslash, DEL, non-ASCII) and a
    configuration name with a quote and a backslash: the YAML reads back (yaml.safe_load and
    fm's loader), its name and source are the texts, and every comment stays on its line."""
    text = PAIR.read_text().replace("Pair test aircraft", 'Pair "test" a\\b')
    st = tmp_path / name
    st.write_text(text)
    tpl = tmp_path / "template.yaml"
    tpl.write_text(
        "mass:\n  m: 1200 kg\n  Ix: 1300 kg*m^2\n  Iy: 1800 kg*m^2\n  Iz: 2700 kg*m^2\n"
        "condition:\n  altitude: 1500 m\n  speed: 67 m/s\n"
    )
    out = tmp_path / "imported.yaml"
    r = run_fm("import", "avl", st, *IMPORT, "--aileron", "aileron", "--aileron-positive",
               "stick_right", "--elevator", "d3", "--elevator-positive", "trailing_edge_down",
               "--template", tpl, "-o", out)  # fmt: skip
    assert r.code == 0, r.err
    written = out.read_text()
    data = yaml.safe_load(written)
    assert data["name"] == 'Pair "test" a\\b (AVL)'
    assert data["source"].startswith(f"AVL ST file {Path(name).name}, run case at Alpha")
    assert set(data) >= {"conventions", "geometry", "aerodynamics", "lift", "drag", "longitudinal"}
    for line in written.splitlines():
        assert line.isprintable()
    ac, parsed = L.load(out), avl.read_st(st)
    coeffs = avl.stability_coefficients(parsed, parsed.control("aileron"), None)
    expected = avl.model_aero(coeffs, parsed.alpha, aileron="stick_right", rudder="left_pedal")
    assert ac.name == data["name"]
    for k, v in expected.__dict__.items():
        assert getattr(ac.aero, k) == pytest.approx(v, rel=1e-12, abs=1e-15), k


# ------------------------------------------------------------------------------------------------
# 3.5 The first line: a byte-order mark, blank lines; columns of the control rows
# ------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("path", [PAIR, PAIR_DERMATS])
@pytest.mark.parametrize("prefix", ["\ufeff", "\n\n", "\ufeff \n\t\n"])
def test_byte_order_mark_and_blank_lines_before_the_first_line(tmp_path, path, prefix):
    text = path.read_text()
    p = tmp_path / "x.st"
    p.write_text(prefix + text, encoding="utf-8")
    a, b = avl.read_st(p), avl.read_st(path)
    assert a.format is b.format and a.configuration == b.configuration
    shift = prefix.count("\n")
    assert [(e.label, e.value, e.line - shift) for e in a.entries] == [
        (e.label, e.value, e.line) for e in b.entries
    ]
    assert a.controls == b.controls


def test_blank_line_between_dermats_and_its_version(tmp_path):
    text = PAIR_DERMATS.read_text().replace("DERMATS\nVERSION 1.0", "DERMATS\n\nVERSION 2.0")
    assert bad(tmp_path, text) == (
        "bad.st:3:9: VERSION: unsupported DERMATS format version (expected 1.0, got 2.0)"
    )


def test_control_rows_with_too_few_or_too_many_columns_are_located(tmp_path):
    """DERMATS: a control count above the values of a CLd* row is located at the CLd* label,
    a value beyond the count at that value (never column 0); readable: a column no control
    names at its first value, a control without its column at its name."""
    text = PAIR_DERMATS.read_text()
    five = text.replace("   4  | # control vars\n", "   5  | # control vars\nspoiler\n", 1)
    got = bad(tmp_path, five)
    line, col = located(five, "CLd*")
    assert f"bad.st:{line}:{col}: CLd5: a label without a value (expected 5 values before " in got
    extra = " 3.264000000000000E-03  | y force CY"
    more = text.replace(extra, " 3.264000000000000E-03  1.0E+00  | y force CY")
    line, col = located(more, "1.0E+00  | y force CY")
    got = bad(tmp_path, more)
    assert f"bad.st:{line}:{col}: a value without a label (expected 4 values for CYd1" in got
    fewer = PAIR.read_text().replace("elevator     d3     rudder       d4 ", "elevator     d3 ")
    line, col = located(fewer, "CLd4 =   0.000000", 9)
    assert bad(tmp_path, fewer) == (
        f"bad.st:{line}:{col}: CLd4: a control column without a control (expected a column of "
        "the controls the file names, d1, d2, d3, got d4)"
    )
    head = PAIR.read_text().replace("rudder       d4 ", "rudder       d4     spoiler      d5")
    line, col = located(head, "spoiler      d5")
    got = bad(tmp_path, head)
    assert f"bad.st:{line}:{col}: spoiler: missing control derivatives of spoiler (d5)" in got


# ------------------------------------------------------------------------------------------------
# 3.6 Controls and their signs
# ------------------------------------------------------------------------------------------------


def test_import_controls_none_and_signs():
    ok = run_fm("import", "avl", LIGHTPLANE, *IMPORT, "--aileron", "none", "--rudder", "d4",
                "--rudder-positive", "left_pedal")  # fmt: skip
    assert ok.code == 0, ok.err
    assert "  Cl_delta_a: 0.0  # no aileron mapped: zero" in ok.out
    assert "note: no aileron mapped" in ok.err
    r = run_fm(
        "import", "avl", LIGHTPLANE, *IMPORT,
        "--aileron", "none", "--aileron-positive", "stick_right",
        "--rudder", "d4", "--rudder-positive", "right",
        "--elevator-positive", "trailing_edge_up",
    )  # fmt: skip
    assert r.code == 2
    assert (
        "--aileron-positive: sign of no control (expected it with --aileron NAME, an AVL "
        "control: it states what a positive deflection of that control does, got --aileron none)"
    ) in r.err
    assert (
        '--rudder-positive: not a valid choice (expected left_pedal or right_pedal, got "right", '
        'did you mean "right_pedal"?)'
    ) in r.err
    assert "--elevator-positive: sign of no control" in r.err and "got no --elevator" in r.err
    r = run_fm("import", "avl", LIGHTPLANE, *IMPORT, "--aileron", "aileron", "--aileron-positive",
               "stick_right", "--rudder", "d2", "--rudder-positive", "left_pedal",
               "--elevator", "aileron", "--elevator-positive", "trailing_edge_down")  # fmt: skip
    assert r.code == 2
    assert (
        "--rudder: the AVL control of --aileron too (expected another control than aileron "
        in r.err
    )
    assert "--elevator: the AVL control of --aileron too" in r.err


def test_hook_controls_none_and_signs(tmp_path):
    text = LIGHTPLANE.read_text()
    p = plane(tmp_path, text)
    p.write_text(p.read_text().replace("    aileron: aileron ", "    aileron: none "))
    line, col = located(p.read_text(), "stick_right")
    r = run_fm("check", p)
    assert r.code == 2
    assert (
        f"plane.yaml:{line}:{col}: conventions.aileron: sign of no control (expected it " in r.err
    )
    p.write_text(p.read_text().replace("  aileron: stick_right ", "  # no aileron sign "))
    ac = L.load(p)
    assert ac.aero.Cl_delta_a == ac.aero.Cn_delta_a == ac.aero.CY_delta_a == 0.0
    p.write_text(BUNDLED.read_text().replace("    rudder: d4 ", "    rudder: d2 "))
    r = run_fm("check", p)
    assert r.code == 2 and "aerodynamics.controls.rudder: the AVL control of " in r.err


def test_check_names_avl_alpha():
    for args in ((), ("--detail",)):
        r = run_fm("check", BUNDLED, *args)
        assert r.code == 0
        rows = [ln for ln in r.out.splitlines() if "aerodynamics.axes_alpha" in ln]
        # a table too wide for the terminal is split into parts that repeat the key column
        assert any("AVL's Alpha" in row for row in rows), rows
        assert not any("data's condition" in row for row in rows), rows


# ------------------------------------------------------------------------------------------------
# 2.5 A longitudinal section with the AVL form; a geometry given with it
# ------------------------------------------------------------------------------------------------

LONGITUDINAL = """lift:
  CL0: 0.3
  CL_alpha: 7.3
drag:
  CD0: 0.02
longitudinal:
  Cm_alpha: -1.6
  Cm_q: -25
  Cm_delta_e: -1.9
"""


def hook(tmp_path: Path, extra: str) -> Path:
    shutil.copy(B737, tmp_path / "b737.st")
    p = tmp_path / "b737.yaml"
    p.write_text(
        "name: b737\nconventions:\n  aileron: stick_right\n  rudder: left_pedal\n"
        "mass:\n  m: 60000 kg\n  Ix: 1.0e6 kg*m^2\n  Iy: 3.0e6 kg*m^2\n  Iz: 3.8e6 kg*m^2\n"
        "aerodynamics:\n  avl: b737.st\n  length_unit: ft\n  controls:\n    aileron: d3\n"
        "    rudder: d5\n"
        + LONGITUDINAL
        + "condition:\n  altitude: 35000 ft\n  mach: 0.7\n"
        + extra
    )
    return p


def test_avl_form_with_a_longitudinal_section_needs_no_geometry(tmp_path):
    ac = L.load(hook(tmp_path, ""))
    assert ac.geometry.c == pytest.approx(11 * 0.3048, rel=1e-15)
    assert ac.longitudinal.c == ac.geometry.c and ac.longitudinal.Cm_q == -25
    r = run_fm("modes", hook(tmp_path, ""), "--axis", "longitudinal")
    assert r.code == 0, r.err


@pytest.mark.parametrize(
    "geometry",
    [
        "geometry:\n  S: 1260 ft^2\n  b: 113 ft\n  c: 11 ft\n",
        "geometry:\n  S: 117.06 m^2\n  c: 3.3528 m\n  l: 34.4424 m\n",
        "geometry:\n  S: 117.1 m^2\n",  # 117.0577 m^2 to the written digit
    ],
)
def test_a_geometry_that_agrees_is_accepted(tmp_path, geometry):
    a, b = L.load(hook(tmp_path, "")), L.load(hook(tmp_path, geometry))
    assert a.geometry == b.geometry and a.aero == b.aero


@pytest.mark.parametrize(
    "geometry, key, label, expected",
    [
        ("geometry:\n  S: 120 m^2\n", "S", "Sref", "Sref = 1260.0 ft^2 (%s) (expected 117.058 m^2"),
        ("geometry:\n  c: 11.5 ft\n", "c", "Cref", "Cref = 11.000 ft (%s) (expected 3.3528 m"),
        ("geometry:\n  l: 100 ft\n", "l", "Bref", "Bref = 113.00 ft (%s) (expected 34.4424 m"),
    ],
)
def test_a_geometry_that_disagrees_is_an_error_at_the_value(
    tmp_path, geometry, key, label, expected
):
    p = hook(tmp_path, geometry)
    r = run_fm("check", p)
    assert r.code == 2
    line, col = located(B737.read_text(), f"{label} =  ", len(label) + 4)
    st = f"{tmp_path / 'b737.st'}:{line}:{col}"
    line = len(p.read_text().splitlines())
    assert f"b737.yaml:{line}:6: geometry.{key}: disagrees with AVL's " in r.err
    assert expected % st in r.err and "AVL's coefficients are normalised by" in r.err


def test_import_checks_what_it_writes_and_reports_everything_at_once(tmp_path):
    """What fm import avl writes gets its YAML twin's check at the AVL value: CLa != 0 (the
    lift line, lift.CL_alpha), CDtot >= 0 (drag.CD0, with --elevator); a bad option and a bad
    file are reported together."""
    text = PAIR.read_text()
    st = tmp_path / "x.st"
    st.write_text(text.replace("CLa =   4.410000", "CLa =   0.000000"))
    line, col = located(st.read_text(), "0.000000    CLb")
    r = run_fm("import", "avl", st, *IMPORT)
    assert r.code == 2 and r.out == ""
    assert (
        f"x.st:{line}:{col}: CLa: zero lift-curve slope (expected CLa != 0, got 0.000000)" in r.err
    )
    st.write_text(text.replace("CDtot =   0.00530", "CDtot =  -0.00530"))
    line, col = located(st.read_text(), "-0.00530")
    elevator = ("--elevator", "d3", "--elevator-positive", "trailing_edge_down")
    r = run_fm("import", "avl", st, *IMPORT, *elevator)
    assert r.code == 2 and f"x.st:{line}:{col}: CDtot: must not be negative" in r.err
    assert run_fm("import", "avl", st, *IMPORT).code == 0  # no drag written without --elevator
    st.write_text(text.replace("Cld1 =   0.000000", "Cld1 =   NaN     "))
    r = run_fm("import", "avl", st, "--length-unit", "kg", "--cdo", "-1")
    assert r.code == 2
    assert "--length-unit: not a length unit" in r.err and "--cdo: must not be negative" in r.err
    assert "Cld1: not a finite number" in r.err
