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
