"""The figure of ``fm response --plot``: the input(s) and the four outputs against time.

matplotlib is imported here only, through its object-oriented API (a Figure with its own Agg
canvas: no pyplot state, no backend switching).
"""

from __future__ import annotations

import math

import numpy as np

from flightmech.timeresp import TimeResponse
from flightmech.transfer import INPUTS

from ..figures import figure_title

CONTROL_LABEL = {"delta_a": "δa", "delta_r": "δr"}
OUTPUT_LABEL = (("φ", "angle"), ("β", "angle"), ("p", "rate"), ("r", "rate"))


def response_figure(resp: TimeResponse, *, angles: str = "deg", title: str = ""):
    """A matplotlib Figure of the input and the four outputs (angles in deg or rad)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    k = 180.0 / math.pi if angles == "deg" else 1.0
    unit = (
        {"angle": "deg", "rate": "deg/s"} if angles == "deg" else {"angle": "rad", "rate": "rad/s"}
    )
    fig = Figure(figsize=(8.0, 10.0), layout="constrained")
    FigureCanvasAgg(fig)
    axes = fig.subplots(5, 1, sharex=True)
    sig = resp.signal
    moving = [j for j in range(2) if np.any(sig.values[:, j] != 0)] or [0]
    # the input from its breakpoints (exact corners and jumps), from trim at t = 0
    t_end = float(resp.t[-1])
    keep = sig.times <= t_end
    tin = np.concatenate([[0.0], sig.times[keep], [t_end]])
    for j in moving:
        uin = np.concatenate([[0.0], sig.values[keep, j], [float(sig(t_end)[j])]])
        axes[0].plot(tin, uin * k, label=CONTROL_LABEL[INPUTS[j]], color=f"C{j}")
    axes[0].set_ylabel(f"control [{unit['angle']}]")
    axes[0].legend(loc="best", fontsize="small")
    for i, (sym, kind) in enumerate(OUTPUT_LABEL):
        ax = axes[i + 1]
        ax.plot(resp.t, resp.x[i] * k, color=f"C{i + 2}")
        ax.set_ylabel(f"{sym} [{unit[kind]}]")
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.axhline(0.0, color="0.5", linewidth=0.6)
    axes[-1].set_xlabel("t [s]")
    axes[-1].set_xlim(resp.t[0], resp.t[-1])
    if title:
        figure_title(fig, title)
    return fig
