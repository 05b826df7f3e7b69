"""The figure of ``fm tf --bode``: magnitude [dB] and phase [deg] of every transfer function.

One row of panels per output (phi, beta, p, r), magnitude on the left and phase on the right,
one line per input (delta_a, delta_r), against w [rad/s] on a log axis; the dutch-roll natural
frequency and the roll (and spiral) corner frequencies are marked. matplotlib is imported here
only, through its object-oriented API (a Figure with its own Agg canvas, no pyplot state).
"""

from __future__ import annotations

import numpy as np

from flightmech.frequency import FrequencyResponse

from .commands import tf_elevator
from .commands.tf_render import GAIN_UNIT as LATERAL_GAIN_UNIT
from .commands.tf_render import SYMBOL as LATERAL_SYMBOL
from .figures import figure_title, log_minor_ticks, power_of_ten_labels

SYMBOL = {**LATERAL_SYMBOL, **tf_elevator.SYMBOL, "delta_e": "δe"}
GAIN_UNIT = {**LATERAL_GAIN_UNIT, **tf_elevator.GAIN_UNIT}
INPUT_COLOURS = {"delta_a": "tab:blue", "delta_r": "tab:red", "delta_e": "tab:blue"}
MARKS = (
    ("dutch_roll_omega_n", "ω_nd", "tab:purple"),
    ("roll_omega", "1/τ_R", "tab:green"),
    ("spiral_omega", "|σ_s|", "tab:olive"),
    ("short_period_omega_n", "ω_sp", "tab:purple"),
    ("phugoid_omega_n", "ω_ph", "tab:green"),
)
"""(FrequencyResponse attribute, label, colour) of the marked frequencies."""


def marks(fr: FrequencyResponse) -> list[tuple[str, float, str]]:
    """(label, w [rad/s], colour) of the mode frequencies inside the plotted range."""
    lo, hi = float(np.min(fr.omega)), float(np.max(fr.omega))
    out = []
    for attr, label, colour in MARKS:
        w = getattr(fr, attr)
        if w is not None and lo <= w <= hi:
            out.append((f"{label} = {w:.3g} rad/s", w, colour))
    return out


def _phase_ticks(ax, phase: np.ndarray) -> None:
    """Phase ticks at multiples of 90 deg (45 when the span is small)."""
    finite = phase[np.isfinite(phase)]
    if not finite.size:
        return
    lo, hi = float(finite.min()), float(finite.max())
    step = 90.0 if hi - lo > 180 else 45.0
    ticks = np.arange(np.floor(lo / step) * step, np.ceil(hi / step) * step + step / 2, step)
    if ticks.size <= 12:
        ax.set_yticks(ticks)


def bode_figure(fr: FrequencyResponse, *, title: str = ""):
    """A matplotlib Figure: a row per output, magnitude [dB] and phase [deg] against w."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(11.0, 11.0), layout="constrained")
    FigureCanvasAgg(fig)
    axes = fig.subplots(len(fr.outputs), 2, sharex=True)
    w = fr.omega
    live = [j for j, u in enumerate(fr.inputs) if np.any(fr.values[:, :, j] != 0)]
    marked = marks(fr)
    for i, o in enumerate(fr.outputs):
        ax_m, ax_p = axes[i]
        for j in live:
            u = fr.inputs[j]
            label = f"{SYMBOL[o]}/{SYMBOL[u]}"
            colour = INPUT_COLOURS[u]
            ax_m.semilogx(w, fr.magnitude_db[:, i, j], color=colour, lw=1.4, label=label)
            ax_p.semilogx(w, fr.phase_deg[:, i, j], color=colour, lw=1.4, label=label)
        _phase_ticks(ax_p, fr.phase_deg[:, i, live] if live else np.zeros(0))
        unit = GAIN_UNIT[o]
        ax_m.set_ylabel(f"|{SYMBOL[o]}/δ| [dB re 1 {unit}]")
        ax_p.set_ylabel(f"∠ {SYMBOL[o]}/δ [deg]")
        for ax in (ax_m, ax_p):
            ax.grid(True, which="major", alpha=0.3)
            for _label, wm, colour in marked:
                ax.axvline(wm, color=colour, ls="--", lw=0.9)
            ax.set_xscale("log")
            if live:
                ax.legend(loc="lower left", fontsize=8)
            else:
                ax.text(0.5, 0.5, "no control derivatives: every G is 0", ha="center",
                        va="center", transform=ax.transAxes, color="0.4")  # fmt: skip
    if marked:  # the marks named once, in a legend of their own under the panels
        from matplotlib.lines import Line2D

        handles = [Line2D([], [], color=c, ls="--", lw=0.9) for _l, _w, c in marked]
        fig.legend(handles, [lab for lab, _w, _c in marked], loc="outside lower center",
                   ncols=len(marked), fontsize=9, frameon=False)  # fmt: skip
    for ax in axes[-1]:
        ax.set_xlabel("ω [rad/s]")
        ax.set_xlim(float(w.min()), float(w.max()))
    for ax in axes.flat:  # the limits are final (shared x)
        log_minor_ticks(ax, "x", grid_alpha=0.3)
        power_of_ten_labels(ax.xaxis)
    axes[0, 0].set_title("magnitude")
    axes[0, 1].set_title("phase (continuous across resonances)")
    if title:
        figure_title(fig, title)
    return fig
