"""The rotor structure of a plant: DOF layout, elements, free-DOF matrices, indices."""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError, Problem
from ..fe.assembly import RPM, GlobalMatrices, assemble, restrict_to_free
from ..model.model import Layout
from .conditioning import refuse_ill_conditioned, refuse_indefinite_mass

__all__ = ["RPM", "Structure", "assemble_structure"]


@dataclass
class Structure:
    """Elements on their DOFs and the assembled matrices on the free DOFs."""

    layout: Layout
    elements: tuple
    mats: GlobalMatrices        # on the free DOFs
    free: np.ndarray            # free DOFs in the layout's numbering
    free_index: np.ndarray      # layout DOF -> free index, -1 where fixed
    _row_bands: tuple | None = field(default=None, repr=False)

    @property
    def n_nodes(self) -> int:
        return self.layout.mesh.n_nodes

    def row_bands(self):
        """K, M, C, G, Kc in the row band layout of the sweep kernel (computed once)."""
        if self._row_bands is None:
            from ..fe.sweep_kernels import band_to_rows
            m = self.mats
            self._row_bands = tuple(band_to_rows(a, m.bw) for a in (m.K, m.M, m.C, m.G, m.Kc))
        return self._row_bands

    def node_translations(self) -> tuple[np.ndarray, np.ndarray]:
        """Free indices of node x and y DOFs (-1 where a support holds them)."""
        x, y = self.layout.translational_dofs()
        return self.free_index[x], self.free_index[y]

    def pairs(self) -> tuple[np.ndarray, np.ndarray]:
        """Free indices of (x, y) pairs where both are free: for whirl and normalization.

        Raises :class:`InputError` when there is none: every node is held by a support
        (one shaft element between two supports), so a mode has no lateral motion at
        any node to normalize, to classify as forward or backward or to plot.
        """
        x, y = self.node_translations()
        ok = (x >= 0) & (y >= 0)
        if not np.any(ok):
            raise InputError([Problem("supports", f"supports holding all {ok.size} nodes of the mesh in x or y",
                                      "at least one node whose lateral motion (x and y) is free, for modes: "
                                      "with one shaft element between two supports every node is held; give "
                                      "the section more elements (shaft[i].elements >= 2)", "")])
        return x[ok], y[ok]

    def expand(self, q: np.ndarray) -> np.ndarray:
        """Free-DOF vectors (n_free, ...) -> layout DOFs, zero on supports."""
        out = np.zeros((self.layout.n_dof,) + q.shape[1:], dtype=q.dtype)
        out[self.free] = q
        return out

    def free_vector(self, dofs, weights) -> np.ndarray:
        """A free-DOF row vector ``sum weights * e_dofs`` (held DOFs dropped)."""
        v = np.zeros(self.mats.n)
        idx = self.free_index[np.asarray(dofs, dtype=np.int64)]
        ok = idx >= 0
        np.add.at(v, idx[ok], np.asarray(weights, float)[ok])
        return v


def _refuse_non_finite(mats: GlobalMatrices, name: str, source: str) -> None:
    """Every number of a rig is checked finite, but sums and products of them can still
    overflow (two 1e308 stiffnesses on one DOF); say so as an input problem."""
    bad = [m for m in ("M", "K", "C", "G", "Kc") if not np.all(np.isfinite(getattr(mats, m)))]
    if not bad:
        # every analysis works with M^-1 K: a DOF whose stiffness-to-mass ratio overflows
        # (a housing of 1e-300 kg on a 1e12 N/m spring) breaks them all
        with np.errstate(all="ignore"):
            ratio = np.abs(mats.K[mats.bw]) / np.abs(mats.M[mats.bw])
        if not np.all(np.isfinite(ratio)):
            bad = ["K / M"]
    if bad:
        raise InputError([Problem("(model)", name,
                                  f"numbers whose system matrices are finite in double precision "
                                  f"({', '.join(bad)} overflow: a value near 1e300 or 1e-300 somewhere)",
                                  source)])


def assemble_structure(layout: Layout, elements, name: str = "", source: str = "") -> Structure:
    """Assemble ``elements`` on ``layout`` and restrict to the free DOFs."""
    mats, free = restrict_to_free(assemble(layout, elements))
    _refuse_non_finite(mats, name, source)
    refuse_ill_conditioned(layout, elements, mats, free, source)
    refuse_indefinite_mass(layout, elements, mats, free, source)
    free_index = -np.ones(layout.n_dof, dtype=np.int64)
    free_index[free] = np.arange(free.size)
    return Structure(layout=layout, elements=tuple(elements), mats=mats, free=free, free_index=free_index)
