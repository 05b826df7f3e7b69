"""The eight lateral-directional transfer functions G_x,delta(s) = N(s) / D(s).

Outputs x in (phi, beta, p, r), inputs delta in (delta_a, delta_r). Each numerator
N(s) = N0 s^3 + N1 s^2 + N2 s + N3 is computed twice:

* by the closed forms of note 001 §7 (with the intermediates Delta_theta, T_delta, Q_rdelta,
  Q_pdelta, Q_betadelta, A_delta, Delta_alpha), with the corrections of docs/reference-cases.md,
  correction 10
  (T_delta_r uses Q_pdelta_r; in the p numerator cos(alpha_e) Q_betadelta, not cos(theta_e), in
  the s-coefficient and in the q_e part of N3; in the r numerator sin(alpha_e) Q_betadelta, not
  sin(theta_e), in the q_e part of N3 — the printed forms hold only when theta_e = alpha_e);
* by Cramer's rule on (sI - A) X = B U: N_x(s) = det of sI - A with the column of x replaced by
  the input column of B, a cubic in s recovered exactly from its values at four points on a
  circle (a discrete Fourier transform), so no symbolic algebra is needed.

The two routes must agree (:data:`CHECK_TOLERANCE`); a disagreement raises
:class:`~flightmech.errors.AnalysisError`. The denominator D(s) = det(sI - A) is factored with
the mode naming of :func:`flightmech.modal.name_roots` (spiral a, roll b, dutch roll u +- iv).
For phi/delta_a the numerator is the quadratic K (s^2 + 2 xi_rho omega_rho s + omega_rho^2);
omega_rho/omega_D and xi_rho/xi_D near 1 mean that the ailerons do not excite the dutch roll.

All values are SI with angles in radians: N_k of phi and beta are [1/s^(k+1)] per rad, of p and
r [1/s^(k+2)] per rad; static gains are rad/rad (phi, beta) and (rad/s)/rad (p, r), which are the
same numbers as deg/deg and (deg/s)/deg.

References
----------
note 001 §7 ("Resposta aos controles de aileron e leme": the transfer functions a)-d), the
phi/delta_a factorisation and the Mirage numerator table); docs/model.md §5, case R6 and correction
10.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .errors import AnalysisError
from .lateral import LateralDerivatives

OUTPUTS = ("phi", "beta", "p", "r")
"""State variables, in the order of X = (phi, beta, p, r)."""
INPUTS = ("delta_a", "delta_r")
"""Controls, in the order of U = (delta_a, delta_r)."""

CHECK_TOLERANCE = 1e-8
"""Largest admitted difference between the closed-form and the Cramer numerators, relative to
the largest coefficient magnitude of the transfer function (both are exact to rounding)."""

CANCELLATION_BANDS = (0.05, 0.2)
"""Bands of max(|omega_rho/omega_D - 1|, |xi_rho/xi_D - 1|) for the reading: within the first,
the zeros nearly cancel the dutch-roll pair (the ailerons hardly excite it); within the second,
they partly cancel it; beyond, they do not. The bands are this tool's: the note gives the reading,
not a number (the response "becomes more pleasant" as both ratios approach 1)."""


# ------------------------------------------------------------------------------------------------
# Closed forms (note 001 §7)
# ------------------------------------------------------------------------------------------------


def _controls(d: LateralDerivatives):
    """(Y_delta/V, l_delta, n_delta) as arrays with a trailing axis of the two inputs."""
    Yd = np.stack(np.broadcast_arrays(d.Y_delta_a / d.V, d.Y_delta_r / d.V), axis=-1)
    ld = np.stack(np.broadcast_arrays(d.l_delta_a, d.l_delta_r), axis=-1).astype(float)
    nd = np.stack(np.broadcast_arrays(d.n_delta_a, d.n_delta_r), axis=-1).astype(float)
    return Yd, ld, nd


def closed_form_intermediates(d: LateralDerivatives) -> dict[str, np.ndarray]:
    """The intermediate quantities of the closed-form numerators (note 001 §7).

    Parameters
    ----------
    d : LateralDerivatives
        Primed derivatives at one condition (or arrays of conditions).

    Returns
    -------
    dict
        Input-independent, shape of the condition: ``Q_pr`` [1/s^2], ``Q_pbeta``, ``Q_rbeta``,
        ``B_theta`` [1/s^2 or 1/s^3 as in the note], ``T_beta``. Per input, with a trailing axis
        (delta_a, delta_r): ``Q_rdelta``, ``Q_pdelta``, ``Q_betadelta``, ``Delta_theta``,
        ``T_delta``, ``A_delta``, ``Delta_alpha``.

    References
    ----------
    note 001 §7 (definitions under the phi and r transfer functions; T_delta_r with Q_pdelta_r,
    docs/reference-cases.md, correction 10); note 001 §7 (B_theta, Q_pr, Q_pbeta, Q_rbeta, T_beta of
    A1..A4).
    """
    al = np.asarray(d.alpha, dtype=float)
    th = np.asarray(d.theta, dtype=float)
    lb, lp, lr = d.l_beta, d.l_p, d.l_r
    nb, n_p, nr = d.n_beta, d.n_p, d.n_r
    Yd, ld, nd = _controls(d)
    ct, st = np.cos(th), np.sin(th)
    ca, sa = np.cos(al), np.sin(al)
    ct_, st_, ca_, sa_ = (np.asarray(x)[..., None] for x in (ct, st, ca, sa))
    lb_, lp_, lr_, nb_, np_, nr_ = (
        np.asarray(x, dtype=float)[..., None] for x in (lb, lp, lr, nb, n_p, nr)
    )
    Q_pr = lp * nr - lr * n_p  # note 001 §7, Q_pr = l_p n_r - l_r n_p
    Q_pbeta = lp * nb - lb * n_p  # Q_pbeta = l_p n_beta - l_beta n_p
    Q_rbeta = lr * nb - lb * nr  # Q_rbeta = l_r n_beta - l_beta n_r
    B_theta = lb * ct + nb * st  # B_theta = l_beta cos(theta_e) + n_beta sin(theta_e)
    T_beta = Q_rbeta * ct - Q_pbeta * st  # T_beta = Q_rbeta cos(theta_e) - Q_pbeta sin(theta_e)
    Q_rdelta = lr_ * nd - ld * nr_  # note 001 §7, Q_rdelta = l_r n_delta - l_delta n_r
    Q_pdelta = lp_ * nd - ld * np_  # Q_pdelta = l_p n_delta - l_delta n_p
    Q_betadelta = lb_ * nd - ld * nb_  # Q_betadelta = l_beta n_delta - l_delta n_beta
    Delta_theta = ld * ct_ + nd * st_  # Delta_theta = l_delta cos(theta_e) + n_delta sin(theta_e)
    T_delta = Q_rdelta * ct_ - Q_pdelta * st_  # T_delta (correction 10: with Q_pdelta of its input)
    A_delta = Q_pdelta * ca_ + Q_rdelta * sa_  # A_delta = Q_pdelta cos(alpha) + Q_rdelta sin(alpha)
    Delta_alpha = ld * sa_ - nd * ca_  # Delta_alpha = l_delta sin(alpha_e) - n_delta cos(alpha_e)
    return {
        "Q_pr": np.asarray(Q_pr, dtype=float),
        "Q_pbeta": np.asarray(Q_pbeta, dtype=float),
        "Q_rbeta": np.asarray(Q_rbeta, dtype=float),
        "B_theta": np.asarray(B_theta, dtype=float),
        "T_beta": np.asarray(T_beta, dtype=float),
        "Q_rdelta": Q_rdelta,
        "Q_pdelta": Q_pdelta,
        "Q_betadelta": Q_betadelta,
        "Delta_theta": Delta_theta,
        "T_delta": T_delta,
        "A_delta": A_delta,
        "Delta_alpha": Delta_alpha,
    }


def numerators_closed_form(d: LateralDerivatives) -> np.ndarray:
    """Numerator coefficients N0..N3 of the eight transfer functions by the note's closed forms.

    Parameters
    ----------
    d : LateralDerivatives
        Primed derivatives; any field may be an array (a sweep), the result broadcasts.

    Returns
    -------
    numpy.ndarray
        Shape (..., 4, 2, 4): output (phi, beta, p, r), input (delta_a, delta_r), coefficient
        (N0, N1, N2, N3) of N0 s^3 + N1 s^2 + N2 s + N3 [SI, per rad]. N0 of phi is 0.

    Notes
    -----
    With qt = q_e tan(theta_e), Y = Y_beta/V, Yd = Y_delta/V::

        phi : (1/cos th) [Dth s^2 + (Yd B_th - Y Dth + T_d) s + Yd T_b - Y T_d - Q_bd cos(th - al)]
        beta: Yd s^3 + [Da - (n_r + l_p) Yd - qt Yd] s^2
              + {A_d + Yd Q_pr + (g/V) Dth + qt [Yd (n_r + l_p) - Da]} s
              + (g/V) T_d - qt (A_d + Yd Q_pr)
        p   : l_d s^3 + [Q_rd + Yd l_b - Y l_d - qt l_d] s^2
              + [Yd Q_rb - Y Q_rd - cos(al) Q_bd + qt (Y l_d - Yd l_b - Q_rd)] s
              + (g/V) sin(th) Q_bd + qt (Y Q_rd - Yd Q_rb + cos(al) Q_bd)
        r   : n_d s^3 + [Yd n_b - Y n_d - Q_pd - qt n_d] s^2
              + [Y Q_pd - sin(al) Q_bd - Yd Q_pb + qt (Y n_d + Q_pd - Yd n_b)] s
              - (g/V) cos(th) Q_bd + qt (Yd Q_pb + sin(al) Q_bd - Y Q_pd)

    The cos(al) and sin(al) marked in p and r are correction 10's corrections (the note prints
    cos(th), sin(th)); they are checked against Cramer's rule for theta_e != alpha_e and q_e != 0
    in the tests.

    References
    ----------
    note 001 §7, transfer functions a) phi, b) beta, c) p, d) r; docs/model.md §5 and correction 10.
    """
    k = closed_form_intermediates(d)
    al = np.asarray(d.alpha, dtype=float)[..., None]
    th = np.asarray(d.theta, dtype=float)[..., None]
    gV = np.asarray(d.g / d.V, dtype=float)[..., None]
    qt = np.asarray(d.q_e * np.tan(d.theta), dtype=float)[..., None]
    Y = np.asarray(d.Y_beta / d.V, dtype=float)[..., None]
    lb, nb = (np.asarray(x, dtype=float)[..., None] for x in (d.l_beta, d.n_beta))
    lpnr = np.asarray(d.l_p + d.n_r, dtype=float)[..., None]
    Q_pr, Q_pb, Q_rb, B_th, T_b = (
        k[n][..., None] for n in ("Q_pr", "Q_pbeta", "Q_rbeta", "B_theta", "T_beta")
    )
    Q_rd, Q_pd, Q_bd = k["Q_rdelta"], k["Q_pdelta"], k["Q_betadelta"]
    Dth, T_d, A_d, Da = k["Delta_theta"], k["T_delta"], k["A_delta"], k["Delta_alpha"]
    Yd, ld, nd = _controls(d)
    ct, ca, sa, st = np.cos(th), np.cos(al), np.sin(al), np.sin(th)
    zero = np.zeros_like(Dth)
    phi = (
        zero,
        Dth / ct,  # note 001 §7 a), s^2: Delta_theta / cos(theta_e)
        (Yd * B_th - Y * Dth + T_d) / ct,  # a), s^1
        (Yd * T_b - Y * T_d - Q_bd * np.cos(th - al)) / ct,  # a), s^0
    )
    beta = (
        Yd,  # note 001 §7 b), s^3: Y_delta / V
        Da - lpnr * Yd - qt * Yd,  # b), s^2
        A_d + Yd * Q_pr + gV * Dth + qt * (Yd * lpnr - Da),  # b), s^1
        gV * T_d - qt * (A_d + Yd * Q_pr),  # b), s^0
    )
    p = (
        ld,  # note 001 §7 c), s^3: l_delta
        Q_rd + Yd * lb - Y * ld - qt * ld,  # c), s^2
        Yd * Q_rb - Y * Q_rd - ca * Q_bd + qt * (Y * ld - Yd * lb - Q_rd),  # c), s^1, correction 10
        gV * st * Q_bd + qt * (Y * Q_rd - Yd * Q_rb + ca * Q_bd),  # c), s^0, correction 10
    )
    r = (
        nd,  # note 001 §7 d), s^3: n_delta
        Yd * nb - Y * nd - Q_pd - qt * nd,  # d), s^2
        Y * Q_pd - sa * Q_bd - Yd * Q_pb + qt * (Y * nd + Q_pd - Yd * nb),  # d), s^1
        -gV * ct * Q_bd + qt * (Yd * Q_pb + sa * Q_bd - Y * Q_pd),  # d), s^0, correction 10
    )
    rows = [np.stack(np.broadcast_arrays(*c), axis=-1) for c in (phi, beta, p, r)]
    return np.stack(np.broadcast_arrays(*rows), axis=-3)


# ------------------------------------------------------------------------------------------------
# Independent route: Cramer's rule on (sI - A) X = B U
# ------------------------------------------------------------------------------------------------

_NODES = np.exp(2j * np.pi * np.arange(4) / 4)  # 1, i, -1, -i


def _cubic_from_values(values: np.ndarray, radius) -> np.ndarray:
    """Coefficients (c3, c2, c1, c0) of a cubic from its values at radius * (1, i, -1, -i).

    ``values`` has the four nodes on its first axis. The discrete Fourier transform is exact for
    a polynomial of degree <= 3.
    """
    # c_m radius^m = (1/4) sum_k P(s_k) w^(-m k), w = i
    m = np.arange(4)
    w = np.exp(-2j * np.pi * np.outer(m, np.arange(4)) / 4)  # (m, k)
    coef = np.tensordot(w, values, axes=(1, 0)) / 4.0  # (m, ...)
    coef = coef / np.asarray(radius) ** m.reshape((4,) + (1,) * (coef.ndim - 1))
    return np.moveaxis(coef.real[::-1], 0, -1)  # (..., [c3, c2, c1, c0])


def numerators_cramer(A: np.ndarray, B: np.ndarray, *, radius: float = 1.0) -> np.ndarray:
    """Numerators N0..N3 by Cramer's rule on (sI - A) X = B U.

    N_xj(s) = det(M_x(s)), with M_x(s) = sI - A whose column x is replaced by column j of B; a
    polynomial of degree <= 3 in s, evaluated at four points ``radius * (1, i, -1, -i)`` and
    recovered exactly by a discrete Fourier transform.

    Parameters
    ----------
    A : numpy.ndarray
        State matrix, shape (..., 4, 4) [SI].
    B : numpy.ndarray
        Input matrix, shape (..., 4, 2) [SI].
    radius : float
        Radius of the evaluation circle [1/s]; 1 keeps every coefficient well conditioned for
        aircraft matrices (entries between 1e-3 and 1e2).

    Returns
    -------
    numpy.ndarray
        Shape (..., 4, 2, 4): output, input, (N0, N1, N2, N3).

    References
    ----------
    note 001 §7 (G_phi,delta as a ratio of determinants, Cramer's rule); docs/model.md §5.
    """
    A = np.asarray(A, dtype=float)
    B = np.asarray(B, dtype=float)
    n_in = B.shape[-1]
    s = radius * _NODES
    eye = np.eye(4)
    sIA = s[:, None, None] * eye - A[..., None, :, :]  # (..., k, 4, 4)
    # M[..., k, x, j, :, :]: column x of (s_k I - A) replaced by B[:, j]
    M = np.broadcast_to(sIA[..., :, None, None, :, :], sIA.shape[:-2] + (4, n_in, 4, 4)).copy()
    for x in range(4):
        M[..., :, x, :, :, x] = np.moveaxis(B, -1, -2)[..., None, :, :]  # note 001 §7, Cramer
    det = np.linalg.det(M)  # (..., k, x, j)
    return _cubic_from_values(np.moveaxis(det, -3, 0), radius)


def characteristic_polynomial_cramer(A: np.ndarray, *, radius: float = 1.0) -> np.ndarray:
    """Coefficients (1, A1, A2, A3, A4) of det(sI - A), from its values on a circle.

    det(s I - A) - s^4 is a cubic, recovered like the numerators of :func:`numerators_cramer`.

    Parameters
    ----------
    A : numpy.ndarray
        Shape (..., 4, 4) [SI].
    radius : float
        [1/s].

    Returns
    -------
    numpy.ndarray
        Shape (..., 5).

    References
    ----------
    note 001 §7 (D = det(sI - A) = s^4 + A1 s^3 + A2 s^2 + A3 s + A4).
    """
    A = np.asarray(A, dtype=float)
    s = radius * _NODES
    det = np.linalg.det(s[:, None, None] * np.eye(4) - A[..., None, :, :])  # (..., k)
    cubic = _cubic_from_values(np.moveaxis(det - s**4, -1, 0), radius)
    return np.concatenate([np.ones(cubic.shape[:-1] + (1,)), cubic], axis=-1)


# ------------------------------------------------------------------------------------------------
# Result objects
# ------------------------------------------------------------------------------------------------


def _trim_poly(c: np.ndarray, rel: float = 1e-12) -> np.ndarray:
    """Drop leading coefficients that are zero to rounding (relative to the largest)."""
    c = np.asarray(c, dtype=float)
    scale = np.max(np.abs(c)) if c.size else 0.0
    if scale == 0.0:
        return np.zeros(1)
    i = 0
    while i < c.size - 1 and abs(c[i]) <= rel * scale:
        i += 1
    return c[i:]


def polynomial_text(coefs, var: str = "s", digits: int = 5) -> str:
    """Human-readable polynomial, e.g. ``-85.61 s^2 - 69.184 s - 554.47``."""
    c = _trim_poly(coefs)
    deg = c.size - 1
    parts: list[str] = []
    for i, a in enumerate(c):
        if a == 0.0:
            continue
        p = deg - i
        mag = f"{abs(a):.{digits}g}"
        term = (
            mag
            if p == 0
            else (("" if mag == "1" else mag + " ") + var + (f"^{p}" if p > 1 else ""))
        )
        sign = "-" if a < 0 else "+"
        parts.append((sign if parts or a < 0 else "") + (" " if parts else "") + term)
    text = " ".join(parts) if parts else "0"
    return text.replace("- ", "-", 1) if text.startswith("- ") else text


def factored_text(roots, digits: int = 5) -> str:
    """Product of real factors (s - r) and quadratics (s^2 + 2 zeta w s + w^2) of a root set."""
    out: list[str] = []
    done = np.zeros(len(roots), dtype=bool)
    roots = np.asarray(roots, dtype=complex)
    order = np.argsort(-np.abs(roots.real))
    for i in order:
        if done[i]:
            continue
        z = roots[i]
        done[i] = True
        if abs(z.imag) <= 1e-12 * max(1.0, abs(z)):
            out.append(f"(s {'-' if z.real > 0 else '+'} {abs(z.real):.{digits}g})")
            continue
        # pair with its conjugate
        j = next(
            (k for k in order if not done[k] and abs(roots[k] - z.conjugate()) < 1e-9 * abs(z)),
            None,
        )
        if j is not None:
            done[j] = True
        b, c = -2 * z.real, abs(z) ** 2
        out.append(f"(s^2 {'+' if b >= 0 else '-'} {abs(b):.{digits}g} s + {c:.{digits}g})")
    return "".join(out) if out else "1"


@dataclass(frozen=True)
class TransferFunction:
    """One transfer function G(s) = N(s) / D(s) of the lateral-directional motion.

    Attributes
    ----------
    output : str
        ``phi``, ``beta``, ``p`` or ``r``.
    input : str
        ``delta_a`` or ``delta_r``.
    numerator : numpy.ndarray
        (N0, N1, N2, N3), closed form of note 001 §7 [SI, per rad].
    numerator_cramer : numpy.ndarray
        The same by Cramer's rule (independent route).
    denominator : numpy.ndarray
        (1, A1, A2, A3, A4) = det(sI - A).
    zeros : numpy.ndarray
        Roots of N(s) [1/s] (complex; fewer than 3 when leading coefficients vanish).
    static_gain : float
        G(0) = N3 / A4 [rad/rad or (rad/s)/rad]. With a root of D(s) at the origin (a neutral
        spiral, see :func:`static_gain`) it is the limit of N/D after cancelling the factors s
        that N shares (e.g. p/delta_a: the steady roll rate N2/A3), or ``inf`` when N does not
        share them (a step input then grows without bound).
    check_error : float
        max |N_closed - N_cramer| / max |N_closed| [-].
    """

    output: str
    input: str
    numerator: np.ndarray
    numerator_cramer: np.ndarray
    denominator: np.ndarray
    zeros: np.ndarray
    static_gain: float
    check_error: float

    @property
    def poles(self) -> np.ndarray:
        """Roots of D(s) [1/s]."""
        return np.roots(self.denominator)

    def __call__(self, s):
        """G(s) for a complex frequency ``s`` (scalar or array) [1/s]."""
        return np.polyval(self.numerator, s) / np.polyval(self.denominator, s)

    @property
    def name(self) -> str:
        """E.g. ``phi/delta_a``."""
        return f"{self.output}/{self.input}"


@dataclass(frozen=True)
class RollFactor:
    """The phi/delta_a numerator as K (s^2 + 2 xi_rho omega_rho s + omega_rho^2).

    Attributes
    ----------
    K : float
        N1 of phi/delta_a [1/s^2 per rad] (the note's k).
    omega_rho, xi_rho : float or None
        Natural frequency [rad/s] and damping ratio [-] of the numerator quadratic; None when its
        zeros are real (omega_rho^2 <= 0 or xi_rho >= 1).
    omega_D, xi_D : float or None
        Dutch-roll natural frequency [rad/s] and damping ratio [-]; None when the roots hold no
        dutch-roll pair.
    omega_ratio, xi_ratio : float or None
        omega_rho / omega_D, xi_rho / xi_D [-].
    cancels : bool or None
        Both ratios within 1 +- ``CANCELLATION_BANDS[0]`` (see :data:`CANCELLATION_BANDS`).
    reading : str
        The note's reading of the ratios.
    """

    K: float
    omega_rho: float | None
    xi_rho: float | None
    omega_D: float | None
    xi_D: float | None
    omega_ratio: float | None
    xi_ratio: float | None
    cancels: bool | None
    reading: str


@dataclass(frozen=True)
class TransferSet:
    """The eight transfer functions of one flight condition.

    Attributes
    ----------
    derivatives : LateralDerivatives
    A, B : numpy.ndarray
        State (4, 4) and input (4, 2) matrices [SI].
    denominator : numpy.ndarray
        (1, A1, A2, A3, A4) = det(sI - A) (characteristic polynomial of A, from its eigenvalues).
    denominator_cramer : numpy.ndarray
        The same from det(sI - A) on a circle (independent check).
    roots : numpy.ndarray
        Eigenvalues of A [1/s] (complex, 4).
    pattern : flightmech.modal.RootPattern
        The named roots (kind "standard": spiral a, roll b, dutch roll u + iv).
    numerators : numpy.ndarray
        (4, 2, 4) closed form, output x input x (N0..N3).
    numerators_cramer : numpy.ndarray
        (4, 2, 4) by Cramer's rule.
    functions : tuple of TransferFunction
        The eight, in the order phi/da, phi/dr, beta/da, ... r/dr (output-major).
    roll_factor : RollFactor
    intermediates : dict
        :func:`closed_form_intermediates` at this condition (floats; per input as (da, dr)).
    """

    derivatives: LateralDerivatives
    A: np.ndarray
    B: np.ndarray
    denominator: np.ndarray
    denominator_cramer: np.ndarray
    roots: np.ndarray
    pattern: object
    numerators: np.ndarray
    numerators_cramer: np.ndarray
    functions: tuple[TransferFunction, ...]
    roll_factor: RollFactor
    intermediates: dict = field(default_factory=dict)

    def tf(self, output: str, input: str) -> TransferFunction:
        """The transfer function ``output/input`` (e.g. ``tf("phi", "delta_a")``)."""
        for f in self.functions:
            if f.output == output and f.input == input:
                return f
        raise KeyError(f"{output}/{input}")

    @property
    def factored_denominator(self) -> str:
        """D(s) as a product of its real and quadratic factors.

        In the standard pattern, in the note's order (s - a)(s - b)(s^2 + 2 xi_D omega_D s +
        omega_D^2): spiral, roll, dutch roll.
        """
        pat = self.pattern
        if getattr(pat, "kind", None) == "standard":
            z = complex(pat.dutch_roll)
            return (
                factored_text([complex(pat.spiral).real])
                + factored_text([complex(pat.roll).real])
                + factored_text([z, z.conjugate()])
            )
        return factored_text(self.roots)

    @property
    def inert_inputs(self) -> tuple[str, ...]:
        """Inputs whose column of B is zero (no control derivatives): their four G are 0."""
        return tuple(u for j, u in enumerate(INPUTS) if not np.any(self.B[:, j]))

    @property
    def static_gains(self) -> np.ndarray:
        """(4, 2) static gains G(0) [rad/rad, (rad/s)/rad]."""
        return np.array([[self.tf(o, i).static_gain for i in INPUTS] for o in OUTPUTS])


def _roll_factor(num_phi_da: np.ndarray, pattern) -> RollFactor:
    """omega_rho, xi_rho of the phi/delta_a numerator and the note's reading (note 001 §7)."""
    _, K, n2, n3 = (float(x) for x in num_phi_da)
    omega_rho = xi_rho = None
    if K != 0.0:
        w2 = n3 / K  # note 001 §7, omega_rho^2 = (Yd T_b - Y T_d - Q_bd cos(th - al)) / Dth
        two_xw = n2 / K  # 2 xi_rho omega_rho = (Yd B_th - Y Dth + T_d) / Dth
        if w2 > 0:
            w = float(np.sqrt(w2))
            x = two_xw / (2 * w)
            if abs(x) < 1.0:
                omega_rho, xi_rho = w, float(x)
    from .modal import NEUTRAL_TOL

    dr = getattr(pattern, "dutch_roll", None)
    omega_D = xi_D = None
    if dr is not None and abs(complex(dr).imag) > 0:
        z = complex(dr)
        omega_D = abs(z)
        scale = max((abs(complex(r)) for r in getattr(pattern, "roots", ())), default=omega_D)
        # an undamped (neutral) dutch roll: xi_D is zero, not the -4e-17 of rounding
        xi_D = 0.0 if abs(z.real) <= NEUTRAL_TOL * scale else -z.real / omega_D
    w_ratio = x_ratio = cancels = None
    if omega_rho is not None and omega_D is not None:
        w_ratio = omega_rho / omega_D
        x_ratio = xi_rho / xi_D if xi_D != 0 else None
    if not np.any(num_phi_da):
        reading = "phi/delta_a is identically zero (no aileron derivatives): nothing to factor"
    elif K == 0.0:
        reading = "the ailerons produce no s^2 term in phi: the quadratic factor does not exist"
    elif omega_rho is None:
        reading = (
            "the zeros of phi/delta_a are real: they cannot cancel the dutch-roll pair, "
            "so aileron inputs excite the dutch roll in bank"
        )
    elif omega_D is None:
        reading = (
            "no dutch-roll pair among the roots ("
            + str(getattr(pattern, "kind", ""))
            + "): the ratios are undefined"
        )
    elif xi_D == 0:
        reading = (
            f"omega_rho/omega_D = {w_ratio:.4g}; the dutch roll is undamped (xi_D = 0, a neutral "
            f"pair), so xi_rho/xi_D is undefined: the zeros cancel its poles only if xi_rho is "
            f"0 as well (here {xi_rho:.4g})"
        )
    else:
        dev = max(abs(w_ratio - 1), abs(x_ratio - 1) if x_ratio is not None else np.inf)
        xr = "undefined" if x_ratio is None else f"{x_ratio:.4g}"
        ratios = f"omega_rho/omega_D = {w_ratio:.4g}, xi_rho/xi_D = {xr}"
        cancels = bool(dev <= CANCELLATION_BANDS[0])
        if cancels:
            reading = (
                f"{ratios}: close to 1, the phi/delta_a zeros nearly cancel the dutch-roll "
                "poles, so the ailerons hardly excite the dutch roll (desirable, note 001 §7)"
            )
        elif dev <= CANCELLATION_BANDS[1]:
            reading = (
                f"{ratios}: near 1, the phi/delta_a zeros partly cancel the dutch-roll poles; "
                "aileron inputs excite the dutch roll only weakly in bank (note 001 §7)"
            )
        else:
            reading = (
                f"{ratios}: away from 1, the zeros do not cancel the dutch-roll poles and "
                "aileron inputs excite the dutch roll in bank (note 001 §7)"
            )
    return RollFactor(
        K=K,
        omega_rho=omega_rho,
        xi_rho=xi_rho,
        omega_D=omega_D,
        xi_D=xi_D,
        omega_ratio=w_ratio,
        xi_ratio=x_ratio,
        cancels=cancels,
        reading=reading,
    )


def origin_roots(roots) -> int:
    """How many roots lie at the origin to rounding: ``|s| <= NEUTRAL_TOL max|s|``.

    The tolerance is that of the neutral root of :mod:`flightmech.modal` (``NEUTRAL_TOL``
    = 1e-10): eigenvalues of A carry an absolute error of about 1e-16 max|s|, so a root below it
    is known to no better than 1e-6 of itself, and its sign is rounding.
    """
    from .modal import NEUTRAL_TOL

    r = np.abs(np.asarray(roots, dtype=complex))
    scale = float(np.max(r)) if r.size else 0.0
    return int(np.sum(r <= NEUTRAL_TOL * scale)) if scale > 0 else int(r.size)


def static_gain(numerator, denominator, roots) -> float:
    """G(0) of N(s)/D(s), with a root of D at the origin handled [rad/rad or (rad/s)/rad].

    Without a root at the origin, ``G(0) = N3 / A4`` (note 001 §7). When D has k roots at the
    origin (:func:`origin_roots`; a neutral spiral gives k = 1 and A4 = 0 to rounding), D = s^k
    D_k(s) and G(0) is the limit after cancelling the factors s that N shares: N has a zero at
    the origin when its lowest coefficient is zero to the same rounding,
    ``|N_j| <= NEUTRAL_TOL max_i |N_i| rho^(j-i)`` with rho = max|s|. If N shares all k factors,
    G(0) = N_(3-k) / A_(4-k) (p/delta_a with a neutral spiral: N2/A3, the steady roll rate per
    unit aileron); if it shares more, 0; if fewer, ``inf`` — no static gain: a step input makes
    the output grow without bound (with k = 1, as a ramp of slope N3/A3 per unit input).

    Parameters
    ----------
    numerator : array_like
        (N0, N1, N2, N3).
    denominator : array_like
        (1, A1, A2, A3, A4).
    roots : array_like
        Roots of the denominator [1/s].
    """
    from .modal import NEUTRAL_TOL

    n = np.asarray(numerator, dtype=float)
    den = np.asarray(denominator, dtype=float)
    k = origin_roots(roots)
    if k == 0:
        return float(n[3] / den[4])  # note 001 §7: G(0) = N3 / A4
    rho = float(np.max(np.abs(roots)))
    m = 0  # zeros of N at the origin
    while m < n.size:
        j = n.size - 1 - m  # coefficient of s^m
        size = max(abs(n[i]) * rho ** (j - i) for i in range(j + 1))
        if size == 0 or abs(n[j]) > NEUTRAL_TOL * size:
            break
        m += 1
    if m == n.size:  # N = 0: an inert input, the gain is 0
        return 0.0
    if m < k:
        return math.inf
    if m > k:
        return 0.0
    return float(n[3 - k] / den[4 - k])  # G(0) of N/s^k over D/s^k


def transfer_functions(d: LateralDerivatives) -> TransferSet:
    """The eight transfer functions at one flight condition, by two routes, checked.

    Parameters
    ----------
    d : LateralDerivatives
        Primed derivatives at one condition (scalars).

    Returns
    -------
    TransferSet

    Raises
    ------
    AnalysisError
        When the closed-form and the Cramer numerators (or the two denominators) disagree by more
        than :data:`CHECK_TOLERANCE` relative to the largest coefficient.

    References
    ----------
    note 001 §7; docs/model.md §5 and case R6.
    """
    from .modal import name_roots

    A = np.asarray(d.state_matrix(), dtype=float)
    B = np.asarray(d.input_matrix(), dtype=float)
    if A.shape != (4, 4):
        raise ValueError("transfer_functions needs derivatives at one condition (scalars)")
    roots = np.linalg.eigvals(A)
    roots = np.sort_complex(roots)
    den = np.real(np.poly(roots))
    den_c = characteristic_polynomial_cramer(A)
    den_err = float(np.max(np.abs(den - den_c)) / np.max(np.abs(den)))
    if den_err > CHECK_TOLERANCE:
        raise AnalysisError(
            "characteristic polynomial check failed: det(sI - A) from the eigenvalues "
            f"{den.tolist()} and from Cramer's evaluation {den_c.tolist()} differ by "
            f"{den_err:.2e} relative (expected <= {CHECK_TOLERANCE:g})"
        )
    num = numerators_closed_form(d)
    num_c = numerators_cramer(A, B)
    pattern = name_roots(roots, state_matrix=A)
    funcs = []
    for i, o in enumerate(OUTPUTS):
        for j, u in enumerate(INPUTS):
            n = num[i, j]
            nc = num_c[i, j]
            scale = float(np.max(np.abs(n)))
            err = float(np.max(np.abs(n - nc)) / scale) if scale > 0 else float(np.max(np.abs(nc)))
            if err > CHECK_TOLERANCE:
                raise AnalysisError(
                    f"numerator check failed for {o}/{u}: closed form (note 001 §7) "
                    f"{n.tolist()} and Cramer's rule {nc.tolist()} differ by {err:.2e} "
                    f"relative (expected <= {CHECK_TOLERANCE:g})"
                )
            trimmed = _trim_poly(n)
            zeros = np.roots(trimmed) if trimmed.size > 1 else np.zeros(0, dtype=complex)
            gain = static_gain(n, den, roots)
            funcs.append(
                TransferFunction(
                    output=o,
                    input=u,
                    numerator=n.copy(),
                    numerator_cramer=nc.copy(),
                    denominator=den.copy(),
                    zeros=np.asarray(zeros, dtype=complex),
                    static_gain=gain,
                    check_error=err,
                )
            )
    inter = {k: np.asarray(v, dtype=float) for k, v in closed_form_intermediates(d).items()}
    return TransferSet(
        derivatives=d,
        A=A,
        B=B,
        denominator=den,
        denominator_cramer=den_c,
        roots=roots,
        pattern=pattern,
        numerators=num,
        numerators_cramer=num_c,
        functions=tuple(funcs),
        roll_factor=_roll_factor(num[0, 0], pattern),
        intermediates=inter,
    )
