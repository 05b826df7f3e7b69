"""The bad-input corpus against its speed target: each bad file answered within 1 s (issue 7).

Run from the repository root (not a test)::

    python benchmarks/bad_inputs.py              # median of 3 fresh runs per file
    python benchmarks/bad_inputs.py --repeat 5

Each case is the command ``tests/test_bad_inputs.py`` runs on it: ``fm check FILE`` for every file
of ``tests/bad_inputs/`` (run in that folder) and for the generated cases (a file just over and
just under the size limit, too many YAML nodes, deep flow and block nesting, a directory, a
missing path, an unreadable file unless this user can read a chmod 000 file), and ``fm
derivatives airbus.yaml --condition FILE`` for the bad condition files. Each run is a fresh
process (``python -m flightmech_cli``, byte-code cached, after one warm-up run); the row gives the
median wall time of the runs against the 1 s bound, and the last line the overall result. The
tests check the messages, exit statuses and memory; this script only the time.

``rows()`` returns the rows (for ``benchmarks/run.py``); ``main()`` prints them.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
BAD = ROOT / "tests" / "bad_inputs"
AIRBUS = ROOT / "aircraft" / "airbus.yaml"
PY = sys.executable
TIME_LIMIT = 1.0
"""Each bad input must be answered within 1 s (issue 7) [s]."""


@dataclass(frozen=True)
class Row:
    """One case: its name, the median wall time of its runs [s] and whether it met the bound."""

    case: str
    seconds: float
    ok: bool


def _corpus() -> tuple[list[str], list[str]]:
    """The committed files and condition files, as ``tests/test_bad_inputs.py`` lists them."""
    import yaml

    expected = yaml.safe_load((BAD / "expected.yaml").read_text(encoding="utf-8"))
    files = sorted(k for k in expected if not k.startswith("conditions/"))
    conditions = sorted(k for k in expected if k.startswith("conditions/"))
    return files, conditions


def _generated(folder: Path) -> dict[str, list[str]]:
    """The cases that cannot be committed as files, written into ``folder``: name -> fm args."""
    from flightmech.loader import MAX_BYTES, MAX_NODES

    text = AIRBUS.read_text(encoding="utf-8")
    big, padded = folder / "big.yaml", folder / "padded.yaml"
    big.write_text(text + "#" * (MAX_BYTES + 1 - len(text.encode())) + "\n", encoding="utf-8")
    padded.write_text(text + "#" * (MAX_BYTES - 1 - len(text.encode())) + "\n", encoding="utf-8")
    nodes = folder / "nodes.yaml"
    nodes.write_text("name: x\nlist: [" + ", ".join(["1"] * (MAX_NODES + 10)) + "]\n")
    flow, block = folder / "deep_flow.yaml", folder / "deep_block.yaml"
    flow.write_text("a: " + "[" * 500_000 + "\n")
    block.write_text("".join(" " * i + "a:\n" for i in range(900)))
    empty = folder / "a_directory"
    empty.mkdir()
    cases = {
        "(generated) over the size limit": ["check", str(big)],
        "(generated) just under the size limit": ["check", str(padded), "--format", "csv"],
        "(generated) too many nodes": ["check", str(nodes)],
        "(generated) deep flow nesting": ["check", str(flow)],
        "(generated) deep block nesting": ["check", str(block)],
        "(generated) a directory": ["check", str(empty)],
        "(generated) a missing path": ["check", str(folder / "nowhere" / "plane.yaml")],
    }
    secret = folder / "secret.yaml"
    secret.write_text(text, encoding="utf-8")
    secret.chmod(0)
    if not os.access(secret, os.R_OK):  # root reads a chmod 000 file: no unreadable case
        cases["(generated) unreadable"] = ["check", str(secret)]
    return cases


def _cases(folder: Path) -> dict[str, list[str]]:
    files, conditions = _corpus()
    cases = {name: ["check", name] for name in files}
    cases |= {name: ["derivatives", "airbus.yaml", "--condition", name] for name in conditions}
    return cases | _generated(folder)


def _env(cache: str) -> dict:
    env = dict(os.environ)
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    env["PYTHONPYCACHEPREFIX"] = cache
    return env


def _median_wall(args: list[str], env: dict, repeat: int) -> float:
    """Median wall time of ``fm ARGS`` in a fresh process, run in tests/bad_inputs/ [s]."""
    cmd = [PY, "-m", "flightmech_cli", *args]
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        subprocess.run(cmd, env=env, cwd=BAD, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        times.append(time.perf_counter() - t)
    return statistics.median(times)


def rows(repeat: int = 3, limit: float = TIME_LIMIT) -> list[Row]:
    """Every bad-input case, timed: one :class:`Row` each, in the order of the tests."""
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        cache = folder / "pycache"
        env = _env(str(cache))
        cases = _cases(folder)
        _median_wall(["check", "mirage.yaml"], env, 1)  # warm-up: the byte-code cache
        out = []
        for name, args in cases.items():
            seconds = _median_wall(args, env, repeat)
            out.append(Row(name, seconds, seconds < limit))
        (folder / "secret.yaml").chmod(0o600)
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeat", type=int, default=3, help="fresh runs per median (default 3)")
    args = ap.parse_args(argv)
    results = rows(args.repeat)
    print(f"Bad inputs: median wall time of {args.repeat} fresh runs (target < {TIME_LIMIT:g} s)")
    for r in results:
        print(f"  {r.case:<48} {r.seconds:>8.3f} s  {'met' if r.ok else 'MISSED'}")
    missed = [r for r in results if not r.ok]
    slowest = max(results, key=lambda r: r.seconds)
    verdict = "met" if not missed else f"MISSED by {len(missed)}"
    slow = f"slowest {slowest.case} {slowest.seconds:.3f} s"
    print(f"  overall: {len(results)} cases, {slow}: {verdict}")
    return 0 if not missed else 1


if __name__ == "__main__":
    sys.exit(main())
