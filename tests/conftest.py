"""Shared test helpers: paths of the bundled aircraft and an in-process ``fm`` runner."""

from __future__ import annotations

import contextlib
import io
from dataclasses import dataclass
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
AIRCRAFT = ROOT / "aircraft"
AIRBUS = AIRCRAFT / "airbus.yaml"
MIRAGE = AIRCRAFT / "mirage.yaml"
MACH2 = AIRCRAFT / "mach2.yaml"
NT33A = AIRCRAFT / "nt33a.yaml"


@dataclass
class Run:
    """Result of one ``fm`` invocation."""

    code: int
    out: str
    err: str


def run_fm(*args: str) -> Run:
    """Run ``fm ARGS`` in-process through the real entry point (error boundary included)."""
    from flightmech_cli.app import main

    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main([str(a) for a in args])
    return Run(code, out.getvalue(), err.getvalue())


@pytest.fixture
def fm():
    """The in-process ``fm`` runner."""
    return run_fm


@pytest.fixture(scope="session")
def airbus():
    """The bundled Airbus (frozen, so one load serves every test)."""
    from flightmech.loader import load_aircraft

    return load_aircraft(AIRBUS).aircraft


@pytest.fixture(scope="session")
def mirage():
    """The bundled Mirage III."""
    from flightmech.loader import load_aircraft

    return load_aircraft(MIRAGE).aircraft


@pytest.fixture(scope="session")
def mach2():
    """The bundled fictitious Mach-2 aircraft."""
    from flightmech.loader import load_aircraft

    return load_aircraft(MACH2).aircraft


@pytest.fixture(scope="session")
def nt33a():
    """The bundled NT-33A (NASA CR-2144 flight condition 1, both axes)."""
    from flightmech.loader import load_aircraft

    return load_aircraft(NT33A).aircraft
