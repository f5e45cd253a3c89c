"""Damped complex modes of M q'' + (C + Omega G) q' + K q = 0.

Small models: dense eigenvalues of the first-order system.  Large models: ARPACK
in shift-invert mode on the first-order pencil, which needs only a band LU of
K + sigma D + sigma^2 M (n x n, real), never a 2n x 2n factorization.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla
from scipy.sparse.linalg import ArpackError, ArpackNoConvergence, LinearOperator, eigs

from ..fe.assembly import RPM, GlobalMatrices
from ..fe.banded import BandLU, band_to_sparse
from .growth import damping_ratios

# Free DOFs up to which a dense eig of everything is used.  Measured on the
# benchmark rotor (benchmarks/): shift-invert ARPACK is already faster from about
# 40 free DOFs (44 DOFs: 8 ms vs 32 ms; 204 DOFs: 16 ms vs 330 ms dense).
DENSE_LIMIT = 40
DENSE_FALLBACK_LIMIT = 3000   # free DOFs up to which a failed ARPACK run is redone densely
# Largest componentwise backward error of a returned mode (see backward_error).  Measured
# on the housing example with ever lighter housings: 3e-13 at 2.5 kg, 1e-8 at 1e-10 kg
# (every mode to 5 digits), 3e-4 at 1e-12 kg (damping ratios 10 % off), 0.09 at 1e-20 kg
# (negative damping ratios).  1e-6 keeps a damping ratio zeta to about 1e-6 / zeta.
RESIDUAL_LIMIT = 1e-5
BACKWARD_FLOOR = 1e-6
# Internal (rotating) damping eta leaves about half the spectrum overdamped in the
# rotating frame: a cluster at lambda ~ -1/eta + i Omega in the stationary frame (one
# eigenvalue per shaft DOF, spread 1e-8 relative on 2,000 elements).  Such a mode is a
# creep of the shaft at the spin speed, not a vibration: it is excluded from the
# oscillatory modes when its damping ratio in the rotating frame reaches OVERDAMPED and
# in the stationary frame exceeds 1/sqrt(2) (the second bound keeps a lightly damped mode
# exactly at its critical speed, which is stationary in the rotating frame too).
OVERDAMPED = 0.99
# Damping ratio up to which the cluster-avoiding solve (_sparse_modes_rotating) is proven
# complete: every mode of |lambda| <= R and damping ratio <= this is among those found.
COMPLETE_ZETA = 0.9


@dataclass
class ModeSet:
    """Oscillatory modes at one speed, ascending damped frequency."""

    speed_rpm: float
    eigenvalues: np.ndarray   # (n_modes,) complex, Im > 0
    shapes: np.ndarray        # (n_free, n_modes) complex displacement shapes

    @property
    def frequency_hz(self) -> np.ndarray:
        return self.eigenvalues.imag / (2 * np.pi)

    @property
    def damping_ratio(self) -> np.ndarray:
        # the growth rule's round-off reading (analysis/growth.py): an undamped mode from
        # ARPACK (tol 1e-12) carries a real part of ~1e-12 |lambda|, which is 0
        return damping_ratios(self.eigenvalues)

    @property
    def log_dec(self) -> np.ndarray:
        return np.where(self.damping_ratio == 0.0, 0.0, -2 * np.pi * self.eigenvalues.real / self.eigenvalues.imag)


def system_at(mats: GlobalMatrices, speed_rpm: float):
    """Band-stored (M, D, K) at one speed, D = C + Omega G: the order of every (M, D, K) here."""
    K, C = mats.stiffness_damping_at(speed_rpm)
    return mats.mass_at(speed_rpm), C + speed_rpm * RPM * mats.G, K


#: a pivot this small against the largest is round-off of an exactly singular matrix
#: (the rigid-body modes of a rotor without bearings, levitated by actuators alone)
SINGULAR_PIVOT = 1e-13


def _shifted_lu(S, bw) -> BandLU:
    """``BandLU(S)``, refusing (LinAlgError) one that LAPACK factors only through round-off:
    a free-free stiffness gives pivots of ~eps of the largest instead of exactly zero."""
    lu = BandLU(S, bw)
    pivots = np.abs(lu.lu[2 * bw])
    if not np.min(pivots) > SINGULAR_PIVOT * np.max(pivots):
        raise np.linalg.LinAlgError("numerically singular band matrix")
    return lu


def _dense_modes(M, D, K, bw, sigma=0.0):
    """Every mode, from the dense shift-inverted pencil ``mu = 1 / (lambda - sigma)``.

    Inverted, the lowest modes are the largest ``mu`` and come out with relative
    accuracy; the plain companion matrix ``M^-1 K`` of a stiff model (a short, stiff
    shaft next to soft bearings: |lambda| spanning 1e6) gives them only to
    eps * ||A|| / |lambda| (1e-5 in a damping ratio), and differently on each BLAS.
    """
    n = M.shape[1]
    try:
        lu = _shifted_lu(K + sigma * D + sigma**2 * M, bw)
    except np.linalg.LinAlgError:
        # singular stiffness (a free-free rotor): shift off the rigid-body modes
        scale = np.sqrt(np.max(np.abs(K[bw])) / np.max(np.abs(M[bw])))
        return _dense_modes(M, D, K, bw, sigma=-1e-3 * scale)
    Md, Dd = (band_to_sparse(a, bw).toarray() for a in (M, D))
    # z = (c, a): (lambda - sigma) c = a ... the same operator as the sparse solve's
    A = np.zeros((2 * n, 2 * n))
    A[:n, :n] = -lu.solve(Dd + sigma * Md)
    A[:n, n:] = -lu.solve(Md)
    A[n:, :n] = np.eye(n) + sigma * A[:n, :n]
    A[n:, n:] = sigma * A[:n, n:]
    mu, vec = sla.eig(A)
    with np.errstate(divide="ignore"):
        lam = sigma + 1.0 / mu
    finite = np.isfinite(lam)
    return lam[finite], vec[:n, finite]


def arpack(matvec, n2: int, k: int, which: str):
    """``k`` eigenpairs of the real ``n2 x n2`` operator ``matvec`` by ARPACK, with the
    settings every shift-invert solve here uses: tol 1e-12, ncv >= 2k + 1 (>= 40), and a
    fixed generic start vector (the same iterations, and time, on every run)."""
    A = LinearOperator((n2, n2), matvec=matvec, dtype=float)
    v0 = np.random.default_rng(12345).standard_normal(n2)
    return eigs(A, k=k, which=which, ncv=min(n2, max(2 * k + 1, 40)), tol=1e-12, maxiter=10 * n2, v0=v0)


def _sparse_modes(M, D, K, bw, count, sigma=0.0):
    n = M.shape[1]
    Ms, Ds = band_to_sparse(M, bw), band_to_sparse(D, bw)
    S = K + sigma * D + sigma**2 * M
    try:
        lu = _shifted_lu(S, bw)
    except np.linalg.LinAlgError:
        # singular stiffness (a free-free rotor): shift off the rigid-body modes
        scale = np.sqrt(np.max(np.abs(K[bw])) / np.max(np.abs(M[bw])))
        return _sparse_modes(M, D, K, bw, count, sigma=-1e-3 * scale)

    def op(z):
        c, d = z[:n], Ms @ z[n:]
        a = lu.solve(-(d + Ds @ c + sigma * (Ms @ c)))
        return np.concatenate([a, c + sigma * a])

    k = min(2 * count + 6, 2 * n - 2)
    try:
        mu, vec = arpack(op, 2 * n, k, "LM")
    except ArpackNoConvergence as err:
        mu, vec = err.eigenvalues, err.eigenvectors
    return sigma + 1.0 / mu, vec[:n]


def _sparse_modes_rotating(M, D, K, bw, count, omega):
    """Shift-invert ARPACK that steps around the overdamped cluster of rotating damping.

    With ``mu = 1 / lambda``, ``|Im mu| = sqrt(1 - zeta^2) / |lambda|``: the cluster
    (zeta ~ 1) sits near the real mu axis, so asking for the largest ``|Im mu|`` ("LI")
    converges on the vibration modes (the cluster's 1e-8 spread stalls "LM" for minutes on
    2,000 elements).  The answer is complete when the smallest ``|Im mu|`` found is below
    ``sqrt(1 - COMPLETE_ZETA^2) / R`` (R the ``count``-th selected ``|lambda|``): then no
    mode of ``|lambda| <= R`` and damping ratio <= COMPLETE_ZETA was missed.  Otherwise more
    are asked for; None when even that does not prove it (the caller solves otherwise).
    """
    n = M.shape[1]
    Ms, Ds = band_to_sparse(M, bw), band_to_sparse(D, bw)
    try:
        lu = BandLU(K, bw)
    except np.linalg.LinAlgError:
        return None

    def op(z):
        c, d = z[:n], Ms @ z[n:]
        return np.concatenate([lu.solve(-(d + Ds @ c)), c])

    k = 2 * count + 6
    for _ in range(3):
        k = min(k, 2 * n - 2)
        try:
            mu, vec = arpack(op, 2 * n, k, "LI")
        except ArpackNoConvergence:
            return None
        lam = 1.0 / mu
        sel = lowest_oscillatory(lam, count, omega)
        if sel.size == count:
            radius = float(np.max(np.abs(lam[sel])))
            if np.min(np.abs(mu.imag)) * radius <= np.sqrt(1 - COMPLETE_ZETA**2):
                return lam, vec[:n]
        if k >= 2 * n - 2:
            return None
        k *= 2
    return None


def backward_error(M, D, K, bw, lam: np.ndarray, vec: np.ndarray) -> np.ndarray:
    """Componentwise backward error of each eigenpair of ``lam^2 M + lam D + K``.

    ``max_i |P(lam) v|_i / (|lam|^2 |M| |v| + |lam| |D| |v| + |K| |v|)_i``: the smallest
    relative change of every matrix entry that makes ``(lam, v)`` an exact mode.  Round-off
    of a sound solve leaves ~1e-13; a model whose numbers span more than double precision
    carries (a DOF of 1e-20 kg next to kilograms) leaves 1e-4 to 1.
    """
    Ms, Ds, Ks = (band_to_sparse(a, bw) for a in (M, D, K))
    aM, aD, aK = (abs(a) for a in (Ms, Ds, Ks))
    out = np.zeros(lam.size)
    for k, (s, v) in enumerate(zip(lam, vec.T)):
        r = s * s * (Ms @ v) + s * (Ds @ v) + Ks @ v
        av = np.abs(v)
        den = abs(s) ** 2 * (aM @ av) + abs(s) * (aD @ av) + aK @ av
        # rows where the mode is at round-off level (|v| ~ 1e-16 of its peak) carry no
        # information: their scale is floored at FLOOR of the largest row's
        floor = BACKWARD_FLOOR * float(np.max(den, initial=0.0))
        ok = den > 0
        out[k] = float(np.max(np.abs(r[ok]) / np.maximum(den[ok], floor), initial=0.0))
    return out


def _refuse_inaccurate(err, speed_rpm, source):
    from ..errors import InputError, Problem
    raise InputError([Problem("(model)", f"modes at {speed_rpm:g} rpm with a relative residual of {err:.2g}",
                              f"a model whose modes double precision resolves (residual at most "
                              f"{RESIDUAL_LIMIT:g}: masses, stiffnesses or dampings spanning too many "
                              "decades on one DOF)", source)])


def overdamped_rotating(lam: np.ndarray, omega: float) -> np.ndarray:
    """True for modes overdamped in the frame spinning at ``omega`` (rad/s) while also
    heavily damped (damping ratio > 1/sqrt(2)) in the stationary frame (see OVERDAMPED)."""
    lam = np.asarray(lam, complex)
    zeta = -lam.real / np.maximum(np.abs(lam), 1e-300)
    rot = lam - 1j * abs(omega)
    zeta_rot = -rot.real / np.maximum(np.abs(rot), 1e-300)
    return (zeta_rot >= OVERDAMPED) & (zeta > np.sqrt(0.5))


def lowest_oscillatory(lam: np.ndarray, count: int, omega: float | None = None) -> np.ndarray:
    """Indices of the ``count`` oscillatory eigenvalues (Im > 0) of least ``|lambda|``,
    in ascending damped frequency.

    With ``omega`` (spin speed, rad/s, given where the model has rotating damping),
    modes overdamped in the rotating frame (:func:`overdamped_rotating`) are not
    oscillatory.

    "Lowest" by natural frequency ``|lambda|`` is the order in which shift-invert
    finds them: a heavily damped high mode (stiffness-proportional or internal
    damping leaves high modes nearly critically damped, with a small imaginary
    part) does not push a lightly damped low mode out of the set.
    """
    keep = lam.imag > 1e-9 * np.maximum(np.abs(lam), 1.0)
    if omega is not None:
        keep &= ~overdamped_rotating(lam, omega)
    osc = np.flatnonzero(keep)
    lowest = osc[np.argsort(np.abs(lam[osc]), kind="stable")[:count]]
    return lowest[np.argsort(lam[lowest].imag, kind="stable")]


def _normalize(shapes, trans):
    """Scale each shape so its largest translation is 1 (real, positive)."""
    idx = np.argmax(np.abs(shapes[trans]), axis=0)
    ref = shapes[trans][idx, np.arange(shapes.shape[1])]
    return shapes / ref


def whirl_fractions(shapes: np.ndarray, xdofs: np.ndarray, ydofs: np.ndarray):
    """Forward and backward whirl radii at every node, (n_nodes, n_modes) each.

    q_x + i q_y = r_f e^{i w t} + r_b e^{-i w t}, r_f = |X + iY| / 2, r_b = |X - iY| / 2.
    """
    X, Y = shapes[xdofs], shapes[ydofs]
    return np.abs(X + 1j * Y) / 2, np.abs(X - 1j * Y) / 2


def classify_whirl(shapes, xdofs, ydofs, tol=1e-3) -> list[str]:
    """'forward', 'backward' or 'mixed' for each mode."""
    rf, rb = whirl_fractions(shapes, xdofs, ydofs)
    big = np.maximum(rf, rb) > tol * np.max(np.maximum(rf, rb), axis=0, keepdims=True)
    out = []
    for m in range(shapes.shape[1]):
        d = (rf[:, m] - rb[:, m])[big[:, m]]
        scale = np.max(np.abs(np.concatenate([rf[:, m], rb[:, m]])))
        if np.all(d > tol * scale):
            out.append("forward")
        elif np.all(d < -tol * scale):
            out.append("backward")
        else:
            out.append("mixed")
    return out


def _split_degenerate(lam, shapes, xdofs, ydofs, rtol=1e-6):
    """Turn each pair of equal eigenvalues into one forward and one backward mode.

    An isotropic rotor at rest has double eigenvalues whose eigenvectors are any
    basis of the pair's plane; the circular (forward, backward) basis is the one a
    rotordynamicist reads.  Within span{a, b} the extremes of the forward fraction
    solve a 2 x 2 Hermitian generalized eigenproblem.
    """
    i = 0
    while i < lam.size - 1:
        if abs(lam[i + 1] - lam[i]) <= rtol * abs(lam[i]):
            V = shapes[:, i:i + 2]
            P = V[xdofs] + 1j * V[ydofs]
            Q = V[xdofs] - 1j * V[ydofs]
            F = P.conj().T @ P
            B = Q.conj().T @ Q
            s = np.linalg.svd(V, compute_uv=False)
            if s[1] > 1e-8 * s[0]:
                w, c = sla.eigh(F, F + B)
                shapes[:, i:i + 2] = V @ c  # ascending forward fraction: backward, forward
            # else a defective pair (an unsymmetric bearing mass couples x and y as a Jordan
            # block): one shape, returned twice, with nothing to split
            i += 2
        else:
            i += 1
    return shapes


def damped_modes(mats: GlobalMatrices, speed_rpm: float, count: int, xdofs, ydofs,
                 method: str = "auto", source: str = "", internal_damping=()) -> ModeSet:
    """The ``count`` lowest oscillatory modes at ``speed_rpm`` (:func:`lowest_oscillatory`).

    ``xdofs``/``ydofs`` index the translational DOFs (in ``mats``' numbering) used
    to normalize shapes and to split degenerate pairs.  Every returned mode is checked
    (:func:`backward_error` at most ``RESIDUAL_LIMIT``); a sparse answer that fails is
    redone densely, and a dense one that fails is refused (``InputError`` naming
    ``source``), never returned wrong.  ``internal_damping``: the shaft's distinct eta
    values, which place the overdamped cluster (:mod:`rotorsim.analysis.eigen_cluster`).
    """
    M, D, K = system_at(mats, speed_rpm)
    # ARPACK cannot return (nearly) all eigenvalues: small models go dense
    small = mats.n <= DENSE_LIMIT or 2 * count + 6 >= 2 * mats.n - 2
    dense = method == "dense" or (method == "auto" and small)
    # rotating (internal) damping at speed: see OVERDAMPED
    omega = speed_rpm * RPM if np.any(mats.Kc) else None
    found = None
    if not dense and omega is not None and len(internal_damping):
        from .eigen_cluster import cluster_filtered_modes
        found = cluster_filtered_modes(M, D, K, mats.bw, count, omega, internal_damping, lowest_oscillatory,
                                       COMPLETE_ZETA)
    if not dense and omega is not None and found is None:
        found = _sparse_modes_rotating(M, D, K, mats.bw, count, omega)
    if dense:
        lam, vec = _dense_modes(M, D, K, mats.bw)
    elif found is not None:
        lam, vec = found
    else:
        try:
            lam, vec = _sparse_modes(M, D, K, mats.bw, count)
        except ArpackError:
            # ARPACK gives up on extremely ill-conditioned pencils (a disk inertia of
            # 1e300 next to a steel shaft); a dense solve still answers while it fits
            if mats.n > DENSE_FALLBACK_LIMIT:
                raise
            dense = True
            lam, vec = _dense_modes(M, D, K, mats.bw)
    order = lowest_oscillatory(lam, count, omega)
    lam, vec = lam[order], vec[:, order]
    err = backward_error(M, D, K, mats.bw, lam, vec)
    if lam.size and not np.max(err) <= RESIDUAL_LIMIT:
        if dense or mats.n > DENSE_FALLBACK_LIMIT:
            _refuse_inaccurate(float(np.max(err)), speed_rpm, source)
        lam, vec = _dense_modes(M, D, K, mats.bw)
        order = lowest_oscillatory(lam, count, omega)
        lam, vec = lam[order], vec[:, order]
        err = backward_error(M, D, K, mats.bw, lam, vec)
        if lam.size and not np.max(err) <= RESIDUAL_LIMIT:
            _refuse_inaccurate(float(np.max(err)), speed_rpm, source)
    trans = np.concatenate([xdofs, ydofs])
    vec = _normalize(vec, trans)
    vec = _split_degenerate(lam, vec, xdofs, ydofs)
    return ModeSet(speed_rpm=float(speed_rpm), eigenvalues=lam, shapes=_normalize(vec, trans))
