"""Rig -> Model: mesh, DOF map, and every component placed on its DOFs.

DOFs: four per shaft node (x, y, rot_x, rot_y), numbered node by node; a bearing
housing adds two DOFs (x, y) right after its node's, which keeps the matrices
banded with a small bandwidth.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..rig.types import Rig, Station
from .mesh import Mesh, build_mesh

_FIX_OFFSET = {"x": 0, "y": 1, "rx": 2, "ry": 3}
_DIRECTION = {"x": (0, 1.0), "y": (1, 1.0), "-x": (0, -1.0), "-y": (1, -1.0)}


@dataclass(frozen=True)
class Model:
    rig: Rig
    mesh: Mesh
    node_dof: np.ndarray            # first DOF of each node
    housing_dof: dict               # bearing name -> first DOF of its housing (x, y)
    n_dof: int
    fixed_dofs: np.ndarray          # DOFs held at zero by ideal supports
    bandwidth: int

    @property
    def beam(self) -> str:
        return self.rig.beam

    @property
    def free_dofs(self) -> np.ndarray:
        mask = np.ones(self.n_dof, bool)
        mask[self.fixed_dofs] = False
        return np.flatnonzero(mask)

    def element_dofs(self) -> np.ndarray:
        """(n_elements, 8) global DOFs of every shaft element."""
        left = self.node_dof[:-1, None] + np.arange(4)
        right = self.node_dof[1:, None] + np.arange(4)
        return np.hstack([left, right]).astype(np.int64)

    def station_dof(self, station: Station, direction: str) -> tuple[int, float]:
        """Global DOF and sign of a station's motion along ``direction``."""
        offset, sign = _DIRECTION[direction]
        if station.housing is not None:
            return self.housing_dof[station.housing] + offset, sign
        return int(self.node_dof[self.mesh.node_at(station.x)]) + offset, sign

    def translational_dofs(self) -> tuple[np.ndarray, np.ndarray]:
        """x and y DOFs of every shaft node."""
        return self.node_dof.copy(), self.node_dof + 1


def build_model(rig: Rig, extra_positions=()) -> Model:
    """Build the :class:`Model` of a validated rig."""
    mesh = build_mesh(rig, extra_positions)
    extra = np.zeros(mesh.n_nodes, dtype=np.int64)
    housing_nodes = []
    for b in rig.bearings:
        if b.housing is not None:
            k = mesh.node_at(b.x)
            housing_nodes.append((b.name, k, int(extra[k])))
            extra[k] += 2
    sizes = 4 + extra
    node_dof = np.concatenate([[0], np.cumsum(sizes)[:-1]]).astype(np.int64)
    housing_dof = {name: int(node_dof[k] + 4 + off) for name, k, off in housing_nodes}
    n_dof = int(np.sum(sizes))
    fixed = sorted({int(node_dof[mesh.node_at(s.x)]) + _FIX_OFFSET[f]
                    for s in rig.supports for f in s.fix})
    # bandwidth: shaft elements span two nodes' DOFs (and any housing DOFs between)
    bw = int(np.max(node_dof[1:] + 3 - node_dof[:-1])) if mesh.n_elements else 3
    for name, k, _ in housing_nodes:
        bw = max(bw, housing_dof[name] + 1 - int(node_dof[k]))
    return Model(rig=rig, mesh=mesh, node_dof=node_dof, housing_dof=housing_dof,
                 n_dof=n_dof, fixed_dofs=np.asarray(fixed, dtype=np.int64), bandwidth=bw)
