"""The figure of the Monte Carlo form of ``fm sweep`` (matplotlib, imported here only).

:func:`monte_carlo_figure` takes the summary and the samples kept by the command and returns a
:class:`matplotlib.figure.Figure` built without pyplot: the root cloud on the s-plane coloured
by the overall Level, the distributions (empirical CDFs) of zeta_d and omega_nd (where the dutch
roll is a pair), tau_R and the spiral's T2 with the MIL-F-8785C Level bounds drawn (from
:func:`flightmech.montecarlo.level_bounds`, the handling module's tables; on a logarithmic axis
where the values and bounds span more than a decade, :func:`log_axis`), and the probability of
each overall Level against the swept parameter (or, without one, at the single condition).
"""

from __future__ import annotations

import numpy as np

from .figures import figure_title
from .output import mode_label
from .plots import _figure_class

LEVEL_COLOURS = {1: "tab:green", 2: "tab:orange", 3: "tab:red", 4: "black", 0: "0.6"}
LEVEL_NAMES = {1: "Level 1", 2: "Level 2", 3: "Level 3", 4: "worse than 3", 0: "not graded"}


def _cloud(ax, data: dict) -> None:
    overall = data.get("overall")
    for key, m in data["modes"].items():
        ev = m["eigenvalue"][m["present"]]
        lv = overall[m["present"]] if overall is not None else np.zeros(ev.size, dtype=int)
        for code, colour in LEVEL_COLOURS.items():
            sel = lv == code
            if not sel.any():
                continue
            z = ev[sel]
            z = np.concatenate([z, np.conj(z[z.imag != 0])])
            ax.scatter(z.real, z.imag, s=2, color=colour, alpha=0.4, rasterized=True)
        ax.annotate(mode_label(key), (np.nanmedian(ev.real), np.nanmedian(np.abs(ev.imag))))
    for code, colour in LEVEL_COLOURS.items():
        if overall is not None and (overall == code).any():
            ax.scatter([], [], s=12, color=colour, label=LEVEL_NAMES[code])
    ax.axhline(0, color="0.6", lw=0.6)
    ax.axvline(0, color="0.6", lw=0.6)
    ax.set_xlabel("real part σ [1/s]")
    ax.set_ylabel("imaginary part ω [rad/s]")
    ax.set_title("roots of the samples (colour: overall Level)")
    ax.grid(True, alpha=0.3)
    if overall is not None:
        ax.legend(fontsize=7, markerscale=1.5)


LOG_SPAN = 10.0
"""A distribution whose positive values and Level bounds span more than this ratio is drawn on
a logarithmic axis (a time to double of 3e5 s beside the 4, 8 and 20 s bounds)."""


def log_axis(values: np.ndarray, bounds) -> bool:
    """True when the samples and the finite Level bounds of a panel are all positive and span
    more than :data:`LOG_SPAN` (what a linear axis would squeeze into one corner)."""
    finite = [float(b) for b in bounds or () if np.isfinite(b)]
    v = np.concatenate([values[np.isfinite(values)], finite])
    return bool(v.size) and bool((v > 0).all()) and float(v.max()) > LOG_SPAN * float(v.min())


def _cdf(ax, values: np.ndarray, title: str, xlabel: str, bounds, side: str) -> None:
    v = np.sort(values[np.isfinite(values)])
    if v.size:
        ax.step(v, np.arange(1, v.size + 1) / v.size, where="post", color="tab:blue")
    for level, b in enumerate(bounds or (), start=1):
        if np.isfinite(b):
            ax.axvline(
                b, color=LEVEL_COLOURS[level], ls="--", lw=1, label=f"Level {level} {side} {b:g}"
            )
    if log_axis(v, bounds):
        ax.set_xscale("log")
    ax.set_title(title)
    ax.set_xlabel(xlabel)
    ax.set_ylabel("fraction of samples ≤ x")
    ax.grid(True, alpha=0.3)
    if bounds:
        ax.legend(fontsize=7)
    if not v.size:
        ax.text(0.5, 0.5, "no sample has it", ha="center", transform=ax.transAxes)


