"""The error boundary: domain errors become a clean stderr message and an exit status."""

from __future__ import annotations

import os
import sys

import typer

from flightmech.errors import AnalysisError, InputError

EXIT_OK, EXIT_ANALYSIS, EXIT_INPUT = 0, 1, 2


def report_problems(exc: InputError) -> None:
    """Print every problem of an InputError on stderr, one per line."""
    for p in exc.problems:
        print(str(p), file=sys.stderr)


def _quiet_stdout() -> None:
    """After a broken pipe, point stdout at /dev/null so the interpreter exits quietly."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):
        pass


def run(app, argv: list[str] | None = None) -> int:
    """Run a typer app; map errors to exit statuses; never show a traceback for known errors."""
    import numpy as np

    np.seterr(all="ignore")  # numerical edge cases are reported explicitly, not as warnings
    try:
        rv = app(args=argv, prog_name="fm", standalone_mode=False)
    except typer.Exit as exc:
        return exc.exit_code
    except typer.Abort:
        print("aborted", file=sys.stderr)
        return 130
    except InputError as exc:
        report_problems(exc)
        return EXIT_INPUT
    except AnalysisError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return EXIT_ANALYSIS
    except BrokenPipeError:
        _quiet_stdout()
        return EXIT_OK
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    except RecursionError:
        print("error: input too deeply nested", file=sys.stderr)
        return EXIT_INPUT
    except MemoryError:
        print("error: out of memory", file=sys.stderr)
        return EXIT_ANALYSIS
    except Exception as exc:
        # click/typer usage errors (typer vendors click in recent releases): they know how to
        # show themselves and carry their exit code (2 for usage errors).
        if hasattr(exc, "show") and hasattr(exc, "exit_code"):
            exc.show()
            return exc.exit_code if exc.exit_code in (1, 2) else EXIT_INPUT
        raise
    return rv if isinstance(rv, int) else EXIT_OK
