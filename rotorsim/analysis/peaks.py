"""Peaks of response curves over speed: found, refined to 0.1 %, and their half-power AF.

A lightly damped mode's peak is as wide as its half-power band, ``2 zeta Nc`` (0.6 rpm
for zeta = 1e-4 at 3000 rpm): a 20 rpm grid can miss it by a factor of 30.  Here the
curve is evaluated again where it peaks (and at the damped critical speeds the
eigenvalues give), halving the spacing round each maximum until the maximum's
neighbours are within ``rtol`` of it, so the sampled maximum is within ``rtol / 4`` of
the true one (a parabola's top between two points each lower by at most ``d`` is at
most ``d / 4`` above the middle point).

The amplification factor is the half-power one, ``AF = Nc / (N2 - N1)``, ``N1, N2``
where the amplitude is ``peak / sqrt(2)``, each found by bisection on the solver.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..fe.assembly import RPM

HALF_POWER = 1.0 / np.sqrt(2.0)
NEGLIGIBLE = 1e-9     # maxima below this fraction of a curve's largest value are noise, not peaks
FINEST = 1e-7         # relative spacing below which a peak still growing is called unbounded
UNDAMPED = 1e-7       # damping ratio below which a critical speed is not sampled (singular there)


@dataclass
class Peak:
    """One peak of one curve: its speed (rpm), amplitude and half-power AF (None when the
    curve does not fall to 0.707 of the peak on both sides within the range)."""
    curve: int
    speed_rpm: float
    amplitude: float
    amplification_factor: float | None = None
    n1_rpm: float | None = None
    n2_rpm: float | None = None
    converged: bool = True     # False: still growing at the smallest spacing (an undamped mode)

    def to_dict(self) -> dict:
        return {"speed_rpm": self.speed_rpm, "amplitude_m": self.amplitude,
                "amplification_factor": self.amplification_factor, "converged": self.converged}


def local_maxima(y: np.ndarray) -> np.ndarray:
    """Interior indices where ``y`` has a maximum (a plateau counts once, at its left end)."""
    y = np.asarray(y, float)
    if y.size < 3:
        return np.zeros(0, np.int64)
    k = np.arange(1, y.size - 1)
    top = (y[k] >= y[k - 1]) & (y[k] > y[k + 1]) & (y[k] > NEGLIGIBLE * np.max(y))
    return k[top]


class Curves:
    """Speeds and curve values that grow as :meth:`add` evaluates more speeds (kept sorted)."""

    def __init__(self, evaluate, speeds, values):
        self.evaluate = evaluate
        self.speeds = np.asarray(speeds, float)
        self.values = np.asarray(values, float).reshape(self.speeds.size, -1)
        self.added: list = []

    def add(self, speeds) -> None:
        new = np.unique(np.asarray(speeds, float))
        new = new[~np.isin(new, self.speeds)]
        if not new.size:
            return
        vals = np.asarray(self.evaluate(new), float).reshape(new.size, -1)
        s = np.concatenate([self.speeds, new])
        order = np.argsort(s, kind="stable")
        self.speeds = s[order]
        self.values = np.vstack([self.values, vals])[order]
        self.added.extend(new.tolist())


def refine_peaks(curves: Curves, seeds=(), rtol: float = 1e-3, max_rounds: int = 80) -> None:
    """Add speeds to ``curves`` until every peak's amplitude (and speed) is within ``rtol``.

    ``seeds``: speeds where a peak is expected (damped critical speeds, with points at
    their half-power offsets), evaluated first so that a peak narrower than the grid is
    bracketed at all.
    """
    lo, hi = curves.speeds[0], curves.speeds[-1]
    curves.add([s for s in seeds if lo < s < hi])
    for _ in range(max_rounds):
        want = []
        s = curves.speeds
        for y in curves.values.T:
            for k in local_maxima(y):
                if not converged(s, y, k, rtol) and s[k + 1] - s[k - 1] > FINEST * max(abs(s[k]), 1.0):
                    want += [0.5 * (s[k - 1] + s[k]), 0.5 * (s[k] + s[k + 1])]
        if not want:
            return
        curves.add(want)


def converged(s, y, k, rtol: float = 1e-3) -> bool:
    """Peak ``k``'s neighbours within ``rtol`` of it and ``rtol`` of its speed away."""
    drop = max(y[k] - y[k - 1], y[k] - y[k + 1])
    return drop <= rtol * y[k] and s[k + 1] - s[k - 1] <= rtol * max(abs(s[k]), 1.0)


