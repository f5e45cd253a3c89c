"""When a pole counts as growing: the one rule of every instability verdict.

A pole ``lambda`` of a system matrix ``A`` grows when

    Re(lambda) > 1e-9 |lambda|                                 (damping-ratio tolerance)
    Re(lambda) > 10 e(lambda),   e = kappa (eps ||A_bal||_1 + |y|^T |dA| |x| / (||y|| ||x||))
    Re(lambda) > sqrt(eps) max|lambda|   for a pole near zero (|lambda| < 100 sqrt(eps) max|lambda|)

``e`` is the first-order error bound of a computed eigenvalue (LAPACK Users' Guide,
"Accuracy of the nonsymmetric eigenproblem": ``EPS * ABNRM / RCONDE``): ``kappa =
||y|| ||x|| / |y^H x|`` is the eigenvalue's condition number from its left and right
eigenvectors ``y, x`` of the balanced matrix ``A_bal`` the solver works on, and ``dA``
the error the matrix itself carries when the caller knows it (a reduced model's
projections ``T^T K T`` are exact only to ``eps |T|^T |K| |T|``: a free-free rotor's
rigid-body block is pure round-off there, :meth:`ReducedRotor.roundoff_at`).  The
factor 10 covers the bound being first order.  Why each part:

* an undamped shaft mode computes with a real part of round-off size (1e-9 relative);
* a low mode of a stiff model inherits the error of the largest ones: a free-free
  shaft's nutation whirl (2.06 rad/s at 250 rpm on a 1 m shaft whose poles reach
  2.4e5 rad/s) came out at Re = +6.3e-8 1/s (zeta = -3e-8), its bound e = 4.3e-6 1/s;
  a 1 mm shaft on 1e7 N/m bearings: Re = +2.6e-6 at 419 rad/s, e = 1.3e-4;
* a defective double eigenvalue at 0 (the rigid-body modes) is returned only within
  ``sqrt(eps ||A||)``, where a first-order bound does not hold: the near-zero floor.

A real instability is far above ``e``: the internal-damping rig's whirl at 4760 rpm
(10 rpm above the onset) grows at 0.036 1/s against e = 4e-7 1/s, so an onset moves by
under 1e-3 rpm.  The bound costs an eigen solve with vectors, so :func:`judge` pays it
only when a pole passes the first and last tests.  ``stability``, the sweep and run-up
warnings, the report and ``linearize`` all use :func:`judge` (or :func:`growing` on
poles whose errors are known).
"""
from __future__ import annotations

import numpy as np
import scipy.linalg as sla

RELATIVE = 1e-9
FLOOR = float(np.sqrt(np.finfo(float).eps))
EPS = float(np.finfo(float).eps)
ERROR_FACTOR = 10.0


def growing(lam, error=None) -> np.ndarray:
    """Boolean mask: which of the poles ``lam`` (one system's) grow.

    Parameters
    ----------
    lam : array_like of complex
        Every pole of one system.
    error : array_like of float, optional
        Each pole's error bound (:func:`pole_errors`); without it only the damping-ratio
        tolerance and the near-zero floor apply.
    """
    lam = np.asarray(lam, complex).reshape(-1)
    if not lam.size:
        return np.zeros(0, bool)
    out = _excess(lam) > 0
    if error is not None:
        out &= lam.real > ERROR_FACTOR * np.asarray(error, float).reshape(-1)
    return out


def _excess(lam: np.ndarray) -> np.ndarray:
    """Per pole, how far its real part is past the damping-ratio tolerance and, near zero,
    the floor (1/s): > 0 where the cheap tests call it growing."""
    mag = np.abs(lam)
    floor = FLOOR * float(np.max(mag))
    excess = lam.real - RELATIVE * mag
    near_zero = mag < 100.0 * floor
    excess[near_zero] = np.minimum(excess[near_zero], lam.real[near_zero] - floor)
    return excess


