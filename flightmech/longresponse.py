"""Time response of the longitudinal axis to the elevator: step, pulse, pulse-step and doublet.

Twice: the closed form (each input a sum of shifted steps; the step response of each output
x/delta_e = N(s)/D(s) by partial fractions, N(0)/D(0) + sum_k N(s_k)/(s_k D'(s_k)) e^(s_k t) over
the four distinct non-zero roots) and the matrix-exponential solution of x' = A x + B delta_e
(:func:`flightmech.timeresp.numerical_response`, independent of the transfer functions); they
are checked to agree. The outputs are those of :data:`flightmech.longtransfer.OUTPUTS`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .errors import AnalysisError, InputError, Problem
from .facts import Record, record
from .longtransfer import OUTPUTS, UNITS, ElevatorTransferSet, elevator_transfer_functions
from .perturbation import RangeExcess, beyond_range
from .rounding import cluster_roots

SHAPES = ("step", "pulse", "pulse-step", "doublet", "custom")
"""The elevator input shapes: those of :func:`flightmech.timeresp.shaped_input`, and ``custom``
(a time history linear between breakpoints, :func:`read_elevator_csv`)."""

ELEVATOR_NAMES = ("delta_e", "de", "elevator")
"""The names of the elevator column of a custom input file."""

AGREEMENT_TOL = 1e-6
"""Largest difference between the two routes, relative to the largest |output| [-]."""


@dataclass(frozen=True)
class OutputPeak:
    """Peak (largest |x|), its time, the final (steady) value and the value at the end."""

    output: str
    unit: str
    peak: float
    t_peak: float
    final: float | None
    end: float

    def to_dict(self) -> dict:
        return Record(
            record(
                [
                    ("output", self.output),
                    ("unit", self.unit),
                    ("peak", self.peak),
                    ("t_peak_s", self.t_peak),
                    ("final", self.final),
                    ("end", self.end),
                ]
            )
        )


@dataclass(frozen=True)
class ElevatorResponse:
    """The response to one elevator input.

    Attributes
    ----------
    t : ndarray (n,) [s]
    delta_e : ndarray (n,) [rad], the input at the samples (after a jump at a sample time)
    outputs : dict of ndarray (n,), by output key [SI per :data:`UNITS`]: the closed form, or the
        numerical solution when there is none (``closed_form`` False)
    numerical : dict of ndarray, the matrix-exponential solution
    closed_form : bool
    deviation : float or None
        Largest difference between the routes relative to the largest |output|.
    shape, amplitude, width, gap : the input [-, rad, s, s] (amplitude None for ``custom``)
    steps : tuple of (time [s], size [rad]) — the jumps of the input (shifted steps)
    ramps : tuple of (time [s], change of slope [rad/s]) — the slope changes of a custom input
        (shifted ramps; empty for the shapes)
    source : str or None, the file a custom input was read from
    summaries : tuple of OutputPeak
    transfer : ElevatorTransferSet
    """

    t: np.ndarray
    delta_e: np.ndarray
    outputs: dict
    numerical: dict
    closed_form: bool
    deviation: float | None
    shape: str
    amplitude: float | None
    width: float | None
    gap: float | None
    steps: tuple[tuple[float, float], ...]
    summaries: tuple[OutputPeak, ...]
    transfer: ElevatorTransferSet
    ramps: tuple[tuple[float, float], ...] = ()
    source: str | None = None
    beyond: tuple[RangeExcess, ...] = ()
    """The outputs that leave the small-perturbation range (|alpha| beyond 15 deg, |theta|
    beyond 60 deg: :func:`flightmech.perturbation.beyond_range`), empty inside it."""

    def to_dict(self) -> dict:
        return Record(
            record(
                [
                    ("input", {"shape": self.shape, "amplitude_rad": self.amplitude}),
                    ("width_s", self.width),
                    ("gap_s", self.gap),
                    ("steps", [{"t_s": t, "size_rad": a} for t, a in self.steps]),
                    ("ramps", [{"t_s": t, "slope_rad_s": a} for t, a in self.ramps] or None),
                    ("source", self.source),
                    ("closed_form", self.closed_form),
                    ("deviation", self.deviation),
                    ("summaries", [s.to_dict() for s in self.summaries]),
                    ("beyond_range", list(self.beyond)),
                ]
            )
        )


def _events(signal) -> tuple[tuple[tuple[float, float], ...], tuple[tuple[float, float], ...]]:
    """The jumps (time, size) and the slope changes (time, change) of the elevator column
    (:meth:`flightmech.timeresp.InputSignal.events`, the one decomposition of an input)."""
    ut, jumps, slopes = signal.events()
    steps = tuple((float(t), float(j)) for t, j in zip(ut, jumps[:, 0], strict=True) if j != 0)
    ramps = tuple((float(t), float(r)) for t, r in zip(ut, slopes[:, 0], strict=True) if r != 0)
    return steps, ramps


def _distinct(roots, rel: float = 1e-6) -> bool:
    scale = max(float(np.max(np.abs(roots))), 1e-300)
    if np.any(np.abs(roots) <= rel * scale):
        return False
    d = np.abs(roots[:, None] - roots[None, :]) + np.eye(len(roots)) * scale
    return bool(np.all(d > rel * scale))


def _partial_fractions(ts: ElevatorTransferSet):
    """(the roots s_k, output -> (G0, r_k)) of the step responses y(t) = G0 + sum_k r_k e^(s_k t),
    r_k = N(s_k)/(s_k D'(s_k)); None without distinct, non-zero roots."""
    den = np.array(ts.denominator)
    roots = cluster_roots(np.roots(den))  # a repeated root: exactly equal, not distinct
    if not _distinct(roots):
        return None
    dder = np.polyder(den)
    terms = {}
    for f in ts.functions:
        num = np.array(f.numerator)
        res = np.polyval(num, roots) / (roots * np.polyval(dder, roots))
        terms[f.output] = (num[-1] / den[-1], res)
    return roots, terms


def step_responses(ts: ElevatorTransferSet, t) -> dict[str, np.ndarray] | None:
    """Unit step responses of every output by partial fractions; None without distinct,
    non-zero roots."""
    found = _partial_fractions(ts)
    if found is None:
        return None
    roots, terms = found
    e = np.exp(np.outer(np.asarray(t, dtype=float), roots))
    return {out: g0 + np.real(e @ res) for out, (g0, res) in terms.items()}


def ramp_responses(ts: ElevatorTransferSet, t) -> dict[str, np.ndarray] | None:
    """Unit ramp responses (the integral of the step response): with the step response
    y(t) = G0 + sum_k r_k e^(s_k t), the ramp response is G0 t + sum_k r_k (e^(s_k t) - 1)/s_k;
    None without distinct, non-zero roots."""
    found = _partial_fractions(ts)
    if found is None:
        return None
    roots, terms = found
    t = np.asarray(t, dtype=float)
    e = np.exp(np.outer(t, roots)) - 1.0
    return {out: g0 * t + np.real(e @ (res / roots)) for out, (g0, res) in terms.items()}


def _closed(ts, steps, t, ramps=()) -> dict[str, np.ndarray] | None:
    """The superposition of the shifted unit steps and ramps of the input."""
    total = {k: np.zeros_like(t) for k in OUTPUTS}
    for events, unit_response in ((steps, step_responses), (ramps, ramp_responses)):
        for t0, size in events:
            tau = t - t0
            on = tau >= 0
            unit = unit_response(ts, np.where(on, tau, 0.0))
            if unit is None:
                return None
            for k in OUTPUTS:
                total[k] += size * np.where(on, unit[k], 0.0)
    return total


def _numerical(d, signal, t) -> dict[str, np.ndarray]:
    from .timeresp import numerical_response

    A = np.asarray(d.state_matrix(), dtype=float)
    Be = np.asarray(d.input_matrix(), dtype=float)
    B2 = np.concatenate([Be, np.zeros_like(Be)], axis=1)  # the signal's first column is delta_e
    X = numerical_response(A, B2, signal, t)
    de = np.asarray(signal(t)[0], dtype=float)  # the input at every sample, in one call
    alpha_dot = A[1] @ X + Be[1, 0] * de
    out = dict(zip(("u", "alpha", "q", "theta"), (X[0], X[1], X[2], X[3]), strict=True))
    out["gamma"] = out["theta"] - out["alpha"]
    out["n_z"] = (float(d.V) / float(d.g)) * (out["q"] - alpha_dot)
    return out, de


def elevator_response(
    d,
    *,
    shape: str = "step",
    amplitude: float = np.radians(1.0),
    width: float | None = None,
    gap: float | None = None,
    duration: float = 60.0,
    dt: float = 0.05,
    signal=None,
) -> ElevatorResponse:
    """The response to an elevator input at one condition (scalar derivatives ``d``).

    ``shape="custom"`` takes ``signal``, a :class:`flightmech.timeresp.InputSignal` whose first
    column is delta_e [rad] (:func:`read_elevator_csv`); the closed form is then the sum of
    shifted steps and ramps.

    Raises
    ------
    InputError
        A bad shape, width, gap, duration or dt (the problem names the parameter).
    AnalysisError
        The two routes disagree.
    """
    from .timeresp import shaped_input, time_grid

    if shape not in SHAPES:
        raise InputError(
            Problem(
                f"unknown shape for the elevator (expected one of {', '.join(SHAPES)}, got "
                f"{shape!r})",
                "shape",
                kind="parameter",
            )
        )
    if shape == "custom":
        signal = _custom_checked(signal, amplitude, width, gap)
        amplitude = None
    else:
        signal = shaped_input(shape, "delta_a", amplitude, width=width, gap=gap)
    t = time_grid(float(duration), float(dt))
    ts = elevator_transfer_functions(d)
    steps, ramps = _events(signal)
    numerical, de = _numerical(d, signal, t)
    closed = _closed(ts, steps, t, ramps)
    deviation = None
    if closed is not None:
        scale = max(max(float(np.max(np.abs(v))) for v in numerical.values()), 1e-300)
        deviation = max(float(np.max(np.abs(closed[k] - numerical[k]))) for k in OUTPUTS) / scale
        if deviation > AGREEMENT_TOL:
            raise AnalysisError(
                f"elevator response: closed form and matrix exponential disagree (relative "
                f"{deviation:.3g}, expected <= {AGREEMENT_TOL:g})"
            )
    outputs = closed if closed is not None else numerical
    final_input = float(signal(1e300)[0]) if len(signal.times) else 0.0
    summaries = tuple(_summary(k, t, outputs[k], ts, final_input) for k in OUTPUTS)
    return ElevatorResponse(
        t=t,
        delta_e=de,
        outputs=outputs,
        numerical=numerical,
        closed_form=closed is not None,
        deviation=deviation,
        shape=shape,
        amplitude=None if amplitude is None else float(amplitude),
        width=None if width is None else float(width),
        gap=None if gap is None else float(gap),
        steps=steps,
        summaries=summaries,
        transfer=ts,
        ramps=ramps,
        source=signal.source,
        beyond=beyond_range(OUTPUTS, outputs, t),
    )


def _custom_checked(signal, amplitude, width, gap):
    """The custom signal, or the problems of the parameters that do not go with it."""
    problems = []
    if signal is None:
        problems.append(
            Problem(
                "a custom elevator input needs its time history (expected signal, e.g. "
                "read_elevator_csv(path), got none)",
                "signal",
                kind="parameter",
            )
        )
    for name, v in (("width", width), ("gap", gap)):
        if v is not None:
            problems.append(
                Problem(f"has no meaning with a custom input (expected none, got {v!r})", name,
                        kind="parameter")
            )  # fmt: skip
    if problems:
        raise InputError(problems)
    return signal


def read_elevator_csv(path) -> object:
    """A custom elevator input from a CSV file: the time first, then the elevator
    (``t_s, delta_e_deg`` or ``time [s], elevator [deg]``; names t/time and
    delta_e/de/elevator, any time and angle unit, as ``name_unit``, ``name [unit]`` or
    ``name (unit)``); lines starting with ``#`` and blank lines skipped; linear between rows, a
    time repeated on two rows a jump (as :func:`flightmech.timeresp.read_input_csv`).

    Returns an :class:`flightmech.timeresp.InputSignal` with delta_e in its first column.

    Raises
    ------
    InputError
        Missing file, a bad header, non-numeric cells, negative or decreasing times, too many
        rows; each problem names the file and line.
    """
    from . import timeresp as T
    from . import units as U

    name = str(path)
    rows = T._csv_rows(path)
    hline, header = rows[0]
    problems = []
    factors = []
    for k, cell in enumerate(header):
        got = _elevator_column(k, cell, U)
        if isinstance(got, str):
            problems.append(Problem(got, file=name, line=hline, column=k + 1))
        else:
            factors.append(got)
    if not problems and len(header) != 2:
        problems.append(
            Problem(
                f"expected two columns, the time and the elevator (got {len(header)})",
                file=name,
                line=hline,
            )
        )
    if problems:
        raise InputError(problems)
    if len(rows) - 1 > T.MAX_BREAKPOINTS:
        raise InputError(
            Problem(
                f"too many rows (expected at most {T.MAX_BREAKPOINTS}, got {len(rows) - 1})",
                file=name,
            )
        )
    times, values, lines = [], [], []
    for line, r in rows[1:]:
        got = _elevator_row(r, factors)
        if isinstance(got, str):
            problems.append(Problem(got, file=name, line=line))
        else:
            times.append(got[0])
            values.append((got[1], 0.0))
            lines.append(line)
    if problems:
        raise InputError(problems[:20])
    if not times:
        raise InputError(Problem("no data rows (expected at least one)", file=name))
    tt = np.array(times)
    T._check_times(tt, lines, name)
    return T.custom_input(tt, np.array(values), source=name)


def _elevator_column(k: int, cell: str, U) -> float | str:
    """The factor to SI of a header cell (time first, then the elevator), or its problem."""
    text = cell.strip().lstrip("\ufeff")
    nm, unit = text, None
    for o, c in (("[", "]"), ("(", ")")):
        if text.endswith(c) and o in text:
            i = text.rindex(o)
            nm, unit = text[:i].strip(), text[i + 1 : -1].strip()
            break
    else:
        for n in sorted((*ELEVATOR_NAMES, "t", "time"), key=len, reverse=True):
            if text.lower().startswith(n + "_"):
                nm, unit = text[: len(n)], text[len(n) + 1 :]
                break
    key = nm.lower()
    if k == 0 and key not in ("t", "time"):
        return f"the first column must be the time (expected t or time, got {cell!r})"
    if k > 0 and key not in ELEVATOR_NAMES:
        return f"unknown column (expected delta_e, de or elevator with a unit, got {cell!r})"
    kind, want = ("time", U.TIME) if k == 0 else ("angle", U.ANGLE)
    if not unit:
        example = "s" if k == 0 else "deg"
        return f"column {cell!r} has no unit (expected e.g. {nm}_{example} or {nm} [{example}])"
    try:
        factor, dim = U.unit_factor(unit)
    except InputError as exc:
        return f"column {cell!r}: {exc.problems[0].message}"
    if dim != want:
        return f"column {cell!r}: wrong unit (expected {kind} [{want.si_unit}], got {unit!r})"
    return factor


def _elevator_row(cells, factors) -> tuple[float, float] | str:
    if len(cells) != len(factors):
        return f"expected {len(factors)} values, got {len(cells)}"
    out = []
    for cell, f in zip(cells, factors, strict=True):
        try:
            x = float(cell)
        except ValueError:
            return f"not a number (got {cell.strip()!r})"
        if not math.isfinite(x):
            return f"not a finite number (got {cell.strip()!r})"
        out.append(x * f)
    return out[0], out[1]


def _summary(k, t, y, ts, final_input) -> OutputPeak:
    i = int(np.argmax(np.abs(y)))
    gain = ts.tf(k).gain
    stable = all(np.real(np.roots(ts.denominator)) < 0)
    final = gain * final_input if stable else None
    return OutputPeak(k, UNITS[k], float(y[i]), float(t[i]), final, float(y[-1]))


def longitudinal_response(aircraft, condition=None, **kwargs) -> ElevatorResponse:
    """The response to an elevator input (public API): ``shape`` (step, pulse, pulse-step,
    doublet, custom), ``amplitude`` [rad], ``width``, ``gap``, ``duration``, ``dt`` [s], and for
    ``custom`` the ``signal`` (:func:`read_elevator_csv`).

    Examples
    --------
    >>> import flightmech as fm, math
    >>> r = fm.longitudinal_response(fm.load("nt33a.yaml"), amplitude=math.radians(-1))
    >>> r.closed_form, round(math.degrees(r.summaries[2].final), 3)
    (True, 3.102)
    """
    from .longitudinal import derivatives

    return elevator_response(derivatives(aircraft, condition), **kwargs)
