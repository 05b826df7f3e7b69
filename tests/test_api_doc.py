"""docs/api.md is run: every ``python`` block executes, the session prints exactly what the page
shows, and its figures are the command line's (the CLI is built on the same calls).

Tolerances: the page prints 4-5 significant digits; the CLI's JSON carries full precision, so the
API and the CLI must agree to rounding (rel 1e-12), and the printed text must match exactly.
"""

from __future__ import annotations

import contextlib
import io
import json
import re

import pytest

import flightmech as fm

from .conftest import ROOT, run_fm

DOC = (ROOT / "docs" / "api.md").read_text(encoding="utf-8")
BLOCKS = re.findall(r"```(python|text)\n(.*?)```", DOC, flags=re.S)
PYTHON = [code for kind, code in BLOCKS if kind == "python"]


def _run(code: str) -> tuple[str, dict]:
    out = io.StringIO()
    scope: dict = {}
    with contextlib.redirect_stdout(out):
        exec(compile(code, "docs/api.md", "exec"), scope)
    return out.getvalue(), scope


def test_the_page_has_a_session_and_its_output():
    kinds = [k for k, _ in BLOCKS]
    assert kinds[:2] == ["python", "text"], "the session is followed by what it prints"


@pytest.mark.parametrize("code", PYTHON, ids=[f"block{i}" for i in range(len(PYTHON))])
def test_every_python_block_runs(code, monkeypatch):
    monkeypatch.chdir(ROOT)
    _run(code)


@pytest.fixture(scope="module")
def session():
    printed, scope = _run(PYTHON[0])
    return printed, scope


def test_the_session_prints_what_the_page_shows(session):
    printed, _ = session
    assert printed == BLOCKS[1][1]


def _json(*args):
    r = run_fm(*args, "--format", "json")
    assert r.code == 0, r.err
    return json.loads(r.out)


def test_modes_figures_are_the_cli_s(session):
    _, s = session
    cli = _json("modes", "mirage.yaml", "--load-factor", "4")
    api = s["m"].to_dict()
    for key in api:
        assert cli[key] == api[key], key
    assert cli["modes"]["spiral"]["root"]["re"] == pytest.approx(s["m"].spiral.root.real, rel=1e-12)
    assert cli["handling"]["levels"]["overall"] == s["m"].levels.overall


def test_derivatives_figures_are_the_cli_s(session):
    _, s = session
    cli = _json("derivatives", "mirage.yaml", "--altitude", "20000ft", "--load-factor", "4")
    api = s["d"].to_dict()
    assert cli["derivatives"]["l_beta_1_s2"] == pytest.approx(api["l_beta_1_s2"], rel=1e-12)
    assert cli["derivatives"] == api


def test_turn_figures_are_the_cli_s(session):
    _, s = session
    cli = _json("turn", "airbus.yaml", "--omega", "1.5deg/s", "--model", "simplified")
    assert cli["solutions"] == s["t"].to_dict()["solutions"]


def test_transfer_and_response_figures_are_the_cli_s(session):
    _, s = session
    tf = _json("tf", "mirage.yaml")
    assert tf["functions"] == s["ts"].to_dict()["functions"]
    args = ("response", "mirage.yaml", "--input", "aileron", "--shape", "pulse")
    resp = _json(*args, "--amplitude", "-0.1deg", "--width", "1.25s")
    assert resp["summary"]["phi"]["peak_rad"] == pytest.approx(s["r"].x[0].max(), rel=1e-12)
    assert resp["summary"] == s["r"].to_dict()["summary"]


def test_sweep_figures_are_the_cli_s(session):
    _, s = session
    cli = _json("sweep", "mirage.yaml", "--load-factor", "1:4:4")
    sigma = [p["modes"]["spiral"]["sigma_1_s"] for p in cli["points"]]
    assert sigma == pytest.approx(list(s["s"].modes["spiral"]["sigma"]), rel=1e-12)


def test_the_api_names_are_few_and_none_is_a_submodule():
    import pkgutil

    modules = {m.name for m in pkgutil.iter_modules(fm.__path__)}
    public = set(fm.__all__) - {"__version__"}
    assert not public & modules
    for name in public:
        assert getattr(fm, name) is not None


README_PYTHON = re.findall(
    r"```python\n(.*?)```", (ROOT / "README.md").read_text(encoding="utf-8"), flags=re.S
)


@pytest.mark.parametrize(
    "code", README_PYTHON, ids=[f"readme{i}" for i in range(len(README_PYTHON))]
)
def test_readme_python_runs_and_matches_the_cli(code, monkeypatch):
    monkeypatch.chdir(ROOT)
    _, scope = _run(code)
    m = scope["m"]
    cli = _json("modes", "mirage.yaml", "--load-factor", "4")
    assert cli["modes"]["spiral"]["t_double_s"] == pytest.approx(m.spiral.t_double, rel=1e-12)
    assert cli["handling"]["levels"]["overall"] == m.levels.overall


def test_a_mode_reads_the_same_in_fm_modes_and_fm_sweep():
    """One JSON scheme across commands: at the same point a mode's record in fm sweep has the
    keys and values of fm modes' record (what does not apply left out in both, the root as
    {re, im}); only fm modes' form and the sweep's per-mode Level are their own. Values to
    rounding (rel 1e-9: the sweep trims the batch, fm modes one point)."""
    modes = _json("modes", "mirage.yaml", "--load-factor", "4")["modes"]
    swept = _json("sweep", "mirage.yaml", "--load-factor", "4:5:2")["points"][0]["modes"]
    assert set(swept) == set(modes)
    for key, rec in modes.items():
        other = swept[key]
        assert set(rec) - {"form"} == set(other) - {"level"}, key
        for k in set(rec) - {"form", "stability", "root"}:
            assert other[k] == pytest.approx(rec[k], rel=1e-9), (key, k)
        assert other["stability"] == rec["stability"]
        assert other["root"]["re"] == pytest.approx(rec["root"]["re"], rel=1e-9)
