"""The error boundary: domain errors become a clean stderr message and an exit status.

Exit status (documented in ``fm --help`` and the README):

* 0 — success (also when a reader closes stdout early, ``fm ... | head``);
* 1 — the input is valid but the analysis could not be done (no trim, no turn solution, a limit
  exceeded under ``--strict``), or an internal error;
* 2 — bad input or usage: a file, a field or an option (every problem located on stderr).

No traceback reaches the user: an unexpected exception is reported in one line as an internal
error (exit 1); ``FM_DEBUG=1`` shows the traceback instead.
"""

from __future__ import annotations

import os
import sys
import warnings

import typer

from flightmech.errors import AnalysisError, InputError

from .output import quiet_stdout

EXIT_OK, EXIT_ANALYSIS, EXIT_INPUT = 0, 1, 2
INTERNAL_ERROR = "internal error"
"""Start of the message of an unexpected exception (the tests look for it)."""


def report_problems(exc: InputError) -> None:
    """Print every problem of an InputError on stderr, one per line."""
    for p in exc.problems:
        print(str(p), file=sys.stderr)


def run(app, argv: list[str] | None = None) -> int:
    """Run a typer app; map errors to exit statuses; never show a traceback."""
    import numpy as np

    from flightmech.loader import forget_files_read

    forget_files_read()
    old = np.seterr(all="ignore")  # numerical edge cases are reported explicitly, not as warnings
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)
            return _run(app, argv)
    finally:
        np.seterr(**old)


def _run(app, argv: list[str] | None) -> int:
    import numpy as np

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
        quiet_stdout()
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
    except (np.linalg.LinAlgError, FloatingPointError, OverflowError) as exc:
        # valid input whose numbers overflow (e.g. Mach 1e76): the analysis cannot be done
        what = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        print(
            f"error: numerical failure ({type(exc).__name__}: {what}); the condition is probably "
            "outside any physical range",
            file=sys.stderr,
        )
        return EXIT_ANALYSIS
    except Exception as exc:
        # click/typer usage errors (typer vendors click in recent releases): they know how to
        # show themselves and carry their exit code (2 for usage errors).
        if hasattr(exc, "show") and hasattr(exc, "exit_code"):
            exc.show()
            return exc.exit_code if exc.exit_code in (1, 2) else EXIT_INPUT
        if os.environ.get("FM_DEBUG"):
            raise
        what = str(exc).splitlines()[0] if str(exc) else ""
        print(
            f"{INTERNAL_ERROR}: {type(exc).__name__}{': ' + what if what else ''} "
            "(a bug in fm: please report it with the command and file; FM_DEBUG=1 shows the "
            "traceback)",
            file=sys.stderr,
        )
        return EXIT_ANALYSIS
    return rv if isinstance(rv, int) else EXIT_OK
