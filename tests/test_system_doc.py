"""docs/api.md, "Linear systems": the block runs and prints exactly the text below it (the
pattern of the other docs tests: tests/test_longitudinal_sweep.py; tests/test_api_doc.py runs
every block too), and its figures are checked by independent routes.

Tolerances: the frequency response against the loop closed by hand, 1e-12 relative (both exact
to rounding); the printed text is 4-5 significant digits, far from a rounding boundary.
"""

from __future__ import annotations

import contextlib
import io
import re

import numpy as np

from .conftest import ROOT


def _block():
    doc = (ROOT / "docs" / "api.md").read_text(encoding="utf-8")
    part = doc.split("## Linear systems", 1)[1]
    return re.findall(r"```(?:python|text)\n(.*?)```", part, flags=re.S)[:2]


def _run(monkeypatch):
    code, printed = _block()
    monkeypatch.chdir(ROOT)
    out, scope = io.StringIO(), {}
    with contextlib.redirect_stdout(out):
        exec(compile(code, "docs/api.md", "exec"), scope)
    return out.getvalue(), printed, scope


def test_the_block_prints_what_the_page_shows(monkeypatch):
    got, printed, _ = _run(monkeypatch)
    assert got == printed


def test_its_figures_by_independent_routes(monkeypatch):
    _, _, s = _run(monkeypatch)
    plant, closed = s["plant"], s["closed"]
    w = 1.0
    G = plant.frequency_response([w]).channel("q", "delta_e")[0]
    L = G * 20.0 / (1j * w + 20.0) * np.exp(-0.05j * w)  # actuator, delay, plant
    expected = L / (1.0 - 0.3 * L)  # delta_e_cmd = r + 0.3 q
    got = closed.frequency_response([w]).channel("q", "delta_e_cmd")[0]
    assert abs(got - expected) <= 1e-12 * abs(expected)
    # the pitch damper moves the short period (plant: zeta 0.62, docs/api.md's first table)
    e = closed.eigen()
    share = e.shares(["u", "alpha", "q", "theta"])
    # the airframe's four roots (participation 0.92 and 0.998, measured) apart from the
    # actuator's (0.17: the loop couples it through q) and the Pade roots' (0.002)
    assert np.sum(share > 0.9) == 4 and np.all((share > 0.9) | (share < 0.2))
    r = s["r"]
    assert r.deviation <= 1e-9
