"""Well-conditioned realizations of transfer functions, and minimality checks.

A transfer function with coefficients from 1 to 1e-20 must never go through a
companion form of its raw polynomials: the companion matrix of such a polynomial
has entries ~1e20 and its eigenvalues are lost.  Instead:

1. poles and zeros are found in scaled frequency (``s = w0 p``);
2. they are grouped into first- and second-order sections with real
   coefficients, each zero pair placed with the nearest poles;
3. each section is realized in its own frequency scale, where its coefficients
   are of order one, and the sections are connected in series;
4. the states are rescaled by powers of two (exact in floating point) so that
   rows and columns of the system matrix have comparable size.
"""
from __future__ import annotations

import numpy as np

from . import polynomials as poly
from .statespace import StateSpace, gain, series
from .transfer import TransferFunction


def _factors(r: np.ndarray) -> list[np.ndarray]:
    """Real factors (ascending, monic) of degree 1 or 2 for the roots ``r``.

    Real roots are merged two by two into quadratics, leaving at most one linear
    factor, so that sections can be paired without running out of room.
    """
    r = np.asarray(r, dtype=complex)
    real = np.sort(r[r.imag == 0].real)
    upper = r[r.imag > 0]
    out = [np.array([abs(z) ** 2, -2.0 * z.real, 1.0]) for z in upper]
    # neighbouring real roots together, so that each quadratic spans little range
    for i in range(0, len(real) - 1, 2):
        a, b = real[i], real[i + 1]
        out.append(np.array([a * b, -(a + b), 1.0]))
    if len(real) % 2:
        out.append(np.array([-real[-1], 1.0]))
    if len(upper) != np.count_nonzero(r.imag < 0):
        raise ValueError("complex roots are not in conjugate pairs")
    return out


def _factor_roots(f: np.ndarray) -> np.ndarray:
    return poly.roots(f)


def _distance(fz: np.ndarray, fp: np.ndarray) -> float:
    rz, rp = _factor_roots(fz), _factor_roots(fp)
    return float(min(abs(a - b) for a in rz for b in rp))


def _normalize(f: np.ndarray, w_ref: float) -> tuple[np.ndarray, float]:
    """Scale a factor to order one: returns (f / c, c) with c = product of root sizes."""
    c = 1.0
    for root in _factor_roots(f):
        c *= abs(root) if abs(root) > 0 else w_ref
    return f / c, c


def _section(num: np.ndarray, den: np.ndarray, w_ref: float) -> StateSpace:
    """Realize ``num/den`` (degree of den 1 or 2, num not above it) in its own scale."""
    w = poly.natural_scale(den) if den[0] != 0 else (
        abs(den[1] / den[2]) if len(den) == 3 and den[1] != 0 else w_ref)
    if w == 0:
        w = w_ref
    d = poly.scaled(den, w)
    nn = np.zeros(len(d))
    ns = poly.scaled(num, w) if np.any(num) else np.zeros(1)
    nn[: len(ns)] = ns
    lead = d[-1]
    a, b = d / lead, nn / lead
    k = len(d) - 1
    Ap = np.zeros((k, k))
    if k == 2:
        Ap[0, 1] = 1.0
    Ap[-1, :] = -a[:-1]
    Bp = np.zeros((k, 1))
    Bp[-1, 0] = 1.0
    Cp = (b[:-1] - b[-1] * a[:-1]).reshape(1, k)
    # p = s / w: C (p I - A')^-1 B' = C (s I - w A')^-1 w B'
    return StateSpace(w * Ap, w * Bp, Cp, [[b[-1]]])


def _assign(zf: list[np.ndarray], pf: list[np.ndarray]) -> list[list[np.ndarray]]:
    """For each pole factor, the zero factors it carries (nearest first, room permitting)."""
    room = [len(p) - 1 for p in pf]
    carried: list[list[np.ndarray]] = [[] for _ in pf]
    for z in sorted(zf, key=lambda f: -len(f)):
        dz = len(z) - 1
        options = [i for i in range(len(pf)) if room[i] >= dz]
        best = min(options, key=lambda i: _distance(z, pf[i]))
        carried[best].append(z)
        room[best] -= dz
    return carried


