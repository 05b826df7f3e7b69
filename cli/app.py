"""The ``fm`` command: a thin typer application over the flightmech library.

Exit status: 0 success; 1 the analysis could not be done (or a limit was exceeded under
``--strict``); 2 bad input or usage. Data go to stdout, messages and warnings to stderr.
"""

from __future__ import annotations

import importlib
import sys

import typer

from flightmech import __version__

EXIT_CODES_HELP = (
    "Exit status: 0 success; 1 the analysis could not be done, or a limit was exceeded under "
    "--strict; 2 bad input or usage."
)

app = typer.Typer(
    name="fm",
    help="Lateral-directional flight mechanics of an aircraft described in a YAML file. "
    + EXIT_CODES_HELP,
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    rich_markup_mode=None,
    context_settings={"help_option_names": ["-h", "--help"]},
)

COMMANDS = ("aircraft", "check", "derivatives", "turn", "modes", "tf", "response", "sweep")
"""Command modules under flightmech_cli.commands; each defines ``register(app)``."""


def _version(value: bool) -> None:
    if value:
        typer.echo(f"fm (flightmech) {__version__}")
        raise typer.Exit()


@app.callback()
def _root(
    version: bool = typer.Option(
        False, "--version", callback=_version, is_eager=True, help="Print the version and exit."
    ),
) -> None:
    """Lateral-directional flight mechanics from a YAML aircraft file."""


for _name in COMMANDS:
    try:
        _mod = importlib.import_module(f"flightmech_cli.commands.{_name}")
    except ModuleNotFoundError as _exc:  # a command not yet written in this build
        if _exc.name != f"flightmech_cli.commands.{_name}":
            raise
        continue
    _mod.register(app)


def main(argv: list[str] | None = None) -> int:
    """Entry point: run the app inside the error boundary and return the exit status."""
    from .errors import run

    return run(app, argv)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
