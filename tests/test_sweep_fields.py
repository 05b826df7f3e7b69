"""A sweep of every numeric field of every bundled file (issue 10 item 5, issue 15 item 10).

Each field is swept over 3 values around the file's own (``--set PATH=a:b:3``) in table, CSV and
JSON: no internal error, and at each point the roots of ``fm modes`` with that value set in the
file. This covers the inertias (``min(Ix, Iz)`` on arrays crashed), the fields that do not change
the state matrix (control derivatives, limits, thrust: ``cannot reshape`` before), and
``mass.Ixz`` / ``mass.axes_alpha`` of a file with ``axes: stability``.
"""

from __future__ import annotations

import csv
import io
import json
import re

import numpy as np
import pytest

from flightmech.errors import FlightmechError
from flightmech.lateral import lateral_derivatives
from flightmech.loader import load_aircraft, parse_yaml, read_text

from .conftest import AIRBUS, MACH2, MIRAGE, run_fm

NUMBER = re.compile(r"^\s*([+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?)\s*(.*?)\s*$")


def numeric_fields(path) -> list[tuple[str, float, str]]:
    """(dotted path, value, unit) of every scalar of the file written as a number."""
    root = parse_yaml(read_text(path, str(path)), str(path))
    out = []

    def walk(node, prefix: str) -> None:
        if node.kind == "map":
            for k, v in node.value.items():
                walk(v, f"{prefix}.{k}" if prefix else k)
        elif node.kind == "scalar" and prefix:
            m = NUMBER.match(str(node.text if node.text is not None else node.value))
            if m:
                out.append((prefix, float(m.group(1)), m.group(2)))

    walk(root, "")
    return out


def stability_axes_file(tmp_path):
    """The Mach-2 aircraft with its inertias stated in stability axes at alpha = 1.5 deg."""
    text = re.sub(
        r"(?m)^(  Ixz: .*)$", r"\1\n  axes: stability\n  axes_alpha: 1.5 deg", MACH2.read_text()
    )
    assert "axes: stability" in text
    path = tmp_path / "stability_axes.yaml"
    path.write_text(text)
    return path


def _values(v: float) -> list[float]:
    values = np.linspace(0.0, 0.05, 3) if v == 0 else np.linspace(0.95 * v, 1.05 * v, 3)
    return [float(x) for x in values]


def _single_roots(path, field: str, text: str) -> np.ndarray | None:
    """The four roots with the field set in the file, None when the file or trim refuses."""
    try:
        ac = load_aircraft(path, overrides={field: text}).aircraft
        d, _ = lateral_derivatives(ac)
    except FlightmechError:
        return None
    return np.linalg.eigvals(d.state_matrix())


def _roots_of(modes: dict) -> list[complex]:
    out = []
    for m in modes.values():
        z = complex(m["root"]["re"], m["root"]["im"])
        out += [z, z.conjugate()] if z.imag > 0 else [z]
    return out


def _same_roots(got: list[complex], expected: np.ndarray) -> bool:
    if len(got) == 3:  # a double real root is listed once (a merged roll-spiral)
        got = got + [next(z for z in got if z.imag == 0)]
    a = np.sort_complex(np.round(np.asarray(got), 12))
    b = np.sort_complex(np.round(expected.astype(complex), 12))
    scale = max(1.0, float(np.max(np.abs(b))))
    return len(got) == 4 and bool(np.all(np.abs(a - b) <= 1e-7 * scale))


def _check_field(path, field: str, value: float, unit: str) -> bool:
    """Sweep one field in the three formats; True when every point was compared."""
    values = _values(value)
    texts = [f"{v!r} {unit}".strip() for v in values]
    spec = f"{field}={values[0]!r}:{values[-1]!r} {unit}:3"  # (a space: "1/s" starts with 1)
    singles = [_single_roots(path, field, t) for t in texts]
    results = {}
    for fmt in ("table", "csv", "json"):
        r = run_fm("sweep", str(path), "--set", spec, "-f", fmt)
        assert "internal error" not in r.err and "Traceback" not in r.err, (field, fmt, r.err)
        results[fmt] = r
    if any(s is None for s in singles):  # refused at some value: refused by the sweep too
        assert all(r.code in (1, 2) for r in results.values()), (field, results["csv"].err)
        return False
    for fmt, r in results.items():
        assert r.code == 0, (field, fmt, r.err)
    data = json.loads(results["json"].out)
    assert len(data["points"]) == 3
    for point, expected in zip(data["points"], singles, strict=True):
        assert _same_roots(_roots_of(point["modes"]), expected), (field, point, expected)
    rows = list(csv.DictReader(io.StringIO(results["csv"].out)))
    assert {int(row["point"]) for row in rows} == {1, 2, 3}
    assert "Modes over the sweep" in results["table"].out
    return True


