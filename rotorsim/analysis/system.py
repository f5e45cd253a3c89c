"""A rotor prepared for analysis: model, free-DOF matrices and DOF indices."""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError, Problem
from ..fe.assembly import RPM, GlobalMatrices, assemble_global_matrices, restrict_to_free
from ..model.model import Model, build_model

__all__ = ["RPM", "RotorSystem", "prepare"]


@dataclass
class RotorSystem:
    """Everything the analyses need, built once per rig."""

    model: Model
    mats: GlobalMatrices        # on the free DOFs
    free: np.ndarray            # free DOFs in the model's numbering
    reduced: np.ndarray         # model DOF -> free index, -1 where fixed
    _row_bands: tuple | None = field(default=None, repr=False)

    @property
    def n_nodes(self) -> int:
        return self.model.mesh.n_nodes

    def row_bands(self):
        """K, M, C, G, Kc in the row band layout of the sweep kernel (computed once)."""
        if self._row_bands is None:
            from ..fe.sweep_kernels import band_to_rows
            self._row_bands = tuple(band_to_rows(a, self.mats.bw) for a in
                                    (self.mats.K, self.mats.M, self.mats.C, self.mats.G,
                                             self.mats.Kc))
        return self._row_bands

    def node_translations(self) -> tuple[np.ndarray, np.ndarray]:
        """Free indices of node x and y DOFs (-1 where a support holds them)."""
        x, y = self.model.translational_dofs()
        return self.reduced[x], self.reduced[y]

    def pairs(self) -> tuple[np.ndarray, np.ndarray]:
        """Free indices of (x, y) pairs where both are free: for whirl and normalization."""
        x, y = self.node_translations()
        ok = (x >= 0) & (y >= 0)
        return x[ok], y[ok]

    def expand(self, q: np.ndarray) -> np.ndarray:
        """Free-DOF vectors (n_free, ...) -> model DOFs, zero on supports."""
        out = np.zeros((self.model.n_dof,) + q.shape[1:], dtype=q.dtype)
        out[self.free] = q
        return out

    def imbalance_force(self) -> np.ndarray:
        """Complex imbalance force per unit Omega^2, on the free DOFs.

        A mass-eccentricity ``amount`` at phase phi gives f_x = amount Omega^2
        cos(Omega t + phi), f_y = amount Omega^2 sin(Omega t + phi): forward.
        """
        f = np.zeros(self.model.n_dof, dtype=complex)
        for u in self.model.rig.imbalance:
            d = int(self.model.node_dof[self.model.mesh.node_at(u.x)])
            a = u.amount * np.exp(1j * np.deg2rad(u.phase_deg))
            f[d] += a
            f[d + 1] += -1j * a
        return f[self.free]


def _refuse_non_finite(mats: GlobalMatrices, rig) -> None:
    """Every number of a rig is checked finite, but sums and products of them can still
    overflow (two 1e308 stiffnesses on one DOF); say so as an input problem."""
    bad = [name for name in ("M", "K", "C", "G", "Kc") if not np.all(np.isfinite(getattr(mats, name)))]
    if not bad:
        # every analysis works with M^-1 K: a DOF whose stiffness-to-mass ratio overflows
        # (a housing of 1e-300 kg on a 1e12 N/m spring) breaks them all
        with np.errstate(all="ignore"):
            ratio = np.abs(mats.K[mats.bw]) / mats.M[mats.bw]
        if not np.all(np.isfinite(ratio)):
            bad = ["K / M"]
    if bad:
        raise InputError([Problem("(model)", rig.name,
                                  f"numbers whose system matrices are finite in double precision "
                                  f"({', '.join(bad)} overflow: a value near 1e300 or 1e-300 somewhere)",
                                  rig.source)])


def prepare(rig_or_system) -> RotorSystem:
    """A :class:`RotorSystem` from a :class:`Rig`, a :class:`Model` or itself."""
    if isinstance(rig_or_system, RotorSystem):
        return rig_or_system
    model = rig_or_system if isinstance(rig_or_system, Model) else build_model(rig_or_system)
    if not isinstance(model, Model):  # pragma: no cover - defensive
        raise TypeError(f"expected a Rig or Model, got {type(rig_or_system).__name__}")
    mats, free = restrict_to_free(assemble_global_matrices(model))
    _refuse_non_finite(mats, model.rig)
    reduced = -np.ones(model.n_dof, dtype=np.int64)
    reduced[free] = np.arange(free.size)
    return RotorSystem(model=model, mats=mats, free=free, reduced=reduced)