def _crossing(s, y, k, level, step):
    """Index pair (i, i + step) round the first crossing of ``level`` walking from peak
    ``k`` by ``step`` (-1 or +1) while the curve falls, or None (it rises again, or ends)."""
    i = k
    while 0 <= i + step < y.size:
        j = i + step
        if y[j] < level:
            return (j, i) if step < 0 else (i, j)
        if y[j] > y[i] * (1.0 + 1e-9):     # a rise, not round-off between close speeds
            return None
        i = j
    return None


def half_power(curves: Curves, peaks: list, rtol: float = 1e-4, max_rounds: int = 60, bisect: bool = True):
    """Fill each peak's N1, N2 and AF: the 0.707 crossings bracketed on the solver to
    ``rtol`` of the band's width (:func:`_straddle`; ``bisect`` False: interpolated on the
    curve as it is)."""
    for _ in range(max_rounds if bisect else 1):
        want = []
        s = curves.speeds
        for p in peaks:
            if not p.converged:
                continue
            y = curves.values[:, p.curve]
            k = int(np.flatnonzero(s == p.speed_rpm)[0])
            level = HALF_POWER * p.amplitude
            left, right = _crossing(s, y, k, level, -1), _crossing(s, y, k, level, +1)
            if left is None or right is None:
                p.amplification_factor = p.n1_rpm = p.n2_rpm = None
                continue
            width = s[right[1]] - s[left[0]]
            for a, b in (left, right):
                if s[b] - s[a] > rtol * width:
                    want += _straddle(s, y, a, b, level, 0.25 * rtol * width)
            n1, n2 = (_interpolate(s, y, a, b, level) for a, b in (left, right))
            p.n1_rpm, p.n2_rpm = n1, n2
            p.amplification_factor = float(p.speed_rpm / (n2 - n1)) if n2 > n1 else None
        if not want or not bisect:
            return
        curves.add(_distinct(want, 1e-3 * rtol))


def _distinct(speeds, rtol: float) -> list:
    """``speeds`` without near-copies: curves peaking together (x, y and the orbit of one
    mode) ask for the same crossing within round-off."""
    out = []
    for v in sorted(speeds):
        if not out or v - out[-1] > rtol * max(abs(v), 1.0):
            out.append(v)
    return out


def _straddle(s, y, a, b, level, half: float) -> list:
    """Speeds that close the bracket ``(a, b)`` of a crossing: the curve is smooth there, so
    the crossing interpolated on the bracket is close, and two points ``half`` either side
    of it bracket it at the next round (2-3 rounds, where bisection takes 15); kept 5 % of
    the bracket from its ends, so a poor guess still shrinks it."""
    sa, sb = float(s[a]), float(s[b])
    guess = min(max(_interpolate(s, y, a, b, level), sa + 0.05 * (sb - sa)), sb - 0.05 * (sb - sa))
    if sa < guess - half and guess + half < sb:
        return [guess - half, guess + half]
    return [0.5 * (sa + sb)]


def _interpolate(s, y, a, b, level) -> float:
    return float(s[a] + (level - y[a]) * (s[b] - s[a]) / (y[b] - y[a]))


def curve_peaks(curves: Curves, refined: bool = True) -> list:
    """Every peak of every curve as sampled now (``refined``: marked unconverged where
    refinement stopped at the finest spacing)."""
    out = []
    s = curves.speeds
    for c, y in enumerate(curves.values.T):
        for k in local_maxima(y):
            out.append(Peak(curve=c, speed_rpm=float(s[k]), amplitude=float(y[k]),
                            converged=bool(converged(s, y, k)) if refined else True))
    return out


