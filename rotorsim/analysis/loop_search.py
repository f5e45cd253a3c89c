"""Crossings and peaks of loop responses on a frequency grid, refined by local solves.

Every function here works on many curves at once: ``f(points)`` evaluates a batch of
(curve, frequency) points in one call (one band-kernel call for the plant), so a
refinement step costs one solve for every speed and loop together.  The grid finds
brackets; the refinement works in ``log f`` (the grid is log-spaced):

- a crossing (a sign change of a smooth real function between two grid points) by the
  Illinois variant of regula falsi, which keeps the bracket (bisection's safety) and
  converges superlinearly; stopped when the bracket is below ``rtol`` in ``log f``;
- a peak (each of a curve's largest local maxima on the grid) by golden-section search
  on the two grid intervals around it, assuming one maximum there.  A resonance narrower than the grid
  spacing that does not raise any grid value above its neighbours is not seen: the grid's
  density decides that (the caller documents its grid).
"""
from __future__ import annotations

import numpy as np

GOLDEN = (np.sqrt(5.0) - 1.0) / 2.0


def sign_changes(values: np.ndarray, valid: np.ndarray | None = None):
    """(curve, k) of every sign change of ``values`` (n_curves, n_f) between k and k + 1
    (a value exactly 0 counts as a change on its left), where ``valid`` holds at both ends."""
    v = np.asarray(values, float)
    s = np.sign(v)
    change = (s[:, :-1] * s[:, 1:] < 0) | ((s[:, :-1] == 0) & (s[:, 1:] != 0))
    if valid is not None:
        change &= valid[:, :-1] & valid[:, 1:]
    return np.nonzero(change)


def local_maxima(values: np.ndarray, count: int):
    """(curve, k) of up to ``count`` largest local maxima of each row of ``values`` (an end
    counts when it is above its one neighbour)."""
    v = np.asarray(values, float)
    pad = np.pad(v, ((0, 0), (1, 1)), constant_values=-np.inf)
    is_max = (v >= pad[:, :-2]) & (v >= pad[:, 2:])
    ranked = np.argsort(np.where(is_max, -v, np.inf), axis=1, kind="stable")[:, :count]
    rows = np.repeat(np.arange(v.shape[0]), ranked.shape[1])
    keep = is_max[rows, ranked.reshape(-1)]
    return rows[keep], ranked.reshape(-1)[keep]


def refine_roots(func, curves, lo, hi, f_lo, f_hi, rtol: float = 1e-13, max_iter: int = 80) -> np.ndarray:
    """Roots of ``func(curves, x) -> values`` in the brackets ``[lo, hi]`` (x = log f) where
    the values ``f_lo``, ``f_hi`` have opposite signs (Illinois regula falsi, all at once)."""
    lo, hi = np.array(lo, float), np.array(hi, float)
    f_lo, f_hi = np.array(f_lo, float), np.array(f_hi, float)
    side = np.zeros(lo.size, int)
    x = 0.5 * (lo + hi)
    for _ in range(max_iter):
        active = np.abs(hi - lo) > rtol * np.maximum(np.abs(lo), 1.0)
        if not np.any(active):
            break
        denom = f_hi - f_lo
        x = np.where(denom != 0, hi - f_hi * (hi - lo) / np.where(denom != 0, denom, 1.0), 0.5 * (lo + hi))
        x = np.clip(x, np.minimum(lo, hi), np.maximum(lo, hi))
        idx = np.flatnonzero(active)
        fx = np.zeros(lo.size)
        fx[idx] = func(curves[idx], x[idx])
        exact = active & (fx == 0)
        lo[exact] = hi[exact] = x[exact]
        left = active & ~exact & (np.sign(fx) == np.sign(f_lo))      # root in [x, hi]
        right = active & ~exact & ~left                             # root in [lo, x]
        # Illinois: halve the value kept twice on one side, so its end moves too
        f_hi[left & (side == 1)] *= 0.5
        f_lo[right & (side == -1)] *= 0.5
        lo[left], f_lo[left] = x[left], fx[left]
        hi[right], f_hi[right] = x[right], fx[right]
        side[left], side[right] = 1, -1
    return np.where(np.abs(hi - lo) <= rtol * np.maximum(np.abs(lo), 1.0), 0.5 * (lo + hi), x)