def _cancel(zeros: np.ndarray, poles: np.ndarray, rtol: float = 1e-9):
    """Drop roots common to numerator and denominator (a non-minimal input)."""
    zeros, poles = list(zeros), list(poles)
    for z in list(zeros):
        for i, p in enumerate(poles):
            if abs(z - p) <= rtol * max(abs(p), 1e-300):
                zeros.remove(z)
                poles.pop(i)
                break
    return np.array(zeros, dtype=complex), np.array(poles, dtype=complex)


def realize(h: TransferFunction) -> StateSpace:
    """A minimal, well-conditioned state-space realization of a proper ``h``.

    Examples
    --------
    >>> from rotorsim.lti import tf
    >>> g = tf([5.2e-7, 0.0, 2.8e-17], [1.0, 8.843e-6, 1.784e-9, 4.35e-16, 8.26e-20])
    >>> sys = realize(g)
    >>> sys.n_states
    4
    >>> bool(abs(sys(1j * 2e4)[0, 0] / g(1j * 2e4) - 1) < 1e-9)
    True
    """
    if not h.is_proper():
        raise ValueError("improper transfer function: numerator degree exceeds denominator's")
    if not np.any(h.num):
        return gain([[0.0]])
    if h.order == 0:
        return gain([[h.num[0] / h.den[0]]])
    w_ref = h.natural_scale()
    zeros, poles = _cancel(h.zeros(), h.poles())
    zf, pf = _factors(zeros), _factors(poles)
    k = h.gain()
    scaled_z, scaled_p = [], []
    for f in zf:
        g, c = _normalize(f, w_ref)
        scaled_z.append(g)
        k *= c
    for f in pf:
        g, c = _normalize(f, w_ref)
        scaled_p.append(g)
        k /= c
    if not scaled_p:
        return gain([[k]])
    # highest-Q sections last, where the signal has already been shaped by the others
    order = sorted(range(len(scaled_p)), key=lambda i: _quality(scaled_p[i]))
    scaled_p = [scaled_p[i] for i in order]
    carried = _assign(scaled_z, scaled_p)
    sys = None
    for p, zs in zip(scaled_p, carried):
        num = np.array([1.0])
        for z in zs:
            num = np.convolve(num, z)
        sec = _section(num, p, w_ref)
        sys = sec if sys is None else series(sys, sec)
    sys = StateSpace(sys.A, sys.B, k * sys.C, k * sys.D)
    return balance(sys)


def _quality(f: np.ndarray) -> float:
    if len(f) < 3 or f[1] == 0:
        return np.inf if len(f) == 3 else 0.0
    return float(np.sqrt(abs(f[0] * f[2])) / abs(f[1]))


def balance(sys: StateSpace, iterations: int = 50) -> StateSpace:
    """Diagonal state scaling by powers of two so that ``[[A, B], [C, D]]`` is balanced.

    The inputs and outputs keep their units; only the states are rescaled, and
    by powers of two so that no rounding is introduced.
    """
    n = sys.n_states
    if n == 0:
        return sys
    A, B, C = sys.A.copy(), sys.B.copy(), sys.C.copy()
    d = np.ones(n)
    for _ in range(iterations):
        changed = False
        for i in range(n):
            off = np.abs(A[i, :]).sum() - abs(A[i, i]) + np.abs(B[i, :]).sum()
            col = np.abs(A[:, i]).sum() - abs(A[i, i]) + np.abs(C[:, i]).sum()
            if off == 0 or col == 0:
                continue
            f = 2.0 ** np.round(0.5 * np.log2(off / col))
            if f != 1.0:
                # x_i = f z_i: row i divided by f, column i multiplied by f
                A[i, :] /= f
                A[:, i] *= f
                B[i, :] /= f
                C[:, i] *= f
                d[i] *= f
                changed = True
        if not changed:
            break
    # one common factor for all states (A unchanged): input and output sides of equal size,
    # so that a weak channel beside a strong one is not mistaken for numerical noise
    nb, nc = np.linalg.norm(B), np.linalg.norm(C)
    if nb > 0 and nc > 0:
        f = 2.0 ** np.round(0.5 * np.log2(nb / nc))
        B, C = B / f, C * f
    return StateSpace(A, B, C, sys.D)