def _levels(ax, result) -> None:
    from flightmech.montecarlo import LEVEL_CODES

    by = result.levels.get("overall")
    if not by:
        ax.text(0.5, 0.5, "not graded (no class and category)", ha="center", transform=ax.transAxes)
        return
    a = result.plan.axis
    if a is None or a.size == 1:
        codes = [c for c in LEVEL_CODES if by[c].probability[0] > 0]
        p = [by[c].probability[0] for c in codes]
        err = [[p[i] - by[c].low[0] for i, c in enumerate(codes)],
               [by[c].high[0] - p[i] for i, c in enumerate(codes)]]  # fmt: skip
        ax.bar([LEVEL_NAMES[c] for c in codes], p, yerr=err,
               color=[LEVEL_COLOURS[c] for c in codes])  # fmt: skip
        ax.set_title("probability of the overall Level")
    else:
        for c in LEVEL_CODES:
            pr = by[c]
            if not (pr.probability > 0).any():
                continue
            ax.plot(a.values, pr.probability, color=LEVEL_COLOURS[c], label=LEVEL_NAMES[c])
            ax.fill_between(a.values, pr.low, pr.high, color=LEVEL_COLOURS[c], alpha=0.2)
        ax.set_xlabel(f"{a.symbol} [{a.unit}]" if a.unit else a.symbol)
        ax.set_title("probability of the overall Level (95% interval)")
        ax.legend(fontsize=7)
    ax.set_ylabel("probability")
    ax.set_ylim(0, 1.05)
    ax.grid(True, alpha=0.3)


def monte_carlo_figure(result, cloud, *, title: str = ""):
    """The figure of a run (swept value 0 for the cloud and the distributions)."""
    from flightmech.montecarlo import level_bounds
    from flightmech.registry import PAIR_FIGURES

    Figure = _figure_class()
    plan = result.plan
    bounds = level_bounds(plan.aircraft_class, plan.category) if plan.aircraft_class else None
    data = cloud.data(0)
    fig = Figure(figsize=(15, 8.5), layout="constrained")
    grid = fig.add_gridspec(2, 3)
    _cloud(fig.add_subplot(grid[0, 0]), data)
    modes = data["modes"]

    def values(key, fig_key):  # the figures of an oscillation where the mode is a pair
        m = modes.get(key)
        if m is None:
            return np.zeros(0)
        where = m["present"] & ((m["eigenvalue"].imag != 0) if fig_key in PAIR_FIGURES else True)
        return m[fig_key][where]

    panels = [
        ("dutch_roll", "zeta", "dutch roll damping ζ_d", "ζ_d [-]", "dutch_roll_zeta", "≥"),
        ("dutch_roll", "omega_n", "dutch roll frequency ω_nd", "ω_nd [rad/s]",
         "dutch_roll_omega_n", "≥"),
        ("roll", "time_constant", "roll time constant T_R", "T_R [s]", "roll_time_constant", "≤"),
        ("spiral", "t_double", "spiral time to double T2", "T2 [s]", "spiral_time_to_double", ">"),
    ]  # fmt: skip
    where = [(0, 1), (0, 2), (1, 0), (1, 1)]
    for (key, fk, name, xlabel, bk, side), (i, j) in zip(panels, where, strict=True):
        b = getattr(bounds, bk) if bounds is not None else None
        _cdf(fig.add_subplot(grid[i, j]), values(key, fk), name, xlabel, b, side)
    _levels(fig.add_subplot(grid[1, 2]), result)
    at = ""
    if plan.axis is not None:
        at = f" (distributions at {plan.axis.symbol} = {plan.axis.values[0]:.6g})"
    figure_title(fig, f"{title}: {plan.sampler.total} samples{at}")
    return fig
