"""``fm sweep FILE --sample PATH='normal(MEAN, SD)' --samples N``: Monte Carlo over uncertain
fields of the aircraft file (docs/montecarlo.md).

The options are parsed here, the run is one call of the API
(:func:`flightmech.montecarlo.plan_monte_carlo` and its chunks), and the words, tables, CSV, JSON
and figures are :mod:`.montecarlo_render`'s and :mod:`flightmech_cli.montecarlo_plots`'.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Annotated

import typer

from flightmech.errors import InputError, Problem

SampleOpt = Annotated[
    list[str] | None,
    typer.Option(
        "--sample",
        help="PATH=DISTRIBUTION: sample a numeric field of the aircraft file, values in the "
        "file's units as --set takes them: normal(MEAN, SD) (SD absolute or in per cent of "
        "|MEAN|: normal(-0.6362, 20%)), uniform(A, B), triangular(A, MODE, B), an optional unit "
        "after it (uniform(8000, 10000) kg*m^2) and optional truncation bounds min=, max= inside "
        "it. Repeatable.",
        show_default=False,
    ),
]
SamplesOpt = Annotated[
    int | None,
    typer.Option(
        "--samples", help="Number of Monte Carlo samples [-] (with --sample).", show_default=False
    ),
]
SeedOpt = Annotated[
    int,
    typer.Option("--seed", help="Seed of the samples [-]: the same seed gives the same numbers."),
]
CorrelationOpt = Annotated[
    str | None,
    typer.Option(
        "--correlation",
        help="YAML file of rank (Spearman) correlations of the sampled fields: "
        "rank_correlation: [[PATH, PATH, RHO], ...] (a Gaussian copula; default independent).",
        show_default=False,
    ),
]
WorkersOpt = Annotated[
    int,
    typer.Option(
        "--workers",
        help="Local processes for the Monte Carlo chunks, at most [-] (identical results). They "
        "are started only when the chunks after the first are expected to take more than 4 s "
        "of CPU (about 7e5 samples times swept values), at most one per core, and help only "
        "where a second core is free.",
    ),
]
SchedulerOpt = Annotated[
    str | None,
    typer.Option(
        "--scheduler",
        help="Address of a Dask distributed scheduler, SCHEME://HOST:PORT (tcp://HOST:8786), to "
        "run the Monte Carlo chunks on (pip install 'flightmech[dask]'; identical results); one "
        "that does not answer within 5 s ends the run (exit 1).",
        show_default=False,
    ),
]

SummaryOpt = Annotated[
    str,
    typer.Option(
        "--summary",
        help="How the Monte Carlo statistics are computed: auto (exact up to 2000000 samples "
        "times swept values, histograms beyond), exact (every sample sorted), histogram "
        "(merged per-chunk histograms: each quantile with its error bound; rank correlations "
        "over the first 1048576 samples).",
    ),
]

DEFAULT_SAMPLES = 10_000
"""Samples when --sample is given without --samples."""


def _distributions(items) -> dict[str, str]:
    """``PATH=DISTRIBUTION`` options -> {path: text}, problems all at once."""
    out: dict[str, str] = {}
    problems = []
    for item in items or ():
        path, eq, text = item.partition("=")
        path, text = path.strip(), text.strip()
        if not eq or not path or not text:
            problems.append(
                Problem(
                    "expected PATH=DISTRIBUTION such as derivatives.n_r='normal(-0.6362, 20%)', "
                    f'got "{item}"',
                    "--sample",
                )
            )
        elif path in out:
            problems.append(
                Problem(f"{path} sampled twice (expected one distribution)", "--sample")
            )
        else:
            out[path] = text
    if problems:
        raise InputError(problems)
    return out


def _plan(file, sweep_args, condition_args, mc_args, cls, cat):
    """Options -> the base aircraft and the API's plan (one call)."""
    from flightmech.montecarlo import plan_monte_carlo

    from ..common import load
    from .sweep import _arguments, _at_first_values, _axes

    sample, samples, seed, correlation = mc_args[:4]
    if not sample:
        raise InputError(
            Problem("--samples needs at least one --sample PATH=DISTRIBUTION", "--samples")
        )
    dists = _distributions(sample)
    axes = _axes(*sweep_args, need_swept=False)
    base = load(file).aircraft
    base = _at_first_values(base, axes, *condition_args)
    plan = plan_monte_carlo(
        base,
        base.condition,
        sample=dists,
        samples=DEFAULT_SAMPLES if samples is None else samples,
        seed=seed,
        correlation=correlation,
        aircraft_class=cls,
        category=cat,
        **_arguments(axes),
    )
    from ..errors import problem_text
    from ..output import warn

    seen = {(w.line, w.column, w.path, w.message) for w in base.warnings}
    for w in plan.warnings:
        if (w.line, w.column, w.path, w.message) not in seen:
            warn(problem_text(w))
    from .sweep import inert_warning

    for name in plan.inert:
        warn(inert_warning(f"sample.{name}", name, "its samples change no result and its rank "
                           "correlations are noise"))  # fmt: skip
    return base, plan