# -- damped critical speeds from the eigenvalues -------------------------------------------------
def damped_criticals(plant, lo_rpm: float, hi_rpm: float, max_width_rpm: float = np.inf, starts: int = 2,
                     tol: float = 1e-7):
    """``[(speed_rpm, damping_ratio), ...]``: speeds in (lo, hi] where a pole's damped
    frequency equals the spin speed, Im(lambda(W)) = W, loop as the plant says; only
    poles whose half-power width ``2 zeta W`` is below ``max_width_rpm`` (the peaks a
    grid of that step can miss).

    Secant iteration on g(W) = Im(lambda(W)) - W from the poles at ``starts`` speeds of
    the range, following each pole to the nearest one at the next speed, on the reduced
    rotor (its critical speeds agree with the full model's to about 1e-5; they are seeds).
    """
    from .stability import plant_poles, reduced_rotor

    if not hi_rpm > lo_rpm:
        return []
    # the reduced rotor (30 modes and the static corrections, made once per plant): these
    # speeds only seed the refinement, which then solves the full model round them
    reduced = reduced_rotor(plant, 30)

    def narrow(lam):
        return lam.imag > 0 and 2 * (-lam.real / abs(lam)) * lam.imag / RPM < max_width_rpm

    found = []
    for s0 in np.linspace(lo_rpm, hi_rpm, starts + 1)[1:] - 0.5 * (hi_rpm - lo_rpm) / starts:
        lam0 = plant_poles(plant, s0, reduced)
        for lam in lam0[(lam0.imag >= 0.5 * lo_rpm * RPM) & (lam0.imag <= 1.5 * hi_rpm * RPM)]:
            if not narrow(lam):
                continue
            s_prev, g_prev = s0, lam.imag / RPM - s0
            s = lam.imag / RPM
            for _ in range(30):
                if not (0.5 * lo_rpm <= s <= 1.5 * hi_rpm + 1.0):
                    break
                poles = plant_poles(plant, s, reduced)
                lam = poles[np.argmin(np.abs(poles - lam))]
                g = lam.imag / RPM - s
                if abs(g) <= tol * max(s, 1.0):
                    if lo_rpm < s <= hi_rpm and narrow(lam) and not any(abs(s - f) <= 1e-6 * s for f, _ in found):
                        found.append((float(s), float(-lam.real / abs(lam))))
                    break
                # secant on g (a fixed-point step where the secant is flat or undefined)
                slope = (g - g_prev) / (s - s_prev) if s != s_prev else -1.0
                s_prev, g_prev = s, g
                s = s - g / slope if slope < -1e-3 or slope > 1e-3 else s + g
    return sorted(found)


def seed_speeds(criticals) -> list:
    """Speeds to evaluate round each damped critical speed: it and its half-power offsets."""
    out = []
    for s, zeta in criticals:
        if abs(zeta) < UNDAMPED:
            continue
        h = abs(zeta) * s
        out += [s - 2 * h, s - h, s, s + h, s + 2 * h]
    return out


def narrow_peaks(speeds, criticals, values=None) -> list:
    """Damped critical speeds whose half-power band (2 zeta Nc) is narrower than the grid
    step there, and grid peaks whose both neighbours are below 0.707 of them."""
    speeds = np.asarray(speeds, float)
    out = []
    for s, zeta in criticals:
        k = int(np.clip(np.searchsorted(speeds, s), 1, speeds.size - 1))
        step = speeds[k] - speeds[k - 1]
        if 2 * abs(zeta) * s < step:
            out.append((s, 2 * abs(zeta) * s, step))
    if values is not None:
        for y in np.asarray(values, float).reshape(speeds.size, -1).T:
            for k in local_maxima(y):
                if max(y[k - 1], y[k + 1]) < HALF_POWER * y[k] and \
                        not any(speeds[k - 1] <= c[0] <= speeds[k + 1] for c in out):
                    out.append((float(speeds[k]), None, float(speeds[k + 1] - speeds[k - 1]) / 2))
    return out
