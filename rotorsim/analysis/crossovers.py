"""Every crossover of many loop curves: a seeded frequency grid, bisected until no crossing can hide.

A loop gain ``L(i w)`` varies fast only near its poles and zeros close to the imaginary
axis (lightly damped modes): there a resonance or an antiresonance narrower than a fixed
grid's spacing can carry two crossings of ``|L| = 1`` (or of the negative real axis)
between two grid points on the same side, and a grid read misses both (issue 18: two gain
crossovers 0.3 % apart, the smaller phase margin lost).  So the grid is built in three steps:

1. **Seeds.**  The caller's log grid plus, for every pole below 0.1 damping it knows of (the
   open-loop plant's, the controller's and the broken loop's own, :func:`seed_frequencies`;
   :mod:`rotorsim.analysis.margins_poles`), its frequency and its neighbours at 0.5 and 1
   half-power half-widths ``|Re p|`` on either side: a resonance of any sharpness is sampled
   across its peak (a better damped one is wider than 10 % and the grid's 2.3 % steps see it).
2. **Bisection** (:func:`refine_grid`).  Each interval is halved while any of these holds:
   ``log L`` changes by more than 0.5 across it; its deviation from the chord, estimated
   from the second divided difference at its ends as ``|(log L)''| h^2 / 8``, exceeds 0.01
   (1 % in ``|L|``, 0.57 deg in phase); ``arg(1 + L)`` or ``arg det(I + L_others)`` turns by
   more than 45 deg (the Nyquist counts below need every turn resolved); or both ends lie on
   the same side of ``|L| = 1`` (or, left of the imaginary axis, of the real axis) closer to
   it than four times that deviation, the one way a pair of crossings fits between them.
   An interval stops at a relative width of 1e-10 (a tangency, a double root), or where
   ``|L| < 1e-4`` at both ends (80 dB below any crossing of ``|L| = 1``).
3. **Brackets.**  Every sign change on the refined grid brackets the crossings the caller
   refines (:func:`rotorsim.analysis.loop_search.refine_roots`).

Why that is enough: a single lightly damped pole or zero turns ``arg L`` by nearly 180 deg
across its half-power band, so between two points whose ``log L`` differs by less than 0.5 it
cannot hide; what can is a group whose turns cancel (a near pole-zero pair, two poles turning
360 deg together) none of whose poles is a seed.

Nyquist counts (:func:`windings`): with ``F(i w)`` real at ``w = 0`` and tending to 1 at the
top of the band, its counterclockwise encirclements of 0 over ``-inf < w < inf`` are
``Delta arg F / pi`` over ``0 <= w < inf`` (``F(-i w) = conj F(i w)`` for a real system), the
sum of the resolved turns between consecutive points.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .loop_search import refine_roots

LIGHT_DAMPING = 0.1                          # poles below this damping ratio seed the grid
SEED_OFFSETS = (-1.0, -0.5, 0.0, 0.5, 1.0)   # half-power half-widths
STEP_MAX = 0.5                               # |change of log L| across one interval
LINEAR_TOL = 0.01                            # deviation of log L from the chord
TURN_MAX = np.pi / 4                         # turn of 1 + L or det(I + L_others) per interval
PAIR_FACTOR = 4.0
X_TOL = 1e-10                                # narrowest interval, in log f
NEGLIGIBLE = 1e-4                            # |L| at both ends: 80 dB below any gain crossover
MAX_LEVELS = 60
TOP_CLOSE = 0.5                              # |F - 1| at the band's top for a Nyquist count


def seed_frequencies(poles, f_lo: float, f_hi: float) -> np.ndarray:
    """Hz in ``[f_lo, f_hi]``: each lightly damped pole's ``|Im p| / 2 pi`` and its neighbours
    at the :data:`SEED_OFFSETS` half-power half-widths ``|Re p| / 2 pi``."""
    p = np.asarray(poles, complex).ravel()
    p = p[np.isfinite(p)]
    light = (p.imag != 0) & (np.abs(p.real) < LIGHT_DAMPING * np.abs(p))
    f0, bw = np.abs(p.imag[light]) / (2 * np.pi), np.abs(p.real[light]) / (2 * np.pi)
    f = (f0[:, None] + np.asarray(SEED_OFFSETS)[None] * bw[:, None]).ravel()
    return np.unique(f[(f >= f_lo) & (f <= f_hi)])


@dataclass
class Grid:
    """The refined points of every curve, sorted by (curve, x): ``x = log f``, the loop gain
    ``L`` and ``D = det(I + L_others)`` (1 for a single loop)."""

    curve: np.ndarray
    x: np.ndarray
    L: np.ndarray
    D: np.ndarray

    def pairs(self) -> np.ndarray:
        """Indices k of the intervals (k, k + 1) within one curve."""
        return np.flatnonzero(self.curve[:-1] == self.curve[1:])


def _safe(v):
    return np.where(v == 0, 1e-300 + 0j, v)


def _deviation(y, x, same):
    """Per interval: ``max |y''| h^2 / 8`` from the second divided differences at its ends."""
    h = np.diff(x)
    slope = np.diff(y) / np.where(same, h, 1.0)
    d2 = np.zeros(y.size, y.dtype)
    inner = same[:-1] & same[1:]
    d2[1:-1] = np.where(inner, 2 * (slope[1:] - slope[:-1]) / np.where(inner, h[:-1] + h[1:], 1.0), 0)
    return np.maximum(np.abs(d2[:-1]), np.abs(d2[1:])) * h ** 2 / 8


def _turn(v):
    """Principal turn between consecutive values."""
    v = _safe(v)
    return np.angle(v[1:] / v[:-1])


def _flags(g: Grid) -> np.ndarray:
    same = g.curve[:-1] == g.curve[1:]
    L = _safe(g.L)
    step = np.log(L[1:] / L[:-1])                      # principal: resolved once steps are small
    logl = np.log(np.abs(L)) + 1j * np.concatenate([[0.0], np.cumsum(step.imag)])
    dev = _deviation(logl, g.x, same)
    flag = (np.abs(step) > STEP_MAX) | (dev > LINEAR_TOL)
    flag |= np.abs(_turn(1 + g.L)) > TURN_MAX
    gain = np.log(np.abs(L))
    sin = L.imag / np.abs(L)
    left = (L.real[:-1] < 0) & (L.real[1:] < 0)
    for y, valid in ((gain, True), (sin, left)):
        near = np.minimum(np.abs(y[:-1]), np.abs(y[1:])) < PAIR_FACTOR * _deviation(y, g.x, same)
        flag |= valid & (y[:-1] * y[1:] > 0) & near
    width = np.diff(g.x) > X_TOL * np.maximum(np.abs(g.x[:-1]), 1.0)
    finite = np.isfinite(g.L[:-1]) & np.isfinite(g.L[1:]) & np.isfinite(g.D[:-1]) & np.isfinite(g.D[1:])
    # a zero of L on the axis (a hold's at the sampling rate) is never linear in log L; far below
    # |L| = 1 nothing crosses and 1 + L barely turns (the other loops' det(I + L_others) still may)
    small = (np.abs(L[:-1]) < NEGLIGIBLE) & (np.abs(L[1:]) < NEGLIGIBLE)
    flag = (flag & ~small) | (np.abs(_turn(g.D)) > TURN_MAX)
    return flag & same & width & finite


def refine_grid(evaluate, curve, x, max_levels: int = MAX_LEVELS, known=None) -> Grid:
    """Bisect every curve's grid until nothing in the module docstring's list holds.

    ``evaluate(curves, x) -> (L, D)`` at a batch of points (``x = log f``, one call per
    level for every curve); ``curve``, ``x``: the starting points to solve; ``known``:
    ``(curve, x, L, D)`` of starting points solved already.
    """
    curve, x = np.asarray(curve, int), np.asarray(x, float)
    L, D = evaluate(curve, x) if curve.size else (np.zeros(0, complex), np.zeros(0, complex))
    if known is not None:
        curve, x, L, D = (np.concatenate([np.asarray(a), b]) for a, b in zip(known, (curve, x, L, D)))
    for _ in range(max_levels):
        order = np.lexsort((x, curve))
        curve, x, L, D = curve[order], x[order], L[order], D[order]
        k = np.flatnonzero(_flags(Grid(curve, x, L, D)))
        if not k.size:
            break
        cm, xm = curve[k], 0.5 * (x[k] + x[k + 1])
        Lm, Dm = evaluate(cm, xm)
        curve, x, L, D = (np.concatenate(a) for a in ((curve, cm), (x, xm), (L, Lm), (D, Dm)))
    order = np.lexsort((x, curve))
    return Grid(curve[order], x[order], L[order], D[order])


def brackets(g: Grid, values: np.ndarray, valid: np.ndarray | None = None):
    """``(k, k + 1)`` index pairs where ``values`` changes sign within a curve (``valid`` at both ends)."""
    k = g.pairs()
    s = np.sign(values)
    change = (s[k] * s[k + 1] < 0) | ((s[k] == 0) & (s[k + 1] != 0))
    if valid is not None:
        change &= valid[k] & valid[k + 1]
    return k[change]


def windings(g: Grid, n_curves: int, F0: np.ndarray, F: np.ndarray):
    """Counterclockwise encirclements of 0 by ``F`` (values on ``g``'s points) over the whole
    imaginary axis, per curve, with ``F0`` its value at 0 Hz: ``(count, counted)``, ``counted``
    False where ``F0`` is not finite and real, a turn is unresolved or ``F`` at the band's top
    is not within 0.5 of 1."""
    k = g.pairs()
    turn = _turn(F)[k]
    total = np.bincount(g.curve[k], weights=turn, minlength=n_curves)
    first = np.r_[0, np.flatnonzero(np.diff(g.curve)) + 1]
    last = np.r_[first[1:] - 1, g.curve.size - 1]
    F0 = np.asarray(F0, complex)
    start = np.angle(_safe(F[first]) / _safe(F0[g.curve[first]]))
    total[g.curve[first]] += start
    count = total / np.pi
    big = np.zeros(n_curves, bool)
    np.logical_or.at(big, g.curve[k], np.abs(turn) > np.pi / 2)
    big[g.curve[first]] |= np.abs(start) > np.pi / 2
    counted = (np.isfinite(F0) & (np.abs(F0.imag) <= 1e-6 * np.abs(F0)) & ~big &
               (np.abs(count - np.round(count)) < 0.25))
    top_ok = np.zeros(n_curves, bool)
    top_ok[g.curve[last]] = np.abs(F[last] - 1) < TOP_CLOSE
    return np.round(count).astype(int), counted & top_ok


def take_phase_crossover(res, c, gm, hz):
    """Keep a phase crossover's gain margin where it is the nearest, the upper or the lower one."""
    if abs(gm) < abs(res["gm"][c]):
        res["gm"][c], res["wpc"][c] = gm, hz
    if gm >= 0 and gm < res["gm_up"][c]:
        res["gm_up"][c], res["wpc_up"][c] = gm, hz
    if gm < 0 and (not np.isfinite(res["gm_lo"][c]) or gm > res["gm_lo"][c]):
        res["gm_lo"][c], res["wpc_lo"][c] = gm, hz


def crossovers(grid, n_curves, L_at) -> dict:
    """Every gain and phase crossover of every curve on the refined grid, refined; per curve the
    margins (inf: none)."""
    res = {k: np.full(n_curves, np.inf) for k in ("gm", "pm", "dm", "wgc", "wpc", "gm_up", "gm_lo", "wpc_up",
                                                    "wpc_lo")}
    Lg = np.where(grid.L == 0, 1e-300, grid.L)
    g = np.log(np.abs(Lg))                                   # gain crossovers: log|L| = 0
    k = brackets(grid, g)
    if k.size:
        c = grid.curve[k]
        xr = refine_roots(lambda cc, xx: np.log(np.abs(L_at(cc, xx))), c, grid.x[k], grid.x[k + 1], g[k], g[k + 1])
        Lr = L_at(c, xr)
        pm = np.rad2deg(np.angle(-Lr))                       # 180 + arg L in (-180, 180]
        dm = np.mod(np.angle(-Lr), 2 * np.pi) / (2 * np.pi * np.exp(xr))
        for j in range(c.size):
            if pm[j] < res["pm"][c[j]]:
                res["pm"][c[j]], res["wgc"][c[j]] = pm[j], np.exp(xr[j])
            res["dm"][c[j]] = min(res["dm"][c[j]], dm[j])
    h = Lg.imag / np.abs(Lg)          # phase crossovers: Im L = 0 with Re L < 0 (scale-free)
    k = brackets(grid, h, Lg.real < 0)
    if k.size:
        c = grid.curve[k]
        xr = refine_roots(lambda cc, xx: (lambda v: v.imag / np.abs(v))(L_at(cc, xx)), c, grid.x[k],
                          grid.x[k + 1], h[k], h[k + 1])
        gm = -20 * np.log10(np.abs(L_at(c, xr)))
        for j in range(c.size):
            take_phase_crossover(res, c[j], gm[j], np.exp(xr[j]))
    return res


def grid_maxima(g: Grid, values: np.ndarray, count: int) -> np.ndarray:
    """Indices k of up to ``count`` largest interior local maxima of ``values`` on each curve of
    ``g`` (both neighbours on the same curve)."""
    v = np.asarray(values, float)
    k = np.flatnonzero((g.curve[1:-1] == g.curve[:-2]) & (g.curve[1:-1] == g.curve[2:]) &
                       (v[1:-1] >= v[:-2]) & (v[1:-1] >= v[2:])) + 1
    order = np.lexsort((-v[k], g.curve[k]))
    k = k[order]
    rank = np.arange(k.size) - np.searchsorted(g.curve[k], g.curve[k], side="left")
    return k[rank < count]
