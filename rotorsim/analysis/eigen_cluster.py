"""Damped modes of a rotor with internal damping: the overdamped cluster filtered out.

Internal (rotating) damping ``eta K_e`` leaves one eigenvalue per shaft DOF at
``lambda_c = -1/eta + i Omega`` (and its conjugate) in the stationary frame, a cluster
spread about 1e-5 relative (the dense spectrum of the internal-damping rig on 100 elements
at 1000 rpm: 192 eigenvalues at -5000.04..-5000.11 + 104.72i, with eta = 2e-4 s).  The
shift-invert operator ``S`` (``mu = 1/lambda``) has that cluster among the wanted modes
at low speed, where the highest wanted modes are heavily damped (zeta 0.55 at 725 Hz on
that rig) and as far from 0; ARPACK's "LI" ordering, which steps around it, needed 1,102
products (ncv = 61) at 1000 rpm on 2,000 elements: 3.2 s on a quiet machine, 56-77 s on a
loaded one (its restarts' orthogonalizations), 3 to 90 s with other ncv.  Here ARPACK runs on the real polynomial

    p(S) = S prod_j (I - lambda_j S)(I - conj(lambda_j) S),   lambda_j = -1/eta_j + i Omega,

with the same eigenvectors: ``|p(mu)| = |lambda - lambda_j| |lambda - conj(lambda_j)| / |lambda|^3``
is ~1e-5 of its neighbours on the cluster, so "LM" converges on the vibration modes.  The
eigenvalues come back as Rayleigh quotients of ``S`` on those vectors.  Complete when the
smallest ``|p|`` found is below the least ``|p|`` over the region ``|lambda| <= R``,
damping ratio <= COMPLETE_ZETA (R the ``count``-th selected ``|lambda|``): ``1/p`` is
analytic there (its zeros lambda_j have zeta ~ 1), so that least value is on the region's
boundary, sampled finely.  None when not proven (the caller solves otherwise).
"""
from __future__ import annotations

import numpy as np
import scipy.linalg as sla
from scipy.sparse.linalg import ArpackError, ArpackNoConvergence

from ..fe.banded import BandLU, band_to_sparse

MAX_CLUSTERS = 4          # distinct internal damping values filtered (each adds two products)


def _region_floor(roots, radius, zeta_max, points=4000):
    """Least ``|p(1/lambda)|`` on the boundary of {|lambda| <= radius, zeta <= zeta_max}."""
    edge = np.pi - np.arccos(zeta_max)           # angle from +real axis of the zeta = zeta_max ray
    arc = radius * np.exp(1j * np.linspace(-edge, edge, points))
    rays = np.concatenate([t * np.exp(1j * edge) * radius for t in (np.linspace(1e-3, 1.0, points),)])
    lam = np.concatenate([arc, rays, rays.conj()])
    val = 1.0 / np.abs(lam) ** 3
    for r in roots:
        val = val * np.abs(lam - r) * np.abs(lam - np.conj(r))
    return 0.5 * float(np.min(val))      # half: the least value may fall between samples


def _refined(bands, bw, Ms, Ds, Ks, lam, x, steps=2):
    """Inverse iteration on ``P(lambda) = lambda^2 M + lambda D + K`` at its own eigenvalue,
    then the Newton step on ``x^H P(lambda) x``: the Rayleigh quotients of ``S`` on ARPACK's
    vectors of ``p(S)`` carry 1e-8..1e-6 backward errors on the heavily damped modes; a step
    squares that (one complex band solve, ``bands`` the band-stored M, D, K).  Stops once the
    normwise residual is at round-off (1e-14)."""
    scale = [float(np.max(np.abs(a))) for a in bands]

    def products(lam, x):      # P(lambda) x and P'(lambda) x without forming P
        mx, dx = Ms @ x, Ds @ x
        return lam * lam * mx + lam * dx + Ks @ x, 2 * lam * mx + dx
    for _ in range(steps):
        r, dr = products(lam, x)
        norm = abs(lam) ** 2 * scale[0] + abs(lam) * scale[1] + scale[2]
        if np.linalg.norm(r) <= 1e-14 * norm * np.linalg.norm(x):
            break
        ab = lam * lam * bands[0] + lam * bands[1] + bands[2]
        try:
            y = sla.solve_banded((bw, bw), ab, dr, check_finite=False)
        except (np.linalg.LinAlgError, ValueError):      # exactly singular: lam is exact
            break
        if not np.all(np.isfinite(y)):
            break
        x = y / np.linalg.norm(y)
        r, dr = products(lam, x)
        lam = lam - (x.conj() @ r) / (x.conj() @ dr)
    return lam, x


def internal_damping_values(plant) -> tuple:
    """The distinct internal damping coefficients eta (s) of the plant's shaft elements."""
    from ..elements.shaft import ShaftElements
    vals = set()
    for e in plant.structure.elements:
        if isinstance(e, ShaftElements):
            vals.update(float(v) for v in np.unique(e.mesh.damping_internal) if v > 0)
    return tuple(sorted(vals))


def cluster_filtered_modes(M, D, K, bw, count, omega, etas, select, complete_zeta):
    """``(lambda, shapes)`` of the vibration modes, or None (module docstring).

    ``select(lam, count, omega)`` picks the wanted modes (eigen.lowest_oscillatory).
    """
    etas = sorted({float(e) for e in etas if e > 0})
    if not etas or len(etas) > MAX_CLUSTERS:
        return None
    n = M.shape[1]
    Ms, Ds = band_to_sparse(M, bw), band_to_sparse(D, bw)
    try:
        lu = BandLU(K, bw)
    except np.linalg.LinAlgError:
        return None
    roots = [complex(-1.0 / e, abs(omega)) for e in etas]

    def S(z):
        c, d = z[:n], Ms @ z[n:]
        return np.concatenate([lu.solve(-(d + Ds @ c)), c])

    def p(z):
        y = z
        for r in roots:            # (I - r S)(I - conj(r) S) = I - 2 Re(r) S + |r|^2 S^2
            s1 = S(y)
            y = y - 2.0 * r.real * s1 + abs(r) ** 2 * S(s1)
        return S(y)

    from .eigen import arpack       # eigen imports this module
    k = 2 * count + 6
    for _ in range(3):
        k = min(k, 2 * n - 2)
        try:
            pv, vec = arpack(p, 2 * n, k, "LM")
        except (ArpackNoConvergence, ArpackError):
            return None
        Sv = np.array([S(v.real) + 1j * S(v.imag) for v in vec.T]).T
        mu = np.einsum("ij,ij->j", vec.conj(), Sv) / np.einsum("ij,ij->j", vec.conj(), vec)
        lam = 1.0 / mu
        sel = select(lam, count, omega)
        if sel.size == count:
            radius = float(np.max(np.abs(lam[sel])))
            if np.min(np.abs(pv)) < _region_floor(roots, radius, complete_zeta):
                lam, shapes = lam[sel], vec[:n, sel]
                Ks = band_to_sparse(K, bw)
                for j in range(sel.size):
                    lam[j], shapes[:, j] = _refined((M, D, K), bw, Ms, Ds, Ks, lam[j], shapes[:, j])
                return lam, shapes
        if k >= 2 * n - 2:
            return None
        k *= 2
    return None