def refine_maxima(func, curves, lo, hi, n_iter: int = 26):
    """(x, value) of the maximum of ``func(curves, x)`` in each ``[lo, hi]`` (golden section)."""
    a, b = np.array(lo, float), np.array(hi, float)
    c = b - GOLDEN * (b - a)
    d = a + GOLDEN * (b - a)
    fc, fd = func(curves, c), func(curves, d)
    for _ in range(n_iter):
        keep_left = fc >= fd                     # the maximum is in [a, d]
        b = np.where(keep_left, d, b)
        a = np.where(keep_left, a, c)
        new = np.where(keep_left, b - GOLDEN * (b - a), a + GOLDEN * (b - a))
        fn = func(curves, new)
        c, d, fc, fd = (np.where(keep_left, new, d), np.where(keep_left, c, new),
                        np.where(keep_left, fn, fd), np.where(keep_left, fc, fn))
    best_c = fc >= fd
    return np.where(best_c, c, d), np.where(best_c, fc, fd)


def loop_peaks(curves_S, sigma, x, f, speeds, spin_of, loop_of, evaluate, extra, count: int = 3):
    """Largest refined peak (value, Hz) of each loop's |S_i| curve, then of each speed's sigma_max;
    ``extra`` = (loop curve, lo, hi, value, Hz) more loop candidates (from the refined grid),
    each also a candidate of its speed's sigma_max.  Curves: ``curves_S`` (speed x loop, n_f) of
    ``|S_i|`` and ``sigma`` (speed, n_f) on the log grid ``x = log f``; ``evaluate(spin, x) ->
    (L, S, D)`` as :func:`rotorsim.analysis.margins.margins` solves them."""
    nf, n_loop_curves = f.size, curves_S.shape[0]
    all_curves = np.vstack([curves_S, sigma])
    cand, kc = local_maxima(all_curves, count)
    lo, hi = x[np.maximum(kc - 1, 0)], x[np.minimum(kc + 1, nf - 1)]
    grid_v, grid_f = all_curves[cand, kc], f[kc]
    ec, elo, ehi, ev, ef = extra
    mimo_c = n_loop_curves + ec // (n_loop_curves // sigma.shape[0])
    cand, lo, hi = np.r_[cand, ec, mimo_c], np.r_[lo, elo, elo], np.r_[hi, ehi, ehi]
    grid_v, grid_f = np.r_[grid_v, ev, np.zeros(ec.size)], np.r_[grid_f, ef, ef]

    def peak_value(cc, xx):
        out = np.zeros(cc.size)
        per_loop = cc < n_loop_curves
        spin = np.where(per_loop, spin_of[np.minimum(cc, n_loop_curves - 1)],
                        speeds[np.maximum(cc - n_loop_curves, 0)])
        Lp, Sp, _ = evaluate(spin, xx)
        ii = np.flatnonzero(per_loop)
        out[ii] = np.abs(1.0 / (1.0 + Lp[ii, loop_of[cc[ii]]]))
        jj = np.flatnonzero(~per_loop)
        if jj.size:
            out[jj] = np.linalg.svd(Sp[jj], compute_uv=False)[:, 0]
        return out

    xp, vp = refine_maxima(peak_value, cand, lo, hi)
    better = vp >= grid_v
    vp, fp = np.where(better, vp, grid_v), np.where(better, np.exp(xp), grid_f)
    peak, peak_hz = np.full(all_curves.shape[0], -np.inf), np.zeros(all_curves.shape[0])
    for j in range(cand.size):           # the largest refined candidate of each curve
        if vp[j] > peak[cand[j]]:
            peak[cand[j]], peak_hz[cand[j]] = vp[j], fp[j]
    return peak, peak_hz
