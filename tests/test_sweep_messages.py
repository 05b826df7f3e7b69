"""Messages of fm sweep about its parameters (issue 15 items 17 and 20), and the parameter
problems of the library (``kind="parameter"``, named by the parameter, never an option)."""

from __future__ import annotations

import numpy as np
import pytest

from flightmech import sweeps as S
from flightmech.errors import InputError

from .conftest import fm_csv, run_fm


def _err(*args: str) -> str:
    r = run_fm("sweep", "mirage.yaml", *args)
    assert r.code == 2, (args, r.err)
    assert "Traceback" not in r.err and "internal error" not in r.err
    return r.err.strip()


def test_a_count_of_one_or_zero_is_the_same_kind_of_problem():
    one, zero = _err("-n", "1:4:1"), _err("-n", "1:4:0")
    assert one.startswith("--load-factor: invalid count (expected 2 to 20000000 points")
    assert zero.startswith("--load-factor: invalid count (expected 2 to 20000000 points")
    assert one.replace("got 1", "got 0") == zero


def test_a_field_range_of_one_point_blames_the_field_not_the_load_factor():
    err = _err("--set", "limits.delta_a=10:30:1")
    assert err.startswith("--set limits.delta_a: invalid count")
    assert "--load-factor:" not in err


def test_nothing_to_sweep_names_no_option_in_particular():
    err = _err("-n", "2")
    assert err.startswith("nothing to sweep (expected START:STOP:COUNT for one of --load-factor")


def test_a_range_of_four_parts_is_an_invalid_range_not_an_invalid_unit():
    err = _err("-n", "1:4:3:4")
    assert (
        err
        == '--load-factor: invalid range (expected START:STOP:COUNT such as -1:6:71, got "1:4:3:4")'
    )
    assert "invalid unit" not in err


def test_flight_levels_in_a_field_range_as_in_the_altitude_option():
    """`--set condition.altitude=FL100:FL200:2` works like `--altitude FL100:FL200:2` (one
    parser): the same roots at 50 000 ft and 60 000 ft, the field's column in SI as the
    option's (the exact factor 0.3048 m/ft). (The Mach-2 aircraft states its lift slope; a lift
    fitted at the file's condition would move with the field.)"""
    by_field = fm_csv("sweep", "mach2.yaml", "--set", "condition.altitude=FL500:FL600:2")
    by_option = fm_csv("sweep", "mach2.yaml", "--altitude", "FL500:FL600:2")
    field_m = [float(r["condition.altitude_m"]) for r in by_field[::3]]
    assert field_m == pytest.approx([15240.0, 18288.0], rel=1e-15)  # one rounding of 0.3048 x
    assert [float(r["altitude_m"]) for r in by_option[::3]] == pytest.approx([15240.0, 18288.0])
    for a, b in zip(by_field, by_option, strict=True):
        assert a["mode"] == b["mode"]
        for col in ("root_re_1_s", "root_im_1_s"):
            assert float(a[col]) == pytest.approx(float(b[col]), rel=1e-9, abs=1e-12)


def test_one_parser_for_condition_and_field_ranges():
    assert S.range_ends("FL100:FL200:3", "x") == (10000.0, 20000.0, 3, "ft")
    assert S.range_ends("0:40000ft:41", "x") == (0.0, 40000.0, 41, "ft")
    assert S.range_ends("8000:10000 kg*m^2:5", "x") == (8000.0, 10000.0, 5, "kg*m^2")
    axis = S.condition_axis("altitude", "FL100:FL200:3")
    assert axis.values == pytest.approx([3048.0, 4572.0, 6096.0])
    field = S.field_axis("condition.altitude", "FL100:FL200:3")
    assert field.texts == ("10000.0 ft", "15000.0 ft", "20000.0 ft")


@pytest.mark.parametrize(
    "kwargs, path, message",
    [
        ({"load_factor": "1:4:1"}, "load_factor", "invalid count"),
        ({"mach": "0.5:0.9:3:4"}, "mach", "invalid range"),
        ({"altitude": "0:40000fet:3"}, "altitude", 'unknown unit "fet"'),
        ({"speed": np.array([[1.0, 2.0]])}, "speed", "1-D array"),
        ({"fields": {"mass.Ix": "1:2kg:3"}}, "fields.mass.Ix", "wrong dimension"),
        ({"fields": {"mass.Ixx": "1:2:3"}}, "fields.mass.Ixx", "did you mean"),
        ({"mach": [0.5, 0.6], "speed": [200.0, 250.0]}, "speed", "not both"),
    ],
)
def test_library_problems_name_the_parameter(kwargs, path, message):
    with pytest.raises(InputError) as exc:
        S.sweep("mirage.yaml", **kwargs)
    p = exc.value.problems[0]
    assert p.kind == "parameter" and p.path == path and message in p.message
    assert "--" not in p.message


def test_a_file_warning_is_printed_once_by_a_field_sweep(tmp_path, monkeypatch):
    """The sweep's own loads of the file (by its absolute path) do not repeat the warning that
    loading the file printed (it was printed twice, once under each name of the file)."""
    from .conftest import AIRBUS

    text = AIRBUS.read_text(encoding="utf-8")
    assert "Cn_r: -7.5" in text
    (tmp_path / "warn.yaml").write_text(text.replace("Cn_r: -7.5", "Cn_r: 7.5"), "utf-8")
    monkeypatch.chdir(tmp_path)
    r = run_fm("sweep", "warn.yaml", "--set", "aerodynamics.Cn_beta=1:2:3")
    assert r.code == 0, r.err
    assert r.err.count("implausible sign: yaw damping not negative") == 1, r.err
