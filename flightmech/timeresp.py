"""Time responses of phi, beta, p, r to aileron and rudder inputs, in closed form and numerically.

A unit step of control j gives, for each output x (x(0) = 0, roots a spiral, b roll, u +- iv
dutch roll)::

    x(t) = P + A e^{at} + B e^{bt} + K e^{ut} sin(vt + psi),     P + A + B + K sin(psi) = 0
    P = N3 / (a b (u^2 + v^2))
    A = N(a) / (a (a - b) ((a - u)^2 + v^2)),  B = N(b) / (b (b - a) ((b - u)^2 + v^2))
    K e^{i psi} = N(z) / (v z (z - a)(z - b)),  z = u + iv

(docs/model.md §5: the note prints the last term as K e^{ut}[sin(vt + psi) - sin(psi)] and the
quadratic as (s + u)^2 + v^2; both are misprints, correction 10). These forms need the standard
root pattern of :func:`flightmech.modal.name_roots` with distinct roots and a, b != 0; for any
other pattern of distinct non-zero roots the general residues r_k = N(s_k) / (s_k D'(s_k)) are
used, x(t) = N3/A4 + Re sum_k r_k e^{s_k t}; with a repeated root (closer than
:data:`SEPARATION_TOL` max|s|) or a root at or near the origin (|s| <= :data:`ORIGIN_TOL` max|s|,
e.g. a neutral spiral) there is no closed form and only the numerical solution is given (the
result says which root and why). No final value is given unless every root decays (a neutral root,
in the sense of :mod:`flightmech.modal`, does not).

Shapes other than a step are superpositions of shifted steps on the closed-form route (the note's
inputs B, C, D); a piecewise-linear custom input adds shifted ramps, whose response is the
integral of the step response (P t + A (e^{at} - 1)/a + ...). Independently, the same response
is computed by exact matrix-exponential propagation of X' = A X + B U (an augmented exponential,
exact for inputs linear between breakpoints), and the two are compared: they must agree to
:data:`AGREEMENT_TOLERANCE` relative.

Everything is SI inside: time [s], angles [rad], rates [rad/s]; the step coefficients are
dimensionless ratios (rad/rad, (rad/s)/rad), the same numbers per +1 deg in deg and deg/s.

References
----------
note 001 §7 ("Resposta aos controles": Laplace inversion of N(s)/(s D(s)), the partial fractions,
the Mirage inputs A-D and coefficient tables); docs/model.md §5, case R6 and correction 10.
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .errors import InputError, Problem
from .transfer import INPUTS, OUTPUTS, TransferSet

AGREEMENT_TOLERANCE = 1e-6
"""Largest admitted difference between the closed-form and the numerical time series, relative
to the peak magnitude of each output channel."""

SHAPES = ("step", "pulse", "pulse-step", "doublet", "custom")
"""Input shapes: step (note's A), pulse (B), pulse-step (C: pulse, gap, opposite step),
doublet (D: pulse, gap, opposite pulse of the same width), custom (a time history)."""

MAX_SAMPLES = 2_000_000
"""Largest number of time samples of one response (memory guard)."""

MAX_BREAKPOINTS = 10_000
"""Largest number of breakpoints of a custom input (the closed-form route costs one shifted
step or ramp response per breakpoint)."""

_CONTROL_NAMES = {
    "delta_a": "delta_a",
    "da": "delta_a",
    "aileron": "delta_a",
    "delta_r": "delta_r",
    "dr": "delta_r",
    "rudder": "delta_r",
}
_TIME_NAMES = ("t", "time")


# ------------------------------------------------------------------------------------------------
# Step coefficients
# ------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class StepCoefficients:
    """Partial-fraction coefficients of the eight unit-step responses.

    Attributes
    ----------
    form : str
        ``"note"`` (the closed form of note 001 §7 / docs/model.md §5: P, A, B, K, psi) or
        ``"residues"`` (general residues, any pattern of distinct non-zero roots).
    roots : numpy.ndarray
        The roots s_k of D(s) the residues refer to [1/s]; for ``"note"`` (a, b, z, conj(z)).
    P : numpy.ndarray
        (4, 2) final value per unit step = static gain N3/A4 [rad/rad, (rad/s)/rad].
    residues : numpy.ndarray
        (4, 2, 4) complex r_k of N(s)/(s D(s)) at s_k: x(t) = P + Re sum_k r_k e^{s_k t}.
    A, B, K, psi : numpy.ndarray or None
        (4, 2) coefficients of e^{at}, e^{bt}, K e^{ut} sin(vt + psi) (K >= 0, psi [rad] in
        (-pi, pi]); None unless ``form == "note"``.
    spiral, roll : float or None
        a, b [1/s] (``"note"`` only).
    dutch_roll : complex or None
        z = u + iv, v > 0 [1/s] (``"note"`` only).
    description : str
        Which form and why.
    """

    form: str
    roots: np.ndarray
    P: np.ndarray
    residues: np.ndarray
    A: np.ndarray | None = None
    B: np.ndarray | None = None
    K: np.ndarray | None = None
    psi: np.ndarray | None = None
    spiral: float | None = None
    roll: float | None = None
    dutch_roll: complex | None = None
    description: str = ""


SEPARATION_TOL = 1e-7
"""Two roots closer than this times max|s| count as repeated for the closed form [-]."""

ORIGIN_TOL = 1e-9
"""A root with |s| at most this times max|s| is too near the origin for the closed form [-].

The partial-fraction coefficients grow as 1/|s| (P = N3/(a b omega^2) and A ~ -P for a spiral
root a -> 0), and their sum cancels back to the response: the rounding left is about
1e-17 max|s|/|s| relative (measured: 1e-9 at |s| = 6e-9 max|s|, 1.5e-6 at 6e-12). At 1e-9 it is
about 1e-8, two decades inside :data:`AGREEMENT_TOLERANCE`; below it only the matrix exponential
is used. This covers the neutral spiral of :mod:`flightmech.modal` (``NEUTRAL_TOL`` = 1e-10)."""


def _separated(roots: np.ndarray, rel: float = SEPARATION_TOL) -> bool:
    """True when the roots are pairwise distinct and none is near the origin (relative tests)."""
    return not _why_no_closed_form(roots, rel)


def _why_no_closed_form(roots: np.ndarray, rel: float = SEPARATION_TOL) -> str:
    """Why the partial fractions do not apply to ``roots`` ("" when they do)."""
    roots = np.asarray(roots, dtype=complex)
    scale = max(float(np.max(np.abs(roots))), 1e-300)
    near = np.abs(roots) <= ORIGIN_TOL * scale
    if np.any(near):
        z = complex(roots[np.argmax(near)])
        return (
            f"a root at or near the origin ({_root_text(z)} 1/s, |s| <= {ORIGIN_TOL:g} max|s|: "
            "the partial-fraction terms, of size 1/|s|, would cancel to more than the check's "
            "tolerance)"
        )
    diff = np.abs(roots[:, None] - roots[None, :]) + np.eye(len(roots)) * scale
    if np.any(diff <= rel * scale):
        i, j = np.unravel_index(int(np.argmin(diff)), diff.shape)
        return (
            f"a repeated root ({_root_text(complex(roots[i]))} and {_root_text(complex(roots[j]))}"
            f" 1/s, closer than {rel:g} max|s|)"
        )
    return ""


def _root_text(z: complex) -> str:
    if abs(z.imag) > 0:
        return f"{z.real:.5g} {'+' if z.imag > 0 else '-'} {abs(z.imag):.5g}i"
    return f"{z.real:.5g}"


def step_coefficients(ts: TransferSet) -> StepCoefficients | None:
    """Partial-fraction coefficients of the unit-step responses of all eight transfer functions.

    Parameters
    ----------
    ts : TransferSet
        From :func:`flightmech.transfer.transfer_functions`.

    Returns
    -------
    StepCoefficients or None
        The note's form when the root pattern is standard with distinct roots and a, b != 0;
        general residues for any other set of distinct non-zero roots; None when a root is
        repeated or at (or within :data:`ORIGIN_TOL` of) the origin (no closed form; use the
        numerical solution).

    References
    ----------
    note 001 §7 (P, A, B, K, psi); docs/model.md §5 (the correct form).
    """
    num = ts.numerators  # (4, 2, 4)
    den = ts.denominator
    pat = ts.pattern
    roots = np.asarray(ts.roots, dtype=complex)
    if not _separated(roots):
        return None
    N = lambda s: (  # noqa: E731 - N(s) for all eight numerators at once
        ((num[..., 0] * s + num[..., 1]) * s + num[..., 2]) * s + num[..., 3]
    )
    if getattr(pat, "kind", None) == "repeated":
        return None
    if getattr(pat, "kind", None) == "standard":
        a, b = complex(pat.spiral).real, complex(pat.roll).real
        z = complex(pat.dutch_roll)
        u, v = z.real, z.imag
        if v > 0 and _separated(np.array([a, b, z, z.conjugate()])):
            P = num[..., 3] / (
                a * b * (u * u + v * v)
            )  # docs/model.md §5, P = N3 / (a b (u^2+v^2))
            A = N(a) / (a * (a - b) * ((a - u) ** 2 + v * v))  # A = N(a) / (a (a-b) ((a-u)^2+v^2))
            B = N(b) / (b * (b - a) * ((b - u) ** 2 + v * v))  # B = N(b) / (b (b-a) ((b-u)^2+v^2))
            Kc = N(z) / (v * z * (z - a) * (z - b))  # K e^{i psi} = N(z) / (v z (z-a)(z-b))
            K, psi = np.abs(Kc), np.angle(Kc)
            rz = Kc / 2j  # K e^{ut} sin(vt + psi) = 2 Re[(K e^{i psi} / 2i) e^{zt}]
            res = np.stack([A + 0j, B + 0j, rz, np.conj(rz)], axis=-1)
            return StepCoefficients(
                form="note",
                roots=np.array([a, b, z, z.conjugate()]),
                P=P,
                residues=res,
                A=A,
                B=B,
                K=K,
                psi=psi,
                spiral=a,
                roll=b,
                dutch_roll=z,
                description=(
                    "closed form of note 001 §7 (docs/model.md §5): "
                    "x = P + A e^(at) + B e^(bt) + K e^(ut) sin(vt + psi)"
                ),
            )
    dD = np.polyder(den)
    res = np.stack([N(s) / (s * np.polyval(dD, s)) for s in roots], axis=-1)  # r_k = N/(s D')
    P = num[..., 3] / den[4]
    return StepCoefficients(
        form="residues",
        roots=roots,
        P=P,
        residues=res,
        description=(
            "general residues (root pattern: "
            + str(getattr(pat, "description", getattr(pat, "kind", "?")))
            + "): x = P + Re sum r_k e^(s_k t); the note's P, A, B, K, psi need two real roots "
            "and one complex pair"
        ),
    )


def step_response(ts: TransferSet, t, coefficients: StepCoefficients | None = None) -> np.ndarray:
    """Unit-step responses of all eight transfer functions, in closed form.

    Parameters
    ----------
    ts : TransferSet
    t : array_like
        Times [s] (any shape (n,)); negative times give 0.
    coefficients : StepCoefficients, optional
        Precomputed :func:`step_coefficients` (saves their evaluation in a loop).

    Returns
    -------
    numpy.ndarray
        (4, 2, n): output (phi, beta, p, r) x input (delta_a, delta_r) x time, per unit step
        [rad/rad, (rad/s)/rad].

    Raises
    ------
    ArithmeticError
        (:class:`~flightmech.errors.AnalysisError`) when there is no closed form (repeated root
        or a root at the origin).

    References
    ----------
    note 001 §7; docs/model.md §5.
    """
    c = coefficients if coefficients is not None else step_coefficients(ts)
    if c is None:
        from .errors import AnalysisError

        raise AnalysisError(
            "no closed-form step response: a root of D(s) is repeated or at the origin "
            "(use numerical_response)"
        )
    return _step_eval(c, np.asarray(t, dtype=float))


def _step_eval(c: StepCoefficients, t: np.ndarray) -> np.ndarray:
    """(4, 2, n) unit-step responses at times t (0 for t < 0): lean, one matrix product."""
    tau = np.maximum(t, 0.0)
    if c.form == "note":
        a, b, z = c.spiral, c.roll, c.dutch_roll
        eu = np.exp(z.real * tau)
        vt = z.imag * tau
        basis = np.stack(
            [np.ones_like(tau), np.exp(a * tau), np.exp(b * tau), eu * np.sin(vt), eu * np.cos(vt)]
        )  # (5, n)
        # K sin(vt + psi) = K cos(psi) sin(vt) + K sin(psi) cos(vt)
        coef = np.stack([c.P, c.A, c.B, c.K * np.cos(c.psi), c.K * np.sin(c.psi)], axis=-1)
        out = coef @ basis  # note 001 §7: x = P + A e^(at) + B e^(bt) + K e^(ut) sin(vt + psi)
    else:
        E = np.exp(np.multiply.outer(c.roots, tau))  # (4 roots, n)
        out = c.P[..., None] + np.real(c.residues @ E)  # x = P + Re sum r_k e^(s_k t)
    # x(0) = 0 exactly (P + A + B + K sin(psi) = 0, docs/model.md §5); rounding would leave ~1e-16 P
    return np.where(t > 0, out, 0.0)


def _ramp_eval(c: StepCoefficients, t: np.ndarray) -> np.ndarray:
    """(4, 2, n) unit-ramp responses (integral of the step response; 0 for t < 0)."""
    tau = np.maximum(t, 0.0)
    s = c.roots
    # integral of P + sum r_k e^(s_k tau): P tau + sum r_k (e^(s_k tau) - 1) / s_k
    E = np.expm1(np.multiply.outer(s, tau)) / s[:, None]
    out = c.P[..., None] * tau + np.real(c.residues @ E)
    if np.any(t < 0):
        out = np.where(t >= 0, out, 0.0)
    return out


# ------------------------------------------------------------------------------------------------
# Inputs
# ------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class InputSignal:
    """A control history U(t) = (delta_a, delta_r), linear between breakpoints, with jumps.

    The aircraft is at trim before t = 0 (U = 0). The first value applies from t = 0 (a jump at
    0 when non-zero), the last one is held after the last time; a time listed twice marks a jump.

    Attributes
    ----------
    times : numpy.ndarray
        Breakpoint times, non-decreasing, >= 0 [s].
    values : numpy.ndarray
        (m, 2) control values at the breakpoints [rad].
    shape : str
        One of :data:`SHAPES`.
    description : str
        Human-readable description.
    """

    times: np.ndarray
    values: np.ndarray
    shape: str = "custom"
    description: str = ""

    def __post_init__(self):
        t = np.asarray(self.times, dtype=float)
        v = np.asarray(self.values, dtype=float).reshape(len(t), 2)
        if t.size == 0:
            raise InputError(Problem("an input needs at least one breakpoint", "times"))
        if not (np.all(np.isfinite(t)) and np.all(np.isfinite(v))):
            raise InputError(Problem("times and values must be finite numbers", "times"))
        if t[0] < 0 or np.any(np.diff(t) < 0):
            raise InputError(
                Problem("times must be >= 0 and non-decreasing (expected t0 <= t1 <= ...)", "times")
            )
        if t[0] > 0:  # the first value holds from t = 0
            t = np.concatenate([[0.0], t])
            v = np.concatenate([v[:1], v])
        object.__setattr__(self, "times", t)
        object.__setattr__(self, "values", v)

    @property
    def controls(self) -> tuple[str, ...]:
        """The controls that move (names of :data:`INPUTS`)."""
        return tuple(n for j, n in enumerate(INPUTS) if np.any(self.values[:, j] != 0))

    def events(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Decomposition into shifted steps and ramps.

        Returns
        -------
        times : numpy.ndarray
            (k,) distinct event times [s].
        jumps : numpy.ndarray
            (k, 2) step sizes at those times [rad].
        slopes : numpy.ndarray
            (k, 2) changes of slope at those times [rad/s].
        """
        t, v = self.times, self.values
        ut, first = np.unique(t, return_index=True)
        last = np.r_[first[1:] - 1, len(t) - 1]
        after = v[last]  # value just after each distinct time
        before = np.vstack([np.zeros((1, 2)), v[first[1:]]])  # left limit (trim before t = 0)
        jumps = after - before
        seg = np.zeros((len(ut) + 1, 2))  # slope of the segment starting at each time
        h = np.diff(ut)
        seg[1:-1] = (v[first[1:]] - after[:-1]) / h[:, None]
        slopes = seg[1:] - seg[:-1]
        return ut, jumps, slopes

    def steps(self) -> list[tuple[float, np.ndarray]]:
        """The non-zero shifted steps (time [s], sizes (2,) [rad])."""
        ut, jumps, _ = self.events()
        return [(float(ti), j) for ti, j in zip(ut, jumps, strict=True) if np.any(j != 0)]

    @property
    def piecewise_constant(self) -> bool:
        """True when the input is a sum of steps (no ramps)."""
        _, _, slopes = self.events()
        return not np.any(slopes != 0)

    def __call__(self, t) -> np.ndarray:
        """U(t), right-continuous, shape (2, n) [rad]; 0 for t < 0."""
        t = np.asarray(t, dtype=float)
        ut, jumps, slopes = self.events()
        level = np.cumsum(jumps, axis=0)  # value just after each event time, before ramps
        slope = np.cumsum(slopes, axis=0)  # slope after each event time
        # value just after event k: sum of jumps + integral of the slopes up to ut[k]
        ramp = np.zeros_like(level)
        if len(ut) > 1:
            ramp[1:] = np.cumsum(slope[:-1] * np.diff(ut)[:, None], axis=0)
        after = level + ramp
        k = np.searchsorted(ut, t, side="right") - 1
        kk = np.maximum(k, 0)
        out = after[kk] + slope[kk] * (t - ut[kk])[..., None]
        out = np.where((k >= 0)[..., None], out, 0.0)
        return np.moveaxis(out, -1, 0)

    @property
    def final_slope(self) -> np.ndarray:
        """Slope after the last breakpoint (always 0: the last value is held) [rad/s]."""
        return np.zeros(2)

    @property
    def final_value(self) -> np.ndarray:
        """U after the last breakpoint [rad]."""
        return self.values[-1].copy()


def _control_index(control: str) -> int:
    name = _CONTROL_NAMES.get(str(control).strip().lower())
    if name is None:
        raise InputError(
            Problem(
                f"unknown control (expected delta_a/aileron or delta_r/rudder, got {control!r})",
                "input",
            )
        )
    return INPUTS.index(name)


def shaped_input(
    shape: str,
    control: str,
    amplitude: float,
    *,
    width: float | None = None,
    gap: float = 0.0,
) -> InputSignal:
    """One of the note's input shapes on one control.

    Parameters
    ----------
    shape : str
        ``step`` (input A of note 001 §7: amplitude from t = 0), ``pulse`` (B: amplitude for
        ``width``, then 0), ``pulse-step`` (C: amplitude for ``width``, 0 for ``gap``, then a step
        to -amplitude), ``doublet`` (D: as C but the last part a pulse of -amplitude of the same
        ``width``).
    control : str
        ``delta_a`` (``aileron``) or ``delta_r`` (``rudder``).
    amplitude : float
        [rad]; the note's Mirage plots use -0.1 deg.
    width : float, optional
        Pulse width [s], required for every shape but ``step``.
    gap : float
        Time at zero between the two parts of ``pulse-step`` and ``doublet`` [s].

    Returns
    -------
    InputSignal

    Raises
    ------
    InputError
        Unknown shape or control, missing or non-positive width, negative gap, a width or gap
        given to a shape that has none.

    References
    ----------
    note 001 §7, inputs A-D of the Mirage; docs/reference-cases.md, case R6 (seed input shapes).
    """
    shape = str(shape).strip().lower()
    if shape not in SHAPES or shape == "custom":
        raise InputError(
            Problem(
                "unknown shape (expected one of step, pulse, pulse-step, doublet; custom needs "
                f"a time history), got {shape!r}",
                "shape",
            )
        )
    j = _control_index(control)
    a = float(amplitude)
    if not math.isfinite(a):
        raise InputError(Problem(f"amplitude must be finite (got {amplitude!r})", "amplitude"))
    if shape == "step":
        if width is not None:
            raise InputError(Problem("a step has no width (remove it)", "width"))
        if gap:
            raise InputError(Problem("a step has no gap (remove it)", "gap"))
        times, levels = [0.0], [a]
        desc = f"step of {a:g} rad at t = 0"
    else:
        if width is None:
            raise InputError(Problem(f"required for shape {shape} (a pulse width in s)", "width"))
        T, g = float(width), float(gap)
        if not (math.isfinite(T) and T > 0):
            raise InputError(Problem(f"must be positive (expected > 0 s, got {width!r})", "width"))
        if not (math.isfinite(g) and g >= 0):
            raise InputError(Problem(f"must be >= 0 (got {gap!r})", "gap"))
        if shape == "pulse":
            if g:
                raise InputError(Problem("a single pulse has no gap (remove it)", "gap"))
            times, levels = [0.0, T, T], [a, a, 0.0]  # note 001 §7 B: step(t) - step(t - T)
            desc = f"pulse of {a:g} rad for {T:g} s"
        elif shape == "pulse-step":
            times = [0.0, T, T, T + g, T + g]  # note 001 §7 C
            levels = [a, a, 0.0, 0.0, -a]
            desc = f"pulse of {a:g} rad for {T:g} s, 0 for {g:g} s, then a step to {-a:g} rad"
        else:
            times = [0.0, T, T, T + g, T + g, 2 * T + g, 2 * T + g]  # note 001 §7 D
            levels = [a, a, 0.0, 0.0, -a, -a, 0.0]
            desc = f"doublet: {a:g} rad for {T:g} s, 0 for {g:g} s, {-a:g} rad for {T:g} s, then 0"
    values = np.zeros((len(times), 2))
    values[:, j] = levels
    return InputSignal(np.array(times), values, shape=shape, description=f"{INPUTS[j]}: {desc}")


def custom_input(times, values, *, description: str = "custom time history") -> InputSignal:
    """A custom control history, linearly interpolated (see :class:`InputSignal`).

    Parameters
    ----------
    times : array_like
        (m,) [s], non-decreasing, >= 0; a repeated time marks a jump.
    values : array_like
        (m, 2) (delta_a, delta_r) [rad].
    """
    return InputSignal(
        np.asarray(times, dtype=float), np.asarray(values, dtype=float), "custom", description
    )


def _header_unit(cell: str) -> tuple[str, str | None]:
    """Split a header cell into (name, unit): ``delta_a [deg]``, ``delta_a (deg)``,
    ``delta_a_deg``, ``t_s``."""
    text = cell.strip().lstrip("\ufeff")
    for o, c in (("[", "]"), ("(", ")")):
        if text.endswith(c) and o in text:
            i = text.rindex(o)
            return text[:i].strip(), text[i + 1 : -1].strip()
    low = text.lower()
    for name in sorted(list(_CONTROL_NAMES) + list(_TIME_NAMES), key=len, reverse=True):
        if low.startswith(name + "_"):
            return text[: len(name)], text[len(name) + 1 :]
    return text, None


def read_input_csv(path: str | Path, *, only: str | None = None) -> InputSignal:
    """Read a control time history from a CSV file.

    The header names the time column first, then one or both controls, each with its unit:
    ``t_s, delta_a_deg, delta_r_deg`` or ``time [s], aileron [deg]`` (names: t/time;
    delta_a/da/aileron; delta_r/dr/rudder; units: any time unit for the time, any angle unit
    for the controls, as ``name_unit``, ``name [unit]`` or ``name (unit)``). Lines starting with
    ``#`` and blank lines are skipped. Values are linearly interpolated between rows; a time
    repeated on two rows is a jump.

    Parameters
    ----------
    path : str or Path
    only : str, optional
        Use only this control (``delta_a``/``aileron`` or ``delta_r``/``rudder``); it must be in
        the file.

    Returns
    -------
    InputSignal

    Raises
    ------
    InputError
        Missing file, bad header (unknown column, missing or wrong unit), non-numeric cells,
        decreasing or negative times, too many rows; each problem names the file and line.
    """
    from . import units as U

    p = Path(path)
    name = str(path)
    try:
        text = p.read_text(encoding="utf-8-sig")
    except FileNotFoundError:
        raise InputError(Problem("file not found", file=name)) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(
            Problem(f"cannot read the file ({exc.__class__.__name__})", file=name)
        ) from None
    rows = [
        (i + 1, r)
        for i, r in enumerate(csv.reader(text.splitlines()))
        if r and any(c.strip() for c in r) and not r[0].lstrip().startswith("#")
    ]
    if not rows:
        raise InputError(Problem("empty file (expected a header and data rows)", file=name))
    hline, header = rows[0]
    problems: list[Problem] = []

    def bad(msg, line=hline, col=0, path=""):
        problems.append(Problem(msg, path, name, line, col))

    cols: list[tuple[int, float]] = []  # (input index or -1 for time, factor)
    for k, cell in enumerate(header):
        nm, unit = _header_unit(cell)
        key = nm.strip().lower()
        if k == 0:
            if key not in _TIME_NAMES:
                bad(f"the first column must be the time (expected t or time, got {cell!r})", col=1)
                continue
            want, kind = U.TIME, "time"
            idx = -1
        elif key in _CONTROL_NAMES:
            want, kind = U.ANGLE, "angle"
            idx = INPUTS.index(_CONTROL_NAMES[key])
        else:
            bad(
                "unknown column (expected delta_a, aileron, delta_r or rudder with a unit, "
                f"got {cell!r})",
                col=k + 1,
            )
            continue
        if not unit:
            bad(
                f"column {cell!r} has no unit (expected e.g. {nm}_"
                f"{'s' if kind == 'time' else 'deg'} or {nm} [{'s' if kind == 'time' else 'deg'}])",
                col=k + 1,
            )
            continue
        try:
            factor, dim = U.unit_factor(unit)
        except InputError as exc:
            bad(f"column {cell!r}: {exc.problems[0].message}", col=k + 1)
            continue
        if dim != want:
            bad(
                f"column {cell!r}: wrong unit (expected {kind} [{want.si_unit}], got {unit!r})",
                col=k + 1,
            )
            continue
        if idx >= 0 and any(c[0] == idx for c in cols):
            bad(f"control {INPUTS[idx]} given twice", col=k + 1)
            continue
        cols.append((idx, factor))
    if problems:
        raise InputError(problems)
    if not any(i >= 0 for i, _ in cols):
        raise InputError(
            Problem("no control column (expected delta_a and/or delta_r)", file=name, line=hline)
        )
    if len(rows) - 1 > MAX_BREAKPOINTS:
        raise InputError(
            Problem(
                f"too many rows (expected at most {MAX_BREAKPOINTS}, got {len(rows) - 1})",
                file=name,
            )
        )
    sel = None
    if only is not None:
        sel = _control_index(only)
        if not any(i == sel for i, _ in cols):
            raise InputError(
                Problem(
                    f"the file has no {INPUTS[sel]} column (asked for by --input)",
                    file=name,
                    line=hline,
                )
            )
    times, values = [], []
    for line, r in rows[1:]:
        if len(r) != len(header):
            bad(f"expected {len(header)} values, got {len(r)}", line=line)
            continue
        row = np.zeros(2)
        t = None
        ok = True
        for (idx, factor), cell in zip(cols, r, strict=True):
            try:
                x = float(cell)
            except ValueError:
                bad(f"not a number (got {cell.strip()!r})", line=line)
                ok = False
                break
            if not math.isfinite(x):
                bad(f"not a finite number (got {cell.strip()!r})", line=line)
                ok = False
                break
            if idx < 0:
                t = x * factor
            elif sel is None or idx == sel:
                row[idx] = x * factor
        if ok:
            times.append(t)
            values.append(row)
    if problems:
        raise InputError(problems[:20])
    if not times:
        raise InputError(Problem("no data rows (expected at least one)", file=name))
    tt = np.array(times)
    if tt[0] < 0 or np.any(np.diff(tt) < 0):
        i = int(np.argmax(np.diff(tt) < 0)) + 1 if tt[0] >= 0 else 0
        raise InputError(
            Problem(
                "times must be >= 0 and non-decreasing (a time listed twice is a jump), "
                f"got {tt[i]:g} s after {tt[i - 1] if i else float('nan'):g} s",
                file=name,
                line=rows[1 + i][0],
            )
        )
    counts = np.unique(tt, return_counts=True)[1]
    if np.any(counts > 2):
        raise InputError(
            Problem(
                "a time appears more than twice (expected at most two rows "
                "per time: before and after a jump)",
                file=name,
            )
        )
    return custom_input(tt, np.array(values), description=f"custom input from {p.name}")


# ------------------------------------------------------------------------------------------------
# Numerical route: exact matrix-exponential propagation
# ------------------------------------------------------------------------------------------------


def numerical_response(A: np.ndarray, B: np.ndarray, signal: InputSignal, t) -> np.ndarray:
    """X(t) of X' = A X + B U(t), X(0) = 0, by matrix-exponential propagation.

    The time axis is refined with the input's breakpoints; on each interval the input is linear,
    and the augmented exponential expm([[A, B, 0], [0, 0, I], [0, 0, 0]] h) gives the exact
    transition (no discretisation error, only rounding). Independent of the transfer functions.

    Parameters
    ----------
    A : numpy.ndarray
        (4, 4) [SI].
    B : numpy.ndarray
        (4, 2) [SI].
    signal : InputSignal
    t : array_like
        (n,) non-decreasing sample times >= 0 [s].

    Returns
    -------
    numpy.ndarray
        (4, n) states (phi, beta, p, r) [rad, rad/s].
    """
    from scipy.linalg import expm

    t = np.asarray(t, dtype=float)
    ev_t, jumps, slopes = signal.events()
    grid = np.union1d(t, ev_t[(ev_t >= 0) & (ev_t <= t[-1])])
    grid = np.union1d(grid, [0.0])
    n_x, n_u = A.shape[0], B.shape[1]
    # input just after each grid point and its slope on the following interval
    u_after = signal(grid).T  # (g, 2), right-continuous
    seg_slope = np.zeros((len(grid), n_u))
    cum = np.cumsum(slopes, axis=0)  # slope after each event time
    k = np.searchsorted(ev_t, grid, side="right") - 1
    seg_slope[k >= 0] = cum[k[k >= 0]]
    h = np.diff(grid)
    # group equal interval lengths (a uniform grid has one or two)
    key = np.round(h / max(float(h.max()), 1e-300), 12)
    uniq, inv = np.unique(key, return_inverse=True)
    size = n_x + 2 * n_u
    M = np.zeros((len(uniq), size, size))
    hs = np.array([h[inv == i][0] for i in range(len(uniq))])
    M[:, :n_x, :n_x] = A * hs[:, None, None]
    M[:, :n_x, n_x : n_x + n_u] = B * hs[:, None, None]
    M[:, n_x : n_x + n_u, n_x + n_u :] = np.eye(n_u) * hs[:, None, None]
    E = expm(M)  # (k, size, size)
    Phi = E[:, :n_x, :n_x]
    G0 = E[:, :n_x, n_x : n_x + n_u]
    G1 = E[:, :n_x, n_x + n_u :]
    # forced part of each interval, then the recursion x_{i+1} = Phi x_i + f_i
    f = np.einsum("iab,ib->ia", G0[inv], u_after[:-1]) + np.einsum(
        "iab,ib->ia", G1[inv], seg_slope[:-1]
    )
    X = np.zeros((len(grid), n_x))
    x = np.zeros(n_x)
    Pt = Phi.transpose(0, 2, 1)
    for i in range(len(h)):
        x = x @ Pt[inv[i]] + f[i]
        X[i + 1] = x
    idx = np.searchsorted(grid, t)
    return X[idx].T


# ------------------------------------------------------------------------------------------------
# Response
# ------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class OutputSummary:
    """Figures of one output's time series.

    Attributes
    ----------
    output : str
    peak : float
        Value of largest magnitude [rad or rad/s].
    peak_time : float
        [s].
    final : float or None
        Steady state lim x(t) = sum_j G_j(0) U_j(inf) when every root has a negative real part
        [rad or rad/s]; None otherwise (the response diverges or does not settle).
    end : float
        Value at the last sample [rad or rad/s].
    """

    output: str
    peak: float
    peak_time: float
    final: float | None
    end: float


@dataclass(frozen=True)
class TimeResponse:
    """Time response of (phi, beta, p, r) to a control input.

    Attributes
    ----------
    t : numpy.ndarray
        (n,) [s].
    x : numpy.ndarray
        (4, n) phi, beta [rad], p, r [rad/s] — from the closed form when there is one, else
        numerical.
    u : numpy.ndarray
        (2, n) delta_a, delta_r [rad].
    x_numerical : numpy.ndarray or None
        (4, n) by matrix-exponential propagation (None when not asked for).
    method : str
        ``"note"``, ``"residues"`` or ``"numerical"`` (no closed form).
    method_description : str
    deviation : float or None
        max over outputs of max|x - x_numerical| / max|x_numerical| [-].
    agrees : bool or None
        deviation <= tolerance.
    tolerance : float
    signal : InputSignal
    coefficients : StepCoefficients or None
    summary : tuple of OutputSummary
    """

    t: np.ndarray
    x: np.ndarray
    u: np.ndarray
    x_numerical: np.ndarray | None
    method: str
    method_description: str
    deviation: float | None
    agrees: bool | None
    tolerance: float
    signal: InputSignal
    coefficients: StepCoefficients | None
    summary: tuple[OutputSummary, ...] = field(default_factory=tuple)


def time_grid(duration: float, dt: float) -> np.ndarray:
    """Sample times 0, dt, 2 dt, ... <= duration [s].

    Raises
    ------
    InputError
        Non-positive or non-finite duration or dt, dt > duration, too many samples.
    """
    problems = []
    if not (math.isfinite(duration) and duration > 0):
        problems.append(Problem(f"must be positive (expected > 0 s, got {duration!r})", "duration"))
    if not (math.isfinite(dt) and dt > 0):
        problems.append(Problem(f"must be positive (expected > 0 s, got {dt!r})", "dt"))
    if problems:
        raise InputError(problems)
    if dt > duration:
        raise InputError(
            Problem(f"time step larger than the duration ({dt:g} s > {duration:g} s)", "dt")
        )
    n = int(math.floor(duration / dt * (1 + 1e-12)))
    if n + 1 > MAX_SAMPLES:
        raise InputError(
            Problem(
                f"too many samples (duration/dt + 1 = {n + 1}, expected at most {MAX_SAMPLES})",
                "dt",
            )
        )
    return np.linspace(0.0, n * dt, n + 1)


def closed_form_response(
    ts: TransferSet, signal: InputSignal, t, coefficients: StepCoefficients | None = None
) -> np.ndarray:
    """X(t) as a superposition of shifted step (and ramp) responses, in closed form.

    Parameters
    ----------
    ts : TransferSet
    signal : InputSignal
    t : array_like
        (n,) [s].
    coefficients : StepCoefficients, optional

    Returns
    -------
    numpy.ndarray
        (4, n) [rad, rad/s].

    Raises
    ------
    AnalysisError
        No closed form (a repeated root or a root at the origin).

    References
    ----------
    note 001 §7 (pulse = step(t) - step(t - T); inputs C and D as sums of shifted steps);
    docs/model.md §5.
    """
    c = coefficients if coefficients is not None else step_coefficients(ts)
    if c is None:
        from .errors import AnalysisError

        raise AnalysisError("no closed form: a root of D(s) is repeated or at the origin")
    t = np.asarray(t, dtype=float)
    x = np.zeros((4, t.size))
    ev_t, jumps, slopes = signal.events()
    for ti, jmp, slp in zip(ev_t, jumps, slopes, strict=True):
        if ti > t[-1]:
            break
        on = t >= ti
        sub = t[on] - ti
        if np.any(jmp != 0):
            x[:, on] += np.einsum("oin,i->on", _step_eval(c, sub), jmp)  # shifted steps
        if np.any(slp != 0):
            x[:, on] += np.einsum("oin,i->on", _ramp_eval(c, sub), slp)  # shifted ramps
    return x


def _summaries(ts: TransferSet, signal: InputSignal, t, x) -> tuple[OutputSummary, ...]:
    from .modal import NEUTRAL_TOL

    roots = np.asarray(ts.roots, dtype=complex)
    # a final value only when every root decays: a neutral root (|Re| within the rounding of
    # flightmech.modal) does not settle, whatever the sign rounding gave it
    stable = bool(np.all(roots.real < -NEUTRAL_TOL * float(np.max(np.abs(roots)))))
    gains = ts.static_gains  # (4, 2)
    fin = gains @ signal.final_value if stable else None
    out = []
    for i, o in enumerate(OUTPUTS):
        k = int(np.argmax(np.abs(x[i])))
        out.append(
            OutputSummary(
                output=o,
                peak=float(x[i, k]),
                peak_time=float(t[k]),
                final=None if fin is None else float(fin[i]),
                end=float(x[i, -1]),
            )
        )
    return tuple(out)


def simulate(
    ts: TransferSet,
    signal: InputSignal,
    t,
    *,
    verify: bool = True,
    tolerance: float | None = None,
) -> TimeResponse:
    """Response of (phi, beta, p, r) to an input, in closed form, checked numerically.

    Parameters
    ----------
    ts : TransferSet
        From :func:`flightmech.transfer.transfer_functions`.
    signal : InputSignal
        From :func:`shaped_input`, :func:`custom_input` or :func:`read_input_csv`.
    t : array_like
        (n,) sample times [s], non-decreasing, starting at 0 (see :func:`time_grid`).
    verify : bool
        Also compute the numerical solution and compare (always done when there is no closed
        form).
    tolerance : float, optional
        Admitted relative deviation between the two routes [-]; default
        :data:`AGREEMENT_TOLERANCE`.

    Returns
    -------
    TimeResponse

    References
    ----------
    note 001 §7; docs/model.md §5.
    """
    t = np.asarray(t, dtype=float)
    if t.ndim != 1 or t.size == 0 or t[0] < 0 or np.any(np.diff(t) < 0):
        raise InputError(
            Problem("sample times must be a non-empty, non-decreasing array >= 0", "t")
        )
    if tolerance is None:
        tolerance = AGREEMENT_TOLERANCE
    c = step_coefficients(ts)
    xn = None
    if c is not None:
        x = closed_form_response(ts, signal, t, c)
        method, desc = c.form, c.description
        if verify:
            xn = numerical_response(ts.A, ts.B, signal, t)
    else:
        x = numerical_response(ts.A, ts.B, signal, t)
        method = "numerical"
        why = _why_no_closed_form(np.asarray(ts.roots)) or "a repeated root"
        desc = (
            f"matrix exponential only: D(s) has {why}, so no partial-fraction closed form "
            "applies (roots: " + str(getattr(ts.pattern, "kind", "")) + ")"
        )
    dev = agrees = None
    if xn is not None:
        scale = np.max(np.abs(xn), axis=1)
        diff = np.max(np.abs(x - xn), axis=1)
        with np.errstate(invalid="ignore", divide="ignore"):
            rel = np.where(scale > 0, diff / np.where(scale > 0, scale, 1.0), diff)
        dev = float(np.max(rel)) if np.all(np.isfinite(rel)) else float("inf")
        agrees = bool(dev <= tolerance)
    return TimeResponse(
        t=t,
        x=x,
        u=signal(t),
        x_numerical=xn,
        method=method,
        method_description=desc,
        deviation=dev,
        agrees=agrees,
        tolerance=tolerance,
        signal=signal,
        coefficients=c,
        summary=_summaries(ts, signal, t, x),
    )


# ------------------------------------------------------------------------------------------------
# Plot
# ------------------------------------------------------------------------------------------------


def plot_response(
    resp: TimeResponse, path: str | Path, *, angles: str = "deg", title: str = ""
) -> None:
    """Save a figure of the input(s) and the four outputs against time (PNG or SVG).

    matplotlib is imported here only (through its object-oriented API, no pyplot state).

    Parameters
    ----------
    resp : TimeResponse
    path : str or Path
        ``*.png`` or ``*.svg``.
    angles : str
        ``deg`` or ``rad``: unit of the angle axes (rates in deg/s or rad/s).
    title : str
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    k = 180.0 / math.pi if angles == "deg" else 1.0
    au, ru = ("deg", "deg/s") if angles == "deg" else ("rad", "rad/s")
    fig = Figure(figsize=(8.0, 10.0), layout="constrained")
    FigureCanvasAgg(fig)
    axes = fig.subplots(5, 1, sharex=True)
    sig = resp.signal
    moving = [j for j in range(2) if np.any(sig.values[:, j] != 0)] or [0]
    labels = {"delta_a": "δa", "delta_r": "δr"}
    # the input from its breakpoints (exact corners and jumps), from trim at t = 0
    t_end = float(resp.t[-1])
    keep = sig.times <= t_end
    tin = np.concatenate([[0.0], sig.times[keep], [t_end]])
    for j in moving:
        uin = np.concatenate([[0.0], sig.values[keep, j], [float(sig(t_end)[j])]])
        axes[0].plot(tin, uin * k, label=labels[INPUTS[j]], color=f"C{j}")
    axes[0].set_ylabel(f"control [{au}]")
    axes[0].legend(loc="best", fontsize="small")
    spec = [("φ", au), ("β", au), ("p", ru), ("r", ru)]
    for i, (sym, unit) in enumerate(spec):
        ax = axes[i + 1]
        ax.plot(resp.t, resp.x[i] * k, color=f"C{i + 2}")
        ax.set_ylabel(f"{sym} [{unit}]")
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.axhline(0.0, color="0.5", linewidth=0.6)
    axes[-1].set_xlabel("t [s]")
    axes[-1].set_xlim(resp.t[0], resp.t[-1])
    if title:
        fig.suptitle(title)
    fig.savefig(str(path))
