"""When a pole counts as growing: the one rule of every instability verdict.

A pole ``lambda`` grows when

    Re(lambda) > 1e-9 |lambda|                              and, for a pole near zero,
    Re(lambda) > sqrt(eps) max|lambda|     (near zero: |lambda| < 100 sqrt(eps) max|lambda|)

over the poles of the same system.  The first is the damping-ratio tolerance
(``zeta < -1e-9``): an undamped shaft mode computes with a real part of round-off size
relative to its own frequency.  The second is the accuracy of a dense eigen solution
near zero: a free-free rotor's rigid-body modes are a defective double eigenvalue at 0,
which a backward-stable solver returns within ``sqrt(eps ||A||)``, about
``sqrt(eps) max|lambda|`` for a second-order system's first-order matrix (1.5e-8 of the
largest pole: 3.6e-3 1/s on a 1 m free-free shaft whose poles reach 2.4e5 rad/s, where
the rigid-body modes came out at |lambda| ~ 1e-3 rad/s with real parts of +1.9e-4 1/s).
Poles that small are indistinguishable from zero; every other pole is judged by its
damping ratio alone, so onsets keep their precision.  ``stability``, the sweep and run-up warnings, the report and
``linearize`` all use :func:`growing`.
"""
from __future__ import annotations

import numpy as np

RELATIVE = 1e-9
FLOOR = float(np.sqrt(np.finfo(float).eps))


def growing(lam) -> np.ndarray:
    """Boolean mask: which of the poles ``lam`` (one system's) grow."""
    lam = np.asarray(lam, complex).reshape(-1)
    if not lam.size:
        return np.zeros(0, bool)
    mag = np.abs(lam)
    floor = FLOOR * float(np.max(mag))
    return (lam.real > RELATIVE * mag) & ((mag >= 100.0 * floor) | (lam.real > floor))


def damping_ratios(lam) -> np.ndarray:
    """``-Re/|lambda|``, with the round-off the rule forgives read as exactly 0."""
    lam = np.asarray(lam, complex).reshape(-1)
    zeta = -lam.real / np.maximum(np.abs(lam), 1e-300)
    zeta[(zeta < 0) & ~growing(lam)] = 0.0
    zeta[np.abs(zeta) < RELATIVE] = 0.0
    return zeta


def any_growing(lam) -> bool:
    return bool(np.any(growing(lam)))


def growth_excess(lam) -> float:
    """How far the fastest-growing pole is past the rule, in 1/s: > 0 exactly when
    :func:`any_growing`.  Continuous in the poles, so an onset can be found as its root."""
    lam = np.asarray(lam, complex).reshape(-1)
    if not lam.size:
        return -np.inf
    mag = np.abs(lam)
    floor = FLOOR * float(np.max(mag))
    excess = lam.real - RELATIVE * mag
    near_zero = mag < 100.0 * floor
    excess[near_zero] = np.minimum(excess[near_zero], lam.real[near_zero] - floor)
    return float(np.max(excess))
