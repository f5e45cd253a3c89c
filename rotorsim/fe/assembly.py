"""Generic assembly of the global matrices in LAPACK band storage.

Equation of motion, spin speed W (rad/s):

    M(W) q'' + (C(W) + W G) q' + (K(W) + W Kc) q = f(t)

Assembly walks the contributions the elements declare (:mod:`rotorsim.elements`)
and knows no element kind by name: dense blocks (the shaft's, scattered by the
numba kernel :func:`rotorsim.fe.shaft_kernels.scatter_banded`) and single entries.
Entries whose coefficient depends on speed are kept apart as (row, col, sign,
coefficient) and added per speed.  The bandwidth is the widest any contribution
reaches.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from .contributions import MATRICES, SPEED_DEPENDENT, Blocks
from .shaft_kernels import scatter_banded

RPM = 2.0 * np.pi / 60.0       # rad/s per rpm


@dataclass
class SpeedEntries:
    """Speed-dependent coefficients: global (row, col) += sign * coefficient(speed)."""

    rows: np.ndarray
    cols: np.ndarray
    signs: np.ndarray
    which: np.ndarray          # index into ``coefficients``
    coefficients: list         # list[Coefficient]

    def values(self, speeds_rpm) -> np.ndarray:
        """(n_speeds, n_entries) signed values at every speed."""
        speeds = np.atleast_1d(np.asarray(speeds_rpm, float))
        if not self.coefficients or not self.rows.size:
            return np.zeros((speeds.size, self.rows.size))
        table = np.array([np.broadcast_to(c.at(speeds), speeds.shape) for c in self.coefficients])
        return (table[self.which] * self.signs[:, None]).T

    def add_to(self, ab: np.ndarray, bw: int, speed_rpm: float) -> None:
        if self.rows.size:
            np.add.at(ab, (bw + self.rows - self.cols, self.cols), self.values([speed_rpm])[0])

    def restricted(self, new_index: np.ndarray) -> "SpeedEntries":
        keep = (new_index[self.rows] >= 0) & (new_index[self.cols] >= 0)
        return SpeedEntries(rows=new_index[self.rows[keep]], cols=new_index[self.cols[keep]],
                            signs=self.signs[keep], which=self.which[keep], coefficients=self.coefficients)


@dataclass
class GlobalMatrices:
    """Global matrices in band storage, ``ab[bw + i - j, j] = A[i, j]``."""

    n: int
    bw: int
    M: np.ndarray          # speed-independent part of M
    K: np.ndarray          # speed-independent part of K
    C: np.ndarray          # speed-independent part of C
    G: np.ndarray          # gyroscopic matrix per unit spin speed (rad/s)
    Kc: np.ndarray         # circulatory stiffness per unit spin speed (internal damping)
    k_speed: SpeedEntries
    c_speed: SpeedEntries
    m_speed: SpeedEntries
    fixed_dofs: np.ndarray

    @property
    def mass_varies(self) -> bool:
        """Whether M depends on speed (tabulated bearing mass coefficients)."""
        return bool(self.m_speed.rows.size)

    def mass_symmetric(self) -> bool:
        """Whether M is symmetric at every speed (its entries and its speed-dependent ones)."""
        M = self.to_sparse(self.M)
        if abs(M - M.T).max() > 1e-12 * max(abs(M).max(), 1e-300):
            return False
        e = self.m_speed
        pairs = {(int(r), int(c), int(w), float(s)) for r, c, w, s in zip(e.rows, e.cols, e.which, e.signs)}
        return all((c, r, w, s) in pairs for r, c, w, s in pairs)

    def mass_at(self, speed_rpm: float) -> np.ndarray:
        if not self.mass_varies:
            return self.M
        M = self.M.copy()
        self.m_speed.add_to(M, self.bw, speed_rpm)
        return M

    def stiffness_damping_at(self, speed_rpm: float) -> tuple[np.ndarray, np.ndarray]:
        """Band-stored K and C at one speed (speed-dependent entries and W Kc added)."""
        K = self.K + (speed_rpm * RPM) * self.Kc
        C = self.C.copy()
        self.k_speed.add_to(K, self.bw, speed_rpm)
        self.c_speed.add_to(C, self.bw, speed_rpm)
        return K, C

    def to_sparse(self, ab: np.ndarray) -> sp.csr_matrix:
        offsets = self.bw - np.arange(2 * self.bw + 1)
        return sp.dia_matrix((ab, offsets), shape=(self.n, self.n)).tocsr()

    def to_dense(self, ab: np.ndarray) -> np.ndarray:
        return self.to_sparse(ab).toarray()


def _speed_entries(items) -> SpeedEntries:
    coefs: list = []
    index: dict[int, int] = {}
    which = []
    for *_, coef in items:
        if id(coef) not in index:
            index[id(coef)] = len(coefs)
            coefs.append(coef)
        which.append(index[id(coef)])
    arr = lambda k, dt: np.array([it[k] for it in items], dtype=dt).reshape(-1)  # noqa: E731
    return SpeedEntries(rows=arr(0, np.int64), cols=arr(1, np.int64), signs=arr(2, float),
                        which=np.array(which, dtype=np.int64), coefficients=coefs)


def _bandwidth(contributions) -> int:
    bw = 0
    for c in contributions:
        if isinstance(c, Blocks):
            if c.dofs.size:
                bw = max(bw, int(np.max(c.dofs.max(axis=1) - c.dofs.min(axis=1))))
        elif c.rows:
            bw = max(bw, int(np.max(np.abs(np.subtract(c.rows, c.cols)))))
    return max(bw, 1)


def assemble(layout, elements) -> GlobalMatrices:
    """Assemble M, K, C, G, Kc of ``elements`` on ``layout``'s DOFs, in band storage."""
    contributions = [c for e in elements for c in e.contributions(layout)]
    n, bw = layout.n_dof, _bandwidth(contributions)
    band = {m: np.zeros((2 * bw + 1, n)) for m in MATRICES}
    varying = {m: [] for m in SPEED_DEPENDENT}
    for c in contributions:
        if isinstance(c, Blocks):
            scatter_banded(band[c.matrix], bw, c.dofs, np.ascontiguousarray(c.values))
            continue
        for i, j, sign, coef in zip(c.rows, c.cols, c.signs, c.coefficients):
            if coef.is_constant:
                band[c.matrix][bw + i - j, j] += sign * float(coef.value)
            elif c.matrix in varying:
                varying[c.matrix].append((i, j, sign, coef))
            else:   # pragma: no cover - an element declaring a speed table on G or Kc
                raise ValueError(f"{c.matrix} is per unit spin speed and cannot depend on speed")
    fixed = sorted({d for e in elements for d in getattr(e, "constrained_dofs", lambda _: [])(layout)})
    return GlobalMatrices(n=n, bw=bw, **band, k_speed=_speed_entries(varying["K"]),
                          c_speed=_speed_entries(varying["C"]), m_speed=_speed_entries(varying["M"]),
                          fixed_dofs=np.asarray(fixed, dtype=np.int64))


def restrict_to_free(mats: GlobalMatrices) -> tuple[GlobalMatrices, np.ndarray]:
    """The matrices on the free DOFs (ideal supports removed), and those DOFs."""
    from .banded import restrict_band

    free = np.setdiff1d(np.arange(mats.n), mats.fixed_dofs)
    if free.size == mats.n:
        return mats, free
    new_index = -np.ones(mats.n, dtype=np.int64)
    new_index[free] = np.arange(free.size)
    band = lambda ab: restrict_band(ab, mats.bw, free)  # noqa: E731
    return GlobalMatrices(n=free.size, bw=mats.bw, M=band(mats.M), K=band(mats.K), C=band(mats.C),
                          G=band(mats.G), Kc=band(mats.Kc), k_speed=mats.k_speed.restricted(new_index),
                          c_speed=mats.c_speed.restricted(new_index),
                          m_speed=mats.m_speed.restricted(new_index),
                          fixed_dofs=np.zeros(0, dtype=np.int64)), free
