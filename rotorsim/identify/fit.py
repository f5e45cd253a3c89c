"""Fitting a rational transfer function to a measured frequency response.

Method, in the scaled variable ``x = j w / w0`` (``w0`` the geometric mean of
the measured band, so the powers of x stay near 1 instead of spanning 1e-20):

1. Levy's linear least squares: with ``D`` monic, ``N(x) - H D(x) = 0`` is
   linear in the coefficients and is solved in one step.
2. Sanathanan-Koerner iterations: the same linear problem, each row divided by
   ``|D_prev(x)|`` from the previous iteration. At convergence this minimizes
   the true error ``|N/D - H|`` rather than Levy's ``|D| |N/D - H|``, which
   over-weights high frequencies.
3. Poles in the right half-plane are mirrored into the left half-plane
   (``|D(j w)|`` is unchanged by that), the numerator is refitted with the
   denominator fixed, and a Levenberg-Marquardt polish of all coefficients
   on the true error is kept only when it improves the fit and stays stable.

By default every point is weighted by ``1 / |H|`` (so the fit minimizes a
relative error, which is what dB and degrees measure) times the optional
per-point weight, e.g. the coherence.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.polynomial import polynomial as P
from scipy.optimize import least_squares

from ..errors import InputError, Problem
from .rational import Rational, reflect_unstable


@dataclass
class FitInfo:
    """How a fit went.

    Attributes
    ----------
    iterations : int
        Sanathanan-Koerner iterations run.
    converged : bool
        Whether the denominator stopped changing (to ``tol``).
    reflected : int
        Right-half-plane poles mirrored into the left half-plane.
    polished : bool
        Whether the final nonlinear polish was kept.
    cost : float
        RMS of the weighted complex error at the end: relative (0.01 = 1 %)
        with ``relative=True``, in response units otherwise.
    w0 : float
        Frequency scale, rad/s.
    history : list of float
        The weighted RMS error after each iteration.
    """

    iterations: int = 0
    converged: bool = False
    reflected: int = 0
    polished: bool = False
    cost: float = float("nan")
    w0: float = 1.0
    history: list = field(default_factory=list)

    def to_dict(self) -> dict:
        return {"iterations": self.iterations, "converged": self.converged,
                "reflected_poles": self.reflected, "polished": self.polished,
                "weighted_rms_error": self.cost, "freq_scale_rad_s": self.w0}


def _check_inputs(freq_hz, response, num_order, den_order, weights, source):
    problems = []

    def bad(key, value, expected):
        problems.append(Problem(key, value, expected, source))

    for key, order in (("num_order", num_order), ("den_order", den_order)):
        if isinstance(order, bool) or not isinstance(order, (int, np.integer)) or order < 0:
            bad(key, order, "a whole number >= 0")
    f = np.asarray(freq_hz, dtype=float).ravel()
    h = np.asarray(response, dtype=complex).ravel()
    if f.size != h.size:
        bad("response", f"{h.size} values", f"one value per frequency ({f.size})")
    if not np.all(np.isfinite(f)):
        bad("freq_hz", "NaN or inf", "finite frequencies")
    elif f.size and (f.min() < 0 or np.any(np.diff(f) <= 0)):
        bad("freq_hz", "negative or non-increasing values", "strictly increasing frequencies >= 0")
    elif f.size and f.max() <= 0:
        bad("freq_hz", "only 0 Hz", "some frequencies above 0 Hz")
    if not np.all(np.isfinite(h)):
        bad("response", "NaN or inf", "a finite response")
    elif np.any(h == 0):
        bad("response", "0 at some frequency", "a nonzero response at every frequency")
    if f.size == 0:
        bad("points", 0, "measured points")
    w = None
    if weights is not None and f.size:
        w = np.asarray(weights, dtype=float).ravel()
        if w.size != f.size:
            bad("weights", f"{w.size} values", f"one weight per frequency ({f.size})")
        elif not np.all(np.isfinite(w)) or np.any(w < 0) or not np.any(w > 0):
            bad("weights", "negative, NaN or all-zero weights", "finite weights >= 0, some > 0")
    if not problems:
        need = int(num_order) + int(den_order) + 1
        used = int(np.count_nonzero(w > 0)) if w is not None else f.size
        if used < need:
            bad("points", used, f"at least num_order + den_order + 1 = {need} points "
                "(with nonzero weight) for this order")
    if problems:
        raise InputError(problems)
    return f, h, w


def _design(x, h, n, m, row_w):
    vn = x[:, None] ** np.arange(n + 1)
    vd = x[:, None] ** np.arange(m)
    a = np.hstack([vn, -h[:, None] * vd]) * row_w[:, None]
    b = h * x ** m * row_w
    return np.vstack([a.real, a.imag]), np.concatenate([b.real, b.imag])


def _solve(a, b):
    # Column equilibration: the x^k columns still differ by orders of magnitude
    # at the band edges, and lstsq's SVD is happier with unit columns.
    norms = np.linalg.norm(a, axis=0)
    norms[norms == 0] = 1.0
    sol = np.linalg.lstsq(a / norms, b, rcond=None)[0]
    return sol / norms


def _refit_numerator(x, h, n, den_x, base_w):
    d = P.polyval(x, den_x)
    vn = x[:, None] ** np.arange(n + 1) / d[:, None] * base_w[:, None]
    rhs = h * base_w
    return _solve(np.vstack([vn.real, vn.imag]), np.concatenate([rhs.real, rhs.imag]))


def _cost(x, h, num_x, den_x, base_w, norm_w):
    # Normalized by the user weights only, so that with relative weighting the
    # number reads as an RMS relative error (0.01 = 1 %).
    e = (P.polyval(x, num_x) / P.polyval(x, den_x) - h) * base_w
    return float(np.sqrt(np.sum(np.abs(e) ** 2) / np.sum(norm_w ** 2)))


def _polish(x, h, n, m, num_x, den_x, base_w):
    """Levenberg-Marquardt on the true weighted error, D kept monic."""
    vn = x[:, None] ** np.arange(n + 1)
    vd = x[:, None] ** np.arange(m)
    xm = x ** m

    def split(p):
        return p[: n + 1], np.append(p[n + 1:], 1.0)

    def resid(p):
        b, a = split(p)
        e = (vn @ b / (vd @ a[:-1] + xm) - h) * base_w
        return np.concatenate([e.real, e.imag])

    def jac(p):
        b, a = split(p)
        d = vd @ a[:-1] + xm
        nn = vn @ b
        j = np.hstack([vn / d[:, None], -(nn / d ** 2)[:, None] * vd]) * base_w[:, None]
        return np.vstack([j.real, j.imag])

    # the SK and reflection steps keep D monic, which is what split() assumes
    p0 = np.concatenate([num_x / den_x[-1], den_x[:-1] / den_x[-1]])
    sol = least_squares(resid, p0, jac=jac, method="lm", xtol=1e-14, ftol=1e-14,
                        max_nfev=200 * (p0.size + 1))
    return split(sol.x)


def fit_transfer_function(freq_hz, response, num_order: int, den_order: int, weights=None, *,
                          stable: bool = True, relative: bool = True, max_iter: int = 60,
                          tol: float = 1e-10, polish: bool = True, freq_scale_hz=None,
                          source: str = ""):
    """Fit ``N(s)/D(s)`` of the given orders to a measured frequency response.

    Parameters
    ----------
    freq_hz : array_like
        Frequencies in Hz, strictly increasing, >= 0.
    response : array_like of complex
        Measured response at each frequency (already in physical units).
    num_order, den_order : int
        Polynomial orders of numerator and denominator.
    weights : array_like, optional
        Per-point weights >= 0 (e.g. coherence); multiply the residuals.
    stable : bool
        Mirror right-half-plane poles into the left half-plane (default). With
        False the poles are left where the fit puts them.
    relative : bool
        Weight each point by ``1/|H|`` (default): fit relative error, the right
        measure for dB and degrees. False fits absolute error.
    max_iter : int
        Maximum Sanathanan-Koerner iterations.
    tol : float
        Convergence tolerance on the relative change of the denominator.
    polish : bool
        Try a final Levenberg-Marquardt polish on the true error.
    freq_scale_hz : float, optional
        Frequency scale; default the geometric mean of the band's ends.
    source : str
        Name for error messages.

    Returns
    -------
    model : Rational
        The fit, normalized so that den[0] = 1 (or monic when D(0) = 0).
    info : FitInfo

    Raises
    ------
    InputError
        Bad orders, too few points, non-increasing or negative frequencies,
        NaNs, zero response values or bad weights.

    Examples
    --------
    >>> import numpy as np
    >>> f = np.logspace(0, 4, 200)
    >>> s = 2j * np.pi * f
    >>> h = (1.36e6 + 8.726 * s) / (1 + 1.285e-4 * s + 1.2638e-8 * s**2)
    >>> model, info = fit_transfer_function(f, h, 1, 2)
    >>> np.allclose(model.den, [1, 1.285e-4, 1.2638e-8], rtol=1e-6)
    True
    >>> np.allclose(model.num, [1.36e6, 8.726], rtol=1e-6)
    True
    """
    f, h, wts = _check_inputs(freq_hz, response, num_order, den_order, weights, source)
    n, m = int(num_order), int(den_order)
    w = 2 * np.pi * f
    if freq_scale_hz is not None:
        if not (np.isfinite(freq_scale_hz) and freq_scale_hz > 0):
            raise InputError([Problem("freq_scale_hz", freq_scale_hz, "a frequency > 0 Hz",
                                      source)])
        w0 = 2 * np.pi * float(freq_scale_hz)
    else:
        pos = w[w > 0]
        w0 = float(np.sqrt(pos.min() * pos.max()))
    x = 1j * w / w0
    base_w = np.ones_like(w) if wts is None else wts.copy()
    norm_w = base_w.copy()
    if relative:
        base_w = base_w / np.abs(h)
    info = FitInfo(w0=w0)

    d_prev = np.ones_like(x)
    den_x = np.ones(1) if m == 0 else None
    best = None
    for it in range(1, max_iter + 1):
        a, b = _design(x, h, n, m, base_w / np.abs(d_prev))
        sol = _solve(a, b)
        num_x, den_new = sol[: n + 1], np.append(sol[n + 1:], 1.0)
        reflected = 0
        if stable:
            den_new, reflected = reflect_unstable(den_new)
            if reflected:
                num_x = _refit_numerator(x, h, n, den_new, base_w)
        cost = _cost(x, h, num_x, den_new, base_w, norm_w)
        info.history.append(cost)
        if best is None or cost < best[0]:
            best = (cost, num_x, den_new, reflected)
        info.iterations = it
        change = np.inf if den_x is None else \
            np.linalg.norm(den_new - den_x) / np.linalg.norm(den_new)
        den_x = den_new
        if change < tol or m == 0:
            info.converged = True
            break
        d_prev = P.polyval(x, den_x)

    cost, num_x, den_x, info.reflected = best
    if m:  # the best N for the final D under the true error, not SK's reweighted one
        num_x = _refit_numerator(x, h, n, den_x, base_w)
        cost = _cost(x, h, num_x, den_x, base_w, norm_w)
    if polish and m:
        try:
            pn, pd = _polish(x, h, n, m, num_x, den_x, base_w)
            pcost = _cost(x, h, pn, pd, base_w, norm_w)
            ok = np.all(np.isfinite(pd)) and (not stable or
                                              np.all(P.polyroots(pd).real < 0))
            if ok and pcost < cost:
                num_x, den_x, cost, info.polished = pn, pd, pcost, True
        except (ValueError, np.linalg.LinAlgError):
            pass  # the SK result stands; the polish is only a refinement
    info.cost = cost
    return Rational(np.asarray(num_x, float), np.asarray(den_x, float), w0).normalized(), info