def run(file, sweep_args, condition_args, mc_args, aircraft_class, category, fmt, output, plot):
    """The Monte Carlo form of ``fm sweep``."""
    from flightmech import handling as hq

    from ..output import check_outputs
    from . import montecarlo_render as render
    from .sweep import PLOT_SUFFIXES, _option_checked, _Progress, _save_figure

    if plot is not None and Path(plot).suffix.lower() not in PLOT_SUFFIXES:
        raise InputError(
            Problem(
                f"unsupported figure type (expected a .png or .svg file, got {plot!r})", "--plot"
            )
        )
    workers, scheduler, summary = mc_args[4:7]
    if workers < 1:
        raise InputError(Problem(f"expected 1 or more workers, got {workers}", "--workers"))
    from flightmech.montecarlo import SUMMARY_MODES

    if summary not in SUMMARY_MODES:
        raise InputError(
            Problem(f"expected one of {', '.join(SUMMARY_MODES)}, got {summary!r}", "--summary")
        )
    if scheduler is not None:  # a malformed address is refused before the run is planned
        from flightmech.parallel import scheduler_address

        scheduler_address(scheduler)
    cls = _option_checked(aircraft_class, "--class", hq.normalise_class)
    cat = _option_checked(category, "--category", hq.normalise_category)
    base, plan = _plan(file, sweep_args, condition_args, mc_args, cls, cat)
    check_outputs({"--output": output, "--plot": plot}, base.files)
    progress = _Progress()
    run = dict(workers=workers, scheduler=scheduler, progress=progress)
    try:
        if fmt == "csv":
            chunks = plan.run(full=True, **run)
            result, cloud = render.stream_csv(plan, chunks, output, base.files, plot, summary)
        else:
            cloud = render.Cloud(plan) if plot is not None else None
            keep = cloud.add if cloud is not None else None
            result = plan.summarise(summary=summary, keep=keep, **run)
    finally:
        progress.close()
    if fmt != "csv":
        render.emit_result(result, file, base, fmt, output)
    if plot is not None:
        from ..montecarlo_plots import monte_carlo_figure

        _save_figure(monte_carlo_figure(result, cloud, title=base.name), plot, base.files)
        print(f"figure written to {plot}", file=sys.stderr)
        levels = _save_cloud_chart(cloud, plan, plot, base)
        if levels is not None:
            print(f"figure written to {levels}", file=sys.stderr)


def _save_cloud_chart(cloud, plan, plot: str, base) -> str | None:
    """The MIL-F-8785C level chart of the cloud beside the figure, as FILE-levels.png (as a
    sweep's level track); None when the run was not graded."""
    from ..charts import cloud_points
    from ..figures import check_figure
    from ..level_plot import cloud_chart
    from .sweep import _save_figure

    pts = cloud_points(cloud.data(0))
    if pts is None:
        return None
    p = Path(plot)
    target = str(p.with_name(f"{p.stem}-levels{p.suffix}"))
    check_figure(target, base.files, "--plot")
    title = f"{base.name}: {pts.zeta.size} samples, MIL-F-8785C Levels"
    chart = cloud_chart(
        pts,
        plan.aircraft_class,
        plan.category,
        title=title,
        flight_phase=plan.models[0].base.handling.flight_phase,
    )
    _save_figure(chart, target, base.files)
    return target
