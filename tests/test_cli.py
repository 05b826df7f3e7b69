"""CLI wiring of the foundation commands: fm --version/--help, aircraft, check, derivatives."""

from __future__ import annotations

import csv
import io
import json
import math
import os

import pytest

from flightmech import __version__

from .conftest import MIRAGE, run_fm


def test_version_and_help():
    r = run_fm("--version")
    assert r.code == 0 and r.out.strip() == f"fm (flightmech) {__version__}"
    r = run_fm("--help")
    assert r.code == 0
    for cmd in ("aircraft", "check", "derivatives"):
        assert cmd in r.out
    assert "Exit status" in r.out


def test_derivatives_help_states_units(monkeypatch):
    monkeypatch.setenv("COLUMNS", "250")
    r = run_fm("derivatives", "--help")
    assert r.code == 0
    for text in ("--load-factor", "--altitude", "m/s", "deg", "kg/m^3"):
        assert text in r.out


def test_aircraft_lists_bundled_files():
    r = run_fm("aircraft", "--format", "csv")
    assert r.code == 0
    rows = list(csv.DictReader(io.StringIO(r.out)))
    assert {row["file"] for row in rows} >= {"airbus.yaml", "mirage.yaml", "mach2.yaml"}


def test_bare_name_resolves_to_bundled_file_from_any_directory(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    r = run_fm("derivatives", "airbus.yaml", "--format", "json")
    assert r.code == 0, r.err
    data = json.loads(r.out)
    assert data["tables"]["primed"]["rows"][0]["symbol"] == "Y_β/V"


def test_derivatives_csv_prints_r7_set():
    """Issue 2 'done': fm derivatives mirage.yaml --load-factor 4 --format csv prints R7."""
    r = run_fm("derivatives", "mirage.yaml", "--load-factor", "4", "--format", "csv")
    assert r.code == 0, r.err
    rows = list(csv.DictReader(io.StringIO(r.out)))
    assert len(rows) == 1
    row = {k: float(v) for k, v in rows[0].items() if v not in ("",)}
    assert row["alpha_e_deg"] == pytest.approx(15.3, abs=0.01)
    assert row["q_e_rad_s"] == pytest.approx(0.1213, abs=5e-5)
    assert row["qe_tan_theta_e_rad_s"] == pytest.approx(3.3184e-2, rel=2e-4)
    assert row["l_p_1_s"] == pytest.approx(-1.5249, rel=5e-4)
    assert row["l_r_1_s"] == pytest.approx(0.15833, rel=5e-4)
    assert row["n_p_1_s"] == pytest.approx(-8.6168e-2, rel=5e-4)
    assert row["n_r_1_s"] == pytest.approx(-0.64229, rel=5e-4)
    assert row["n_beta_1_s2"] == pytest.approx(5.9807, rel=5e-5)
    assert row["Yv_beta_1_s"] == pytest.approx(-0.16223, rel=5e-5)
    assert row["l_beta_1_s2"] == pytest.approx(-12.988, rel=5e-5)


def test_derivatives_json_has_units_matrices_and_conventions():
    r = run_fm("derivatives", str(MIRAGE), "-n", "4", "--format", "json")
    assert r.code == 0
    data = json.loads(r.out)
    assert data["conventions"]["rate_normalisation"] == "l/V"
    assert data["tables"]["primed"]["units"]["value"] == ""
    A = data["state_matrix"]["A"]
    assert A[0][0] == pytest.approx(3.3184e-2, rel=2e-4)
    assert len(data["input_matrix"]["B"]) == 4


def test_derivatives_table_echoes_conventions():
    r = run_fm("derivatives", "airbus.yaml")
    assert r.code == 0
    flat = " ".join(r.out.split())  # header lines wrap at the width
    assert "δa>0 stick left" in flat and "body axes" in flat
    assert "State matrix A" in r.out


def test_condition_options_with_units():
    r = run_fm(
        "derivatives",
        "mach2.yaml",
        "--altitude",
        "FL650",
        "--mach",
        "2",
        "--load-factor",
        "-1",
        "--format",
        "csv",
    )
    assert r.code == 0, r.err
    row = next(csv.DictReader(io.StringIO(r.out)))
    assert float(row["alpha_e_deg"]) == pytest.approx(-5.8946, abs=1e-4)
    assert float(row["F_N"]) == pytest.approx(13035.1, abs=0.05)
    r = run_fm("derivatives", "airbus.yaml", "--altitude", "30000 fet")
    assert r.code == 2
    assert r.err.startswith('--altitude: unknown unit "fet"')


def test_stated_alpha_overrides_trim():
    r = run_fm("derivatives", "mach2.yaml", "--alpha", "4deg", "--format", "json")
    data = json.loads(r.out)
    rows = {row["symbol"]: row for row in data["tables"]["condition"]["rows"]}
    assert rows["alpha_e"]["value"] == pytest.approx(4.0)
    assert math.isclose(rows["theta_e"]["value"], 4.0)


def test_output_file_written(tmp_path):
    out = tmp_path / "d.json"
    r = run_fm("derivatives", "mirage.yaml", "--format", "json", "--output", str(out))
    assert r.code == 0 and r.out == ""
    assert json.loads(out.read_text())["title"].startswith("fm derivatives")
    assert not [p for p in os.listdir(tmp_path) if p.endswith(".tmp")]


def test_check_prints_resolved_model_with_provenance():
    r = run_fm("check", "airbus.yaml", "mirage.yaml")
    assert r.code == 0, r.err
    assert "30000 ft" in r.out and "9144" in r.out  # converted from
    assert "unit reference" in r.out  # Mirage has no geometry
    r = run_fm("check", "airbus.yaml", "--format", "csv")
    rows = list(csv.DictReader(io.StringIO(r.out)))
    ix = next(row for row in rows if row["path"] == "mass.Ix")
    assert float(ix["value"]) == 5.5e6 and ix["from"] == "5.50e6 kg*m^2"


def test_check_bad_file_exit_2(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(
        "name: x\ngeometry:\n  S: 260 m\n  l: 6.61 m\nmass:\n  m: 1 kg\n  Ix: 1\n  Iy: 1\n"
        "  Iz: 1\naerodynamics:\n  CY_beta: -1\n  Cl_beta: -1\n  Cl_p: -1\n  Cl_r: 1\n"
        "  Cn_beta: 1\n  Cn_p: 0\n  Cn_rr: -1\ncondition:\n  altitude: 0\n  mach: 0.5\n"
    )
    r = run_fm("check", str(bad))
    assert r.code == 2
    lines = r.err.strip().splitlines()
    assert f"{bad}:3:6: geometry.S: wrong dimension" in lines[0]
    assert not any("missing" in x for x in lines)  # one report per cause
    assert any(":17:3: aerodynamics.Cn_rr: unknown key" in x and '"Cn_r"' in x for x in lines)
    assert "Traceback" not in r.err


def test_sweep_csv_quotes_mode_names_with_commas():
    """Every CSV row has as many fields as the header (mode names may hold commas)."""
    r = run_fm("sweep", "airbus.yaml", "--load-factor", "0:3:4", "--format", "csv")
    assert r.code == 0, r.err
    rows = list(csv.reader(io.StringIO(r.out)))
    assert len({len(row) for row in rows}) == 1


def test_trim_without_drag_refuses_alpha_beyond_90_deg():
    """A linear lift curve asked for n = 40 gives alpha > 90 deg: a trim error, exit 1."""
    r = run_fm("derivatives", "airbus.yaml", "--load-factor", "40")
    assert r.code == 1
    assert "no longitudinal trim at n = 40" in r.err and "expected |alpha| < 90 deg" in r.err


def test_overflowing_condition_is_an_analysis_error_not_a_crash():
    r = run_fm("tf", "airbus.yaml", "--alpha", "4deg", "--mach", "5.3861839156218836e+76")
    assert r.code == 1
    assert "Traceback" not in r.err and "internal error" not in r.err


# ------------------------------------------------------------------------------------------------
# Issue 15 items 16 and 19; fm check summary and --detail
# ------------------------------------------------------------------------------------------------


def test_aircraft_file_given_as_condition_file_is_said_once():
    """Issue 15 item 16: `fm modes mirage.yaml --condition airbus.yaml` printed 11 lines
    `name: unknown key "name" ...`; it says once that this is an aircraft file."""
    from .conftest import AIRBUS

    for cmd in ("modes", "derivatives"):
        r = run_fm(cmd, "mirage.yaml", "--condition", str(AIRBUS))
        assert r.code == 2 and r.out == ""
        (line,) = r.err.splitlines()
        assert line.startswith(f"{AIRBUS}:4:1: this looks like an aircraft file, not a condition ")
        assert "got the aircraft-file keys name, description, source, conventions, ...)" in line
        assert "unknown key" not in line


@pytest.mark.parametrize("cmd", ["derivatives", "modes", "tf", "turn"])
@pytest.mark.parametrize("order", ["speed first", "mach first"])
def test_speed_and_mach_together_are_refused(cmd, order):
    """Issue 15 item 19: `fm modes mirage.yaml --speed 250kt --mach 0.5` silently used Mach 0.5
    (either order); every command refuses both, exit 2, naming the option."""
    both = ["--speed", "250kt", "--mach", "0.5"]
    if order == "mach first":
        both = both[2:] + both[:2]
    extra = ["--omega", "1"] if cmd == "turn" else []
    r = run_fm(cmd, "mirage.yaml", *both, *extra)
    assert r.code == 2
    assert r.err == "--speed: Mach and speed given together (expected one of them, got both)\n"
    assert r.out == ""
    r = run_fm(cmd, "mirage.yaml", "--speed", "0.5 Mach", "--mach", "0.5", *extra)  # Mach twice
    assert r.code == 2 and "--speed: Mach and speed given together" in r.err


def test_condition_options_name_the_option_through_the_boundary():
    """The core names parameters (altitude, load_factor); the CLI shows the options."""
    cases = {
        ("--load-factor", "abc"): '--load-factor: not a number (expected a number or "NUMBER UNIT"',
        ("--altitude", "200 km"): "--altitude: altitude outside the atmosphere model (expected "
        "-5000 m to 84852 m geopotential, got 200000 m)",
        ("--mach", "0"): "--mach: must be positive (expected a value > 0, got 0)",
        ("--speed", "-5"): "--speed: must be positive (expected a value > 0, got -5)",
        ("--density", "1 kg"): "--density: wrong dimension (expected density [kg/m^3]",
        ("--alpha", "95"): "--alpha: angle out of range (expected |angle| < 90 deg, got 95 deg)",
        ("--theta", "2 rad"): "--theta: angle out of range (expected |angle| < 90 deg, got 2 rad)",
        ("--g", "-9.8"): "--g: must be positive (expected a value > 0, got -9.8)",
    }
    for (opt, value), message in cases.items():
        r = run_fm("derivatives", "airbus.yaml", opt, value)
        assert r.code == 2, (opt, r.err)
        assert r.err.startswith(message), (opt, r.err)
        assert len(r.err.splitlines()) == 1
    r = run_fm("derivatives", "airbus.yaml", "--g", "-1", "--alpha", "x")  # all at once
    assert r.code == 2 and len(r.err.splitlines()) == 2
    assert {x.split(":")[0] for x in r.err.splitlines()} == {"--g", "--alpha"}


def test_alpha_option_bare_number_is_degrees():
    r = run_fm("derivatives", "mach2.yaml", "--alpha", "4", "-f", "csv")
    s = run_fm("derivatives", "mach2.yaml", "--alpha", "0.06981317007977318 rad", "-f", "csv")
    assert r.code == s.code == 0
    a, b = next(csv.DictReader(io.StringIO(r.out))), next(csv.DictReader(io.StringIO(s.out)))
    assert float(a["alpha_e_deg"]) == pytest.approx(4.0, rel=1e-15)
    assert a["l_beta_1_s2"] == b["l_beta_1_s2"]


def test_check_default_is_a_summary_detail_the_full_model():
    """Issue 10 item 10: `fm check` printed 82 lines; by default it shows a summary (under 30
    lines per file), --detail the values with their sources, the model and the condition."""
    short = run_fm("check", "airbus.yaml")
    full = run_fm("check", "airbus.yaml", "--detail")
    assert short.code == full.code == 0
    assert len(short.out.splitlines()) < 30 < len(full.out.splitlines())
    assert "Summary" in short.out and "Values as given, in SI" not in short.out
    for title in ("Values as given, in SI", "Resolved model", "Default condition"):
        assert title in full.out
    for text in ("30000 ft", "9144", "5.50e6 kg*m^2", "3.838", "trimmed", "85057"):
        assert text in short.out, text
    # CSV and JSON always hold every value with its source, with or without --detail
    for fmt in ("csv", "json"):
        a = run_fm("check", "airbus.yaml", "-f", fmt)
        b = run_fm("check", "airbus.yaml", "-f", fmt, "--detail")
        assert a.out == b.out


def test_check_summary_says_why_a_condition_is_not_resolved(tmp_path):
    from .conftest import MACH2

    f = tmp_path / "slow.yaml"
    f.write_text(MACH2.read_text().replace("load_factor: 1", "load_factor: -1000"))
    r = run_fm("check", str(f))
    assert r.code == 0, r.err
    assert "not resolved: no longitudinal trim at n = -1000" in " ".join(r.out.split())


def test_check_refuses_to_overwrite_a_bundled_input(tmp_path):
    """The aircraft records the absolute path of its file: `-o` onto the bundled file that a bare
    name resolved to is refused (no record of the files read in the loader)."""
    from flightmech.loader import bundled_dir

    target = bundled_dir() / "mach2.yaml"
    before = target.read_text()
    for cmd in ("check", "derivatives"):
        r = run_fm(cmd, "mach2.yaml", "-f", "csv", "-o", str(target))
        assert r.code == 2 and "refusing to overwrite an input file" in r.err, (cmd, r.err)
    assert target.read_text() == before