@pytest.mark.parametrize("path", [AIRBUS, MIRAGE, MACH2], ids=lambda p: p.name)
def test_every_numeric_field_sweeps_as_the_file_with_that_value(path):
    fields = numeric_fields(path)
    assert len(fields) > 15
    compared = [f for f, value, unit in fields if _check_field(path, f, value, unit)]
    # the few left are refused by the file itself at +-5 % (e.g. a reference condition)
    assert len(compared) >= len(fields) - 2, set(f for f, *_ in fields) - set(compared)


def test_inertia_fields_of_a_stability_axes_file(tmp_path):
    """mass.Ixz and mass.axes_alpha with axes: stability (the inertias rotated to body axes)."""
    path = stability_axes_file(tmp_path)
    fields = [f for f in numeric_fields(path) if f[0].startswith("mass.")]
    assert {"mass.Ixz", "mass.axes_alpha"} <= {f for f, *_ in fields}
    assert all(_check_field(path, *f) for f in fields)


def test_documented_inertia_example_runs():
    """docs/sweep.md and --help: ``--set mass.Ix=8000:10000kg*m^2:5 -n 1:4:4``."""
    r = run_fm("sweep", "mirage.yaml", "--set", "mass.Ix=8000:10000kg*m^2:5", "-n", "1:4:4")
    assert r.code == 0, r.err
    assert "n 1 to 4 (4 points) × Ix 8000 to 10000 kg*m^2 (5 points): 20 points" in r.out


@pytest.mark.parametrize(
    "path, field",
    [
        (AIRBUS, "aerodynamics.Cl_delta_a=-0.3:-0.2:3"),
        (AIRBUS, "aerodynamics.CY_delta_r=0.2:0.4:3"),
        (AIRBUS, "aerodynamics.Cn_delta_a=-0.2:-0.1:3"),
        (AIRBUS, "limits.delta_a=10:30:3"),
        (AIRBUS, "condition.thrust=80000:90000:3"),
        (MIRAGE, "derivatives.l_delta_a=-90:-80:3"),
        (MIRAGE, "limits.delta_r=10deg:30deg:3"),
    ],
)
def test_fields_outside_the_state_matrix_sweep_without_error(path, field):
    """The state matrix is the same at every point: the roots are those of the file itself."""
    r = run_fm("sweep", str(path), "--set", field, "-f", "json")
    assert r.code == 0, r.err
    d, _ = lateral_derivatives(load_aircraft(path).aircraft)
    expected = np.linalg.eigvals(d.state_matrix())
    for point in json.loads(r.out)["points"]:
        assert _same_roots(_roots_of(point["modes"]), expected)


def test_thrust_angle_sweep_through_the_bracketed_trim():
    """A sweep of lift fields where the trim needs the bracketing search (n = 15 and 16 on the
    fictitious aircraft, alpha near 50 deg): each point's lift model is its own, and every point
    gives the roots of the single-point analysis with that value in the file (rel 1e-9: both
    routes bisect the same equation to the last double)."""
    import flightmech as fm

    result = fm.sweep(
        fm.load(MACH2), load_factor=np.array([15.0, 16.0]), fields={"thrust.angle": "0:2deg:3"}
    )
    values = result.parameters["thrust.angle"]  # SI: rad
    n = result.parameters["load_factor"]
    for k in range(n.size):
        ac = fm.load(MACH2, overrides={"thrust.angle": f"{float(values[k])!r} rad"})
        m = fm.modes(ac, ac.condition.replace(load_factor=float(n[k])))
        want = np.sort_complex(np.array([complex(z) for z in m.pattern.roots]))
        got = np.sort_complex(result.roots[k])
        np.testing.assert_allclose(got, want, rtol=1e-9)
