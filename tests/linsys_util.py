"""Shared helpers of the linear-system layer's tests: systems built from the axes' matrices,
random systems, and comparisons with stated tolerances."""

from __future__ import annotations

import numpy as np

import flightmech as fm
from flightmech.signals import Signal
from flightmech.system import LinearSystem, OutputRow, linear_system

LATERAL_STATES = (
    Signal("phi", "rad"),
    Signal("beta", "rad"),
    Signal("p", "rad/s"),
    Signal("r", "rad/s"),
)
LATERAL_INPUTS = (Signal("delta_a", "rad"), Signal("delta_r", "rad"))
LONG_STATES = (
    Signal("u", "m/s"),
    Signal("alpha", "rad"),
    Signal("q", "rad/s"),
    Signal("theta", "rad"),
)


def lateral_system(aircraft, condition=None) -> LinearSystem:
    """The lateral A, B of today's API as a LinearSystem (outputs: the states)."""
    d = fm.derivatives(aircraft, condition)
    A, B = np.asarray(d.state_matrix()), np.asarray(d.input_matrix())
    return linear_system(A, B, states=LATERAL_STATES, inputs=LATERAL_INPUTS)


def longitudinal_system(aircraft, condition=None) -> LinearSystem:
    """The longitudinal A, B as a LinearSystem with the outputs of today's elevator functions:
    the states, gamma = theta - alpha and n_z = (V/g)(q - alpha') (alpha' = A_alpha x + B_alpha
    delta_e: a C row and a D term)."""
    d = fm.longitudinal_derivatives(aircraft, condition)
    A, B = np.asarray(d.state_matrix()), np.asarray(d.input_matrix())
    V, g = float(d.V), float(d.g)
    sys = linear_system(A, B, states=LONG_STATES, inputs=[("delta_e", "rad")])
    ia = sys.index("states", "alpha")
    return sys.with_outputs(
        [
            OutputRow(Signal("gamma", "rad"), {"theta": 1.0, "alpha": -1.0}),
            OutputRow(Signal("n_z", ""), (V / g) * (np.eye(4)[2] - A[ia]), -(V / g) * B[ia]),
        ]
    )


def random_system(seed: int, n: int, m: int, p: int, *, stable: bool | None = None, name: str = ""):
    """A random system with entries of order 1 (``stable``: True shifts every root into the
    left half-plane, False puts one into the right, None leaves them as drawn)."""
    rng = np.random.default_rng(seed)
    A = rng.normal(size=(n, n))
    if stable is not None and n:
        top = float(np.max(np.linalg.eigvals(A).real))
        A -= (top + 0.5) * np.eye(n) if stable else (top - 0.5) * np.eye(n)
    B, C = rng.normal(size=(n, m)), rng.normal(size=(p, n))
    D = rng.normal(size=(p, m)) * (rng.random() < 0.5)
    pre = f"{name}_" if name else ""
    return linear_system(
        A, B, C, D,
        states=[f"{pre}x{i}" for i in range(n)],
        inputs=[f"{pre}u{j}" for j in range(m)],
        outputs=[f"{pre}y{i}" for i in range(p)],
    )  # fmt: skip


def same_roots(a, b, tol: float) -> bool:
    """True when the multisets ``a`` and ``b`` match root for root within ``tol`` (greedy
    nearest matching, enough for roots separated by more than 2 tol)."""
    a, b = list(np.asarray(a, complex)), list(np.asarray(b, complex))
    if len(a) != len(b):
        return False
    for z in a:
        k = int(np.argmin([abs(z - w) for w in b]))
        if abs(z - b[k]) > tol:
            return False
        b.pop(k)
    return True


def padded(c, size: int) -> np.ndarray:
    """Coefficients (highest first) padded with leading zeros to ``size``."""
    c = np.asarray(c, dtype=float)
    return np.concatenate([np.zeros(size - c.size), c])


def relative(a, b) -> float:
    """max|a - b| / max|b| (max|a - b| when b is all zero)."""
    a, b = np.asarray(a), np.asarray(b)
    scale = float(np.max(np.abs(b))) if b.size else 0.0
    diff = float(np.max(np.abs(a - b))) if b.size else 0.0
    return diff / scale if scale > 0 else diff
