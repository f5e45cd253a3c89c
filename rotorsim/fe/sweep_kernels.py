"""Numba kernel: synchronous dynamic-stiffness solves for many speeds in one call.

For each speed it fills Z = K - w^2 M + i w (C + w G) + w Kc (plus speed-dependent
bearing entries; Kc is the circulatory stiffness of internal damping) into
row-oriented band storage and solves Z Q = w^2 F by Gaussian elimination with
partial pivoting inside the band.  LAPACK's zgbsv does the same, but for a
bandwidth of 7-11 its per-column BLAS calls cost more than the arithmetic; one
compiled loop over all speeds avoids that.  The plain twin is
:func:`sweep_solve_lapack`, which the tests compare against.

Row storage: ``R[i, c - i + kl]`` holds A[i, c]; width 2 kl + ku + 1 leaves room
for the fill-in that row interchanges bring (upper bandwidth kl + ku).
"""
from __future__ import annotations

import numpy as np
from numba import njit

from .banded import solve_band


def band_to_rows(ab: np.ndarray, bw: int) -> np.ndarray:
    """LAPACK column band ``ab[bw + i - j, j]`` -> row band ``rows[i, j - i + bw]``."""
    n = ab.shape[1]
    rows = np.zeros((n, 2 * bw + 1), dtype=ab.dtype)
    for r in range(2 * bw + 1):
        off = bw - r                       # j - i
        i = np.arange(max(0, -off), min(n, n - off))
        rows[i, off + bw] = ab[r, i + off]
    return rows


@njit(cache=True)
def _solve_rows(R, kl, ku, b):
    """Solve in place: R (n, 2kl+ku+1) row band, b (n,) overwritten by x. Returns 0 or 1+pivot.

    ``ext[i]`` tracks the last column that row i can hold a non-zero in: i + ku
    at first, widened only by the row interchanges that actually happen, so that
    without pivoting the updates stop at the original band (half the work of
    updating out to j + kl + ku every time).
    """
    n = R.shape[0]
    ext = np.empty(n, dtype=np.int64)
    row = np.empty(2 * kl + ku + 2, dtype=R.dtype)   # pivot row, copied: no aliasing in the update
    for i in range(n):
        ext[i] = min(n - 1, i + ku)
    for j in range(n):
        last = min(n - 1, j + kl)
        p = j
        # |re| + |im| as the pivot size, as LAPACK's izamax does: no square roots
        best = abs(R[j, kl].real) + abs(R[j, kl].imag)
        for i in range(j + 1, last + 1):
            z = R[i, j - i + kl]
            v = abs(z.real) + abs(z.imag)
            if v > best:
                best = v
                p = i
        if best == 0.0:
            return j + 1
        if p != j:
            cmax = max(ext[j], ext[p])
            for c in range(j, cmax + 1):
                dj = c - j + kl
                dp = c - p + kl
                t = R[j, dj]
                R[j, dj] = R[p, dp]
                R[p, dp] = t
            ext[j] = cmax
            ext[p] = cmax
            t = b[j]
            b[j] = b[p]
            b[p] = t
        inv = 1.0 / R[j, kl]
        cmax = ext[j]
        m = cmax - j
        for c in range(1, m + 1):
            row[c] = R[j, kl + c]
        for i in range(j + 1, last + 1):
            l = R[i, j - i + kl] * inv
            if l != 0.0:
                o = j - i + kl
                for c in range(1, m + 1):
                    R[i, o + c] -= l * row[c]
                b[i] -= l * b[j]
                if cmax > ext[i]:
                    ext[i] = cmax
    for j in range(n - 1, -1, -1):
        s = b[j]
        for c in range(j + 1, ext[j] + 1):
            s -= R[j, c - j + kl] * b[c]
        b[j] = s / R[j, kl]
    return 0


@njit(cache=True)
def sweep_solve(Kr, Mr, Cr, Gr, KCr, bw, omegas, F, k_rows, k_cols, k_vals, c_rows, c_cols, c_vals,
                out_dofs, out):
    """Fill ``out[s, :] = Q[out_dofs]`` for every speed; returns the failed-speed count.

    ``*_vals`` are (n_speeds, n_entries) signed speed-dependent coefficients.  A
    singular Z (an undamped resonance hit exactly) leaves NaN in that row.
    """
    n = Kr.shape[0]
    width = 3 * bw + 1
    R = np.empty((n, width), dtype=np.complex128)
    b = np.empty(n, dtype=np.complex128)
    failed = 0
    for s in range(omegas.shape[0]):
        w = omegas[s]
        if w == 0.0:
            out[s, :] = 0.0
            continue
        for i in range(n):
            for d in range(2 * bw + 1):
                R[i, d] = (Kr[i, d] + w * KCr[i, d] - w * w * Mr[i, d]
                           + 1j * w * (Cr[i, d] + w * Gr[i, d]))
            for d in range(2 * bw + 1, width):
                R[i, d] = 0.0
            b[i] = w * w * F[i]
        for e in range(k_rows.shape[0]):
            R[k_rows[e], k_cols[e] - k_rows[e] + bw] += k_vals[s, e]
        for e in range(c_rows.shape[0]):
            R[c_rows[e], c_cols[e] - c_rows[e] + bw] += 1j * w * c_vals[s, e]
        if _solve_rows(R, bw, bw, b) != 0:
            failed += 1
            for k in range(out_dofs.shape[0]):
                out[s, k] = np.nan
            continue
        for k in range(out_dofs.shape[0]):
            out[s, k] = b[out_dofs[k]]
    return failed


def sweep_solve_lapack(Kab, Mab, Cab, Gab, KCab, bw, omegas, F, k_rows, k_cols, k_vals, c_rows, c_cols,
                       c_vals, out_dofs, out):
    """Plain twin of :func:`sweep_solve`: column band storage and LAPACK zgbsv per speed."""
    failed = 0
    for s, w in enumerate(omegas):
        if w == 0.0:
            out[s] = 0.0
            continue
        Z = Kab + w * KCab - w * w * Mab + 1j * w * (Cab + w * Gab)
        np.add.at(Z, (bw + k_rows - k_cols, k_cols), k_vals[s])
        np.add.at(Z, (bw + c_rows - c_cols, c_cols), 1j * w * c_vals[s])
        try:
            out[s] = solve_band(Z, bw, w * w * F)[out_dofs]
        except np.linalg.LinAlgError:
            failed += 1
            out[s] = np.nan
    return failed