def pole_errors(A, data_error=None) -> tuple[np.ndarray, np.ndarray]:
    """Eigenvalues of ``A`` and each one's error bound (module docstring).

    Parameters
    ----------
    A : (N, N) array
        The system matrix.
    data_error : (N, N) array, optional
        Entrywise bound of the error ``A`` carries (``|dA|``), e.g. a reduced model's.

    Returns
    -------
    lam : (N,) complex
    error : (N,) float, 1/s when ``A`` is in 1/s
    """
    A = np.asarray(A, float)
    if not A.size:
        return np.zeros(0, complex), np.zeros(0)
    Ab, (S, _) = sla.matrix_balance(A, permute=False, separate=True)   # Ab = D^-1 A D, D = diag(S)
    lam, yl, xr = sla.eig(Ab, left=True, right=True)
    dot = np.abs(np.sum(yl.conj() * xr, axis=0))
    ny, nx = np.linalg.norm(yl, axis=0), np.linalg.norm(xr, axis=0)
    with np.errstate(divide="ignore", invalid="ignore"):
        err = EPS * np.linalg.norm(Ab, 1) * ny * nx / dot
        if data_error is not None:
            # the vectors of A itself: x = D x_b, y = D^-1 y_b
            x, y = S[:, None] * xr, yl / S[:, None]
            err = err + np.einsum("ij,ij->j", np.abs(y), np.asarray(data_error, float) @ np.abs(x)) / \
                np.abs(np.sum(y.conj() * x, axis=0))
    return lam, np.where(np.isfinite(err), err, np.inf)


def judge(A, data_error=None) -> tuple[np.ndarray, np.ndarray]:
    """``(poles, growing mask)`` of the system matrix ``A`` by the rule of this module.

    The cheap eigenvalues decide when no pole passes the tolerance and the floor (the
    error bound can only clear poles, never add one); otherwise the poles and their
    bounds come from :func:`pole_errors`.
    """
    A = np.asarray(A, float)
    if not A.size:
        return np.zeros(0, complex), np.zeros(0, bool)
    lam = np.linalg.eigvals(A)
    if not np.any(growing(lam)):
        return lam, np.zeros(lam.size, bool)
    lam, err = pole_errors(A, data_error)
    return lam, growing(lam, err)


def judge_sampled(Az, period_s: float) -> tuple[np.ndarray, np.ndarray]:
    """``(s, growing mask)`` of a sampled loop's matrix ``Az``: ``s = ln(z) / T`` of its
    eigenvalues away from 0, an error ``e_z`` in ``z`` being ``e_z / (|z| T)`` in ``s``."""
    def to_s(z):
        keep = np.abs(z) > 1e-12
        return np.log(z[keep]) / period_s, keep
    s, _ = to_s(np.linalg.eigvals(np.asarray(Az, float)))
    if not np.any(growing(s)):
        return s, np.zeros(s.size, bool)
    z, err = pole_errors(Az)
    s, keep = to_s(z)
    return s, growing(s, err[keep] / (np.abs(z[keep]) * period_s))


def damping_ratios(lam, grows=None) -> np.ndarray:
    """``-Re/|lambda|``, with the round-off the rule forgives read as exactly 0 (``grows``:
    the rule's mask when the caller has it from :func:`judge`)."""
    lam = np.asarray(lam, complex).reshape(-1)
    zeta = -lam.real / np.maximum(np.abs(lam), 1e-300)
    zeta[(zeta < 0) & ~(growing(lam) if grows is None else np.asarray(grows, bool))] = 0.0
    zeta[np.abs(zeta) < RELATIVE] = 0.0
    return zeta


def any_growing(lam) -> bool:
    return bool(np.any(growing(lam)))


def growth_excess(lam, grows=None) -> float:
    """How far the fastest-growing pole is past the damping-ratio tolerance and the
    near-zero floor, in 1/s: > 0 exactly when a pole grows (``grows``: the rule's mask
    from :func:`judge`, whose error bound can only clear poles: then at most -tiny).
    Continuous in the poles, so an onset can be found as its root."""
    lam = np.asarray(lam, complex).reshape(-1)
    if not lam.size:
        return -np.inf
    top = float(np.max(_excess(lam)))
    if grows is not None and not np.any(grows):
        return min(top, -np.finfo(float).tiny)
    return top
