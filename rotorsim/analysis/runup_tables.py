"""A run-up's speed-dependent bearing coefficients as the low-rank term ``P S(Omega) Q``.

The kernel :func:`rotorsim.fe.transient_tables.trapezoid_tables` takes this term implicitly at
every step's own speed (its docstring: why the per-band explicit linearization of a steep
coefficient table diverges on a stiff film).  Here: the DOFs the speed-dependent stiffness
and damping entries touch, ``Q`` reading their positions and velocities from the first-order
state, ``S(Omega) = [K_BB, C_BB]`` at any speeds (the tables' own linear interpolation, so
exact at every time point), and the per-band ``P`` (``-M^-1 T_B^T`` in the velocity rows).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass
class CoefficientTerm:
    """``A(Omega) = A_rest(Omega) + P S(Omega) Q`` for the reduced first-order matrix."""

    TB: np.ndarray        # (n_b, r) the basis rows of the coefficients' DOFs
    Q: np.ndarray         # (2 n_b, N)
    entries: tuple        # ((SpeedEntries, local rows, local cols, column offset), ...)
    grid: np.ndarray = None       # every table's speeds (rpm), merged
    S_grid: np.ndarray = None     # S at them

    @classmethod
    def make(cls, plant, red, N):
        """The term of ``plant``'s speed-dependent K and C on the reduced basis ``red`` for an
        ``N``-state first-order matrix, or None when no coefficient depends on speed."""
        m = plant.mats
        parts = [e for e in (m.k_speed, m.c_speed) if e.rows.size and e.coefficients]
        if not parts or all(c.is_constant for e in parts for c in e.coefficients):
            return None
        dofs = np.unique(np.concatenate([np.r_[e.rows, e.cols] for e in parts]))
        nb, r = dofs.size, red.size
        local = np.full(int(dofs.max()) + 1, -1)
        local[dofs] = np.arange(nb)
        TB = np.ascontiguousarray(red.T[dofs])
        Q = np.zeros((2 * nb, N))
        Q[:nb, :r] = TB
        Q[nb:, r:2 * r] = TB
        entries = tuple((e, local[e.rows], local[e.cols], off)
                        for e, off in ((m.k_speed, 0), (m.c_speed, nb)) if e.rows.size)
        term = cls(TB=TB, Q=Q, entries=entries)
        # the tables interpolate linearly and hold their end values, so linear interpolation
        # between the merged table speeds is the same function, at one np.interp-like cost
        speeds = [np.atleast_1d(c.speed_rpm) for e in parts for c in e.coefficients if not c.is_constant]
        term.grid = np.unique(np.concatenate(speeds).astype(float))
        term.S_grid = term.exact(term.grid)
        return term

    @property
    def n_b(self) -> int:
        return self.TB.shape[0]

    def S(self, speeds_rpm) -> np.ndarray:
        """``(n_speeds, n_b, 2 n_b)``: ``[K_BB, C_BB]`` at each speed (from the merged grid)."""
        speeds = np.clip(np.atleast_1d(np.asarray(speeds_rpm, float)), self.grid[0], self.grid[-1])
        if self.grid.size == 1:
            return np.repeat(self.S_grid, speeds.size, axis=0)
        i = np.clip(np.searchsorted(self.grid, speeds, side="right") - 1, 0, self.grid.size - 2)
        t = ((speeds - self.grid[i]) / (self.grid[i + 1] - self.grid[i]))[:, None, None]
        return (1.0 - t) * self.S_grid[i] + t * self.S_grid[i + 1]

    def exact(self, speeds_rpm) -> np.ndarray:
        """:meth:`S` from the coefficients themselves."""
        speeds = np.atleast_1d(np.asarray(speeds_rpm, float))
        out = np.zeros((speeds.size, self.n_b, 2 * self.n_b))
        for e, rows, cols, off in self.entries:
            vals = e.values(speeds)                      # (n_speeds, n_entries), signed
            for j in range(rows.size):
                out[:, rows[j], off + cols[j]] += vals[:, j]
        return out

    def P(self, red, speed_rpm: float, N: int) -> np.ndarray:
        """``(N, n_b)``: ``-M^-1 T_B^T`` in the velocity rows (M at ``speed_rpm``)."""
        r = red.size
        out = np.zeros((N, self.n_b))
        out[r:2 * r] = -self.TB.T if red.M0 is None else -np.linalg.solve(red.matrices_at(speed_rpm)[0], self.TB.T)
        return out
