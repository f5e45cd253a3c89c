"""Polynomials in ascending powers of s, as rig files and the seed paper write them.

``c = [c0, c1, c2, ...]`` means ``c0 + c1 s + c2 s**2 + ...``.  Coefficients of
actuator models span 1 to 1e-20, so nothing here drops a coefficient for being
small: only exact zeros at the top are trimmed.  Roots are found after scaling
``s = w0 p`` so that the scaled coefficients are of comparable size.
"""
from __future__ import annotations

import numpy as np


def as_coefficients(values) -> np.ndarray:
    """Ascending coefficients as a 1-D float array with exact top zeros removed.

    Examples
    --------
    >>> as_coefficients([1.0, 2.0, 0.0])
    array([1., 2.])
    """
    c = np.atleast_1d(np.asarray(values, dtype=float))
    if c.ndim != 1 or c.size == 0:
        raise ValueError("coefficients must be a non-empty 1-D sequence")
    if not np.all(np.isfinite(c)):
        raise ValueError("coefficients must be finite")
    nz = np.flatnonzero(c)
    if nz.size == 0:
        return np.zeros(1)
    return c[: nz[-1] + 1].copy()


def degree(c: np.ndarray) -> int:
    """Degree of an ascending polynomial (0 for a constant, also for zero)."""
    return len(as_coefficients(c)) - 1


def polyval(c: np.ndarray, s) -> np.ndarray:
    """Evaluate ascending coefficients ``c`` at (complex) ``s`` by Horner's rule.

    Examples
    --------
    >>> float(polyval([1.0, 0.0, 1.0], 2.0))
    5.0
    """
    c = np.asarray(c, dtype=float)
    s = np.asarray(s)
    out = np.zeros(s.shape, dtype=np.result_type(s, float)) + c[-1]
    for coef in c[-2::-1]:
        out = out * s + coef
    return out[()] if out.ndim == 0 else out


def natural_scale(c: np.ndarray) -> float:
    """A frequency ``w0`` that makes ``c_k w0**k`` of comparable size (rad/s).

    It is the geometric mean of the root magnitudes, ``|c0/cn|**(1/n)``, with
    leading or trailing zero roots left out.  Returns 1 for constants and for
    the zero polynomial (a channel that is absent, such as an actuator without a
    motion term, has transfer function 0).
    """
    c = as_coefficients(c)
    nz = np.flatnonzero(c)
    if nz.size == 0:
        return 1.0
    lo, hi = nz[0], nz[-1]
    if hi == lo:
        return 1.0
    return float(abs(c[lo] / c[hi]) ** (1.0 / (hi - lo)))


def scaled(c: np.ndarray, w0: float) -> np.ndarray:
    """Coefficients of ``c(w0 p)`` in ``p``."""
    c = as_coefficients(c)
    return c * w0 ** np.arange(len(c))


def roots(c: np.ndarray) -> np.ndarray:
    """Roots of an ascending polynomial, found in scaled frequency.

    Examples
    --------
    >>> np.sort(roots([2.0, -3.0, 1.0]).real)
    array([1., 2.])
    """
    c = as_coefficients(c)
    if len(c) == 1:
        return np.zeros(0, dtype=complex)
    w0 = natural_scale(c)
    p = scaled(c, w0)
    p = p / np.max(np.abs(p))
    r = np.roots(p[::-1]).astype(complex) * w0
    return _clean_conjugates(r)


def from_roots(r, gain: float = 1.0) -> np.ndarray:
    """Ascending coefficients of ``gain * prod(s - r_i)`` (real for conjugate roots)."""
    c = np.array([1.0 + 0j])
    for root in np.asarray(r, dtype=complex):
        c = np.convolve(c, [-root, 1.0])
    c = gain * c
    if np.any(np.abs(c.imag) > 1e-9 * np.max(np.abs(c))):
        raise ValueError("roots are not closed under complex conjugation")
    return c.real.copy()


def _clean_conjugates(r: np.ndarray) -> np.ndarray:
    """Make nearly-real roots real and pair conjugates exactly (numerical noise)."""
    r = np.asarray(r, dtype=complex).copy()
    tol = 1e-10 * np.maximum(np.abs(r), 1e-300)
    r[np.abs(r.imag) <= tol] = r[np.abs(r.imag) <= tol].real
    return r
