"""The finite-length Reynolds equation on the unwrapped film, with cavitation.

Dimensionless (``P = p C^2 / (mu W R^2)``, ``H = h / C``, ``Z = z / R``, journal at
``(X, Y) C`` moving at ``(Vx, Vy) C W``), spin ``W`` counterclockwise:

    d/dtheta (H^3 dP/dtheta) + d/dZ (H^3 dP/dZ) = 6 dH/dtheta - 12 (Vx cos theta + Vy sin theta),
    H = 1 - X cos theta - Y sin theta

on ``theta`` in [0, 2 pi) (periodic) and ``Z`` from the mid-plane (symmetry) to the
edge ``L / (2 R)`` (``P = 0``).  Finite volumes: five-point stencil, ``H^3`` at the
faces from the exact ``H``.  Cavitation (Swift-Stieber / Reynolds conditions: ``P >= 0``,
``dP/dn = 0`` at the film's rupture) is the complementarity problem ``P >= 0``,
``A P - b <= 0``, ``P (A P - b) = 0``, solved by projected successive over-relaxation
(Christopherson's method) in a numba kernel; :func:`solve_active_set` is its numpy twin
(an active-set iteration with a sparse direct solve), for the tests.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from numba import njit


@dataclass(frozen=True)
class Grid:
    """``m`` nodes round the film, ``n`` intervals from the mid-plane to the edge."""

    m: int
    n: int
    half_length: float          # L / (2 R)

    @property
    def theta(self) -> np.ndarray:
        return np.arange(self.m) * (2.0 * np.pi / self.m)

    @property
    def dtheta(self) -> float:
        return 2.0 * np.pi / self.m

    @property
    def dz(self) -> float:
        return self.half_length / self.n


def film(grid: Grid, X: float, Y: float) -> tuple[np.ndarray, np.ndarray]:
    """``H`` at the nodes and at the faces ``theta_i + dtheta / 2``."""
    th = grid.theta
    half = th + 0.5 * grid.dtheta
    return 1.0 - X * np.cos(th) - Y * np.sin(th), 1.0 - X * np.cos(half) - Y * np.sin(half)


def stencil(grid: Grid, X, Y, Vx=0.0, Vy=0.0):
    """Coefficients ``aE, aW, aZ`` (per theta node) and right side ``b`` of the discrete equation."""
    H, Hf = film(grid, X, Y)
    aE = Hf ** 3 / grid.dtheta ** 2
    aW = np.roll(aE, 1)
    aZ = H ** 3 / grid.dz ** 2
    th = grid.theta
    b = 6.0 * (Hf - np.roll(Hf, 1)) / grid.dtheta - 12.0 * (Vx * np.cos(th) + Vy * np.sin(th))
    return aE, aW, aZ, b


@njit(cache=True)
def psor(P, aE, aW, aZ, b, omega, tol, max_sweeps, project=True):
    """Projected SOR in place on ``P`` (m, n): column ``n`` is the edge (P = 0), column 0
    the mid-plane (symmetry).  Returns (sweeps, last relative change).  ``project=False``:
    plain SOR, the full film with its negative pressures (the Sommerfeld condition)."""
    m, n = P.shape[0], P.shape[1] - 1
    change = 0.0
    for sweep in range(max_sweeps):
        big = 0.0
        top = 1e-300
        for i in range(m):
            ip = i + 1 if i + 1 < m else 0
            im = i - 1 if i > 0 else m - 1
            diag = aE[i] + aW[i] + 2.0 * aZ[i]
            for j in range(n):
                south = P[i, j + 1] if j == 0 else P[i, j - 1]   # mirror at the mid-plane
                gs = (aE[i] * P[ip, j] + aW[i] * P[im, j] + aZ[i] * (P[i, j + 1] + south) - b[i]) / diag
                new = P[i, j] + omega * (gs - P[i, j])
                if project and new < 0.0:
                    new = 0.0
                d = abs(new - P[i, j])
                if d > big:
                    big = d
                if abs(new) > top:
                    top = abs(new)
                P[i, j] = new
        change = big / top
        if change < tol:
            return sweep + 1, change
    return max_sweeps, change


def optimal_omega(grid: Grid) -> float:
    """SOR factor of the model problem's Jacobi spectral radius (Young): a good start."""
    rx, rz = grid.dtheta ** -2, grid.dz ** -2
    rho = (2 * rx * np.cos(grid.dtheta) + 2 * rz * np.cos(np.pi * grid.dz / (2 * grid.half_length))) / (2 * rx + 2 * rz)
    return 2.0 / (1.0 + np.sqrt(max(1.0 - rho * rho, 1e-12)))


def _matrix(grid: Grid, aE, aW, aZ):
    """The positive definite operator ``A`` (``A P = -b`` where the film is whole) on the
    unknown nodes, numbered ``i n + j``."""
    m, n = grid.m, grid.n
    rows, cols, vals = [], [], []

    def add(r, c, v):
        rows.append(r), cols.append(c), vals.append(v)

    for i in range(m):
        for j in range(n):
            k = i * n + j
            add(k, k, aE[i] + aW[i] + 2.0 * aZ[i])
            add(k, ((i + 1) % m) * n + j, -aE[i])
            add(k, ((i - 1) % m) * n + j, -aW[i])
            if j + 1 < n:              # north; the edge j = n is P = 0
                add(k, k + 1, -aZ[i])
            south = 1 if j == 0 else j - 1       # mirror at the mid-plane
            if south < n:
                add(k, i * n + south, -aZ[i])
    return sp.csr_matrix((vals, (rows, cols)), shape=(m * n, m * n))


def solve_active_set(grid: Grid, X, Y, Vx=0.0, Vy=0.0, max_rounds: int = 200) -> np.ndarray:
    """The same complementarity problem solved another way (numpy twin of :func:`psor`):
    the film region guessed, the linear problem solved there exactly, nodes with negative
    pressure dropped and cavitated nodes whose flow balance asks for pressure added, until
    the region stops changing.  Returns ``P`` (m, n + 1)."""
    aE, aW, aZ, b = stencil(grid, X, Y, Vx, Vy)
    A = _matrix(grid, aE, aW, aZ).tocsr()
    rhs = -np.repeat(b, grid.n)
    active = np.ones(grid.m * grid.n, bool)
    p = np.zeros(grid.m * grid.n)
    for _ in range(max_rounds):
        p = np.zeros_like(p)
        idx = np.flatnonzero(active)
        p[idx] = spla.spsolve(A[idx][:, idx].tocsc(), rhs[idx])
        residual = rhs - A @ p          # >= 0 wanted where p = 0
        new = (active & (p > 0.0)) | (~active & (residual > 1e-12 * np.abs(rhs).max()))
        if np.array_equal(new, active) and np.all(p >= 0.0):
            break
        active = new
    out = np.zeros((grid.m, grid.n + 1))
    out[:, :-1] = np.maximum(p, 0.0).reshape(grid.m, grid.n)
    return out


def forces(grid: Grid, P: np.ndarray) -> np.ndarray:
    """Dimensionless film force on the journal, ``-int P n dtheta dZ`` over the whole length."""
    wz = np.full(grid.n + 1, grid.dz)
    wz[0] = wz[-1] = 0.5 * grid.dz
    col = (P * wz).sum(axis=1) * 2.0 * grid.dtheta      # both halves
    th = grid.theta
    return -np.array([np.sum(col * np.cos(th)), np.sum(col * np.sin(th))])
