"""DOF layout: four DOFs per shaft node (x, y, rot_x, rot_y), numbered node by node,
with the extra DOFs that elements ask for (a housing's x and y) right after their
node's, which keeps the matrices banded with a small bandwidth.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .mesh import Mesh

_DIRECTION = {"x": (0, 1.0), "y": (1, 1.0), "-x": (0, -1.0), "-y": (1, -1.0)}


@dataclass(frozen=True)
class Layout:
    """The DOF numbering of a structure: four DOFs per shaft node (x, y, rx, ry) from
    ``node_dof``, elements' own DOFs (a housing's x, y) from ``extra_dof``, ``n_dof`` in all."""

    mesh: Mesh
    node_dof: np.ndarray            # first DOF of each node
    extra_dof: dict                 # element key -> first of its own DOFs
    n_dof: int

    @property
    def beam(self) -> str:
        return self.mesh.beam

    @property
    def housing_dof(self) -> dict:
        """Bearing name -> first DOF of its housing (x, y)."""
        return {key[1]: d for key, d in self.extra_dof.items() if key[0] == "housing"}

    def node_dof_at(self, x: float) -> int:
        return int(self.node_dof[self.mesh.node_at(x)])

    def element_dofs(self) -> np.ndarray:
        """(n_elements, 8) global DOFs of every shaft element."""
        left = self.node_dof[:-1, None] + np.arange(4)
        right = self.node_dof[1:, None] + np.arange(4)
        return np.hstack([left, right]).astype(np.int64)

    def station_dof(self, station, direction: str) -> tuple[int, float]:
        """Global DOF and sign of a station's motion along ``direction``."""
        offset, sign = _DIRECTION[direction]
        if station.housing is not None:
            return self.housing_dof[station.housing] + offset, sign
        return self.node_dof_at(station.x) + offset, sign

    def translational_dofs(self) -> tuple[np.ndarray, np.ndarray]:
        """x and y DOFs of every shaft node."""
        return self.node_dof.copy(), self.node_dof + 1


def layout_dofs(mesh: Mesh, elements) -> Layout:
    """Number the DOFs of ``mesh`` and of the extra DOFs ``elements`` declare."""
    extra = np.zeros(mesh.n_nodes, dtype=np.int64)
    requests = []
    for e in elements:
        for key, x, count in getattr(e, "extra_dofs", lambda: [])():
            k = mesh.node_at(x)
            requests.append((key, k, int(extra[k])))
            extra[k] += count
    sizes = 4 + extra
    node_dof = np.concatenate([[0], np.cumsum(sizes)[:-1]]).astype(np.int64)
    extra_dof = {key: int(node_dof[k] + 4 + off) for key, k, off in requests}
    return Layout(mesh=mesh, node_dof=node_dof, extra_dof=extra_dof, n_dof=int(np.sum(sizes)))
