"""Shaft: Timoshenko (or Rayleigh, Euler-Bernoulli) beam elements of the mesh.

One element object stands for every beam element of the mesh, because their
matrices are computed together by the numba kernels of
:mod:`rotorsim.fe.shaft_kernels`.  Stationary damping ``alpha M_e + beta K_e`` and
internal damping ``eta K_e`` on the motion relative to the spinning shaft: in the
fixed frame that adds ``eta K_e`` to C and the circulatory ``Kc = -eta K_e J`` per
unit spin speed, ``J`` turning each node's (x, y) and (rot_x, rot_y) by +90 deg.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..fe.shaft_kernels import shaft_element_matrices
from ..model.mesh import Mesh
from .base import Blocks

SHEAR = {"timoshenko": True, "rayleigh": False, "euler": False}
ROTARY = {"timoshenko": True, "rayleigh": True, "euler": False}
# +90 degrees about z on one element's DOFs (x, y, rot_x, rot_y) of both nodes
_TURN = np.kron(np.eye(4), np.array([[0.0, -1.0], [1.0, 0.0]]))


@dataclass(frozen=True)
class ShaftElements:
    mesh: Mesh
    key_path: str = "shaft"   # for refusals: the sections together

    def contributions(self, layout) -> list:
        mesh = self.mesh
        if not mesh.n_elements:
            return []
        Ke, Me, Ge = shaft_element_matrices(mesh.length, mesh.od, mesh.id, mesh.E, mesh.G, mesh.rho,
                                            mesh.kappa, SHEAR[mesh.beam], ROTARY[mesh.beam])
        dofs = layout.element_dofs()
        out = [Blocks("K", dofs, Ke), Blocks("M", dofs, Me), Blocks("G", dofs, Ge)]
        alpha = mesh.damping_alpha[:, None, None]
        eta = mesh.damping_internal[:, None, None]
        beta = mesh.damping_beta[:, None, None] + eta
        if np.any(alpha) or np.any(beta):
            out.append(Blocks("C", dofs, alpha * Me + beta * Ke))
        if np.any(eta):
            out.append(Blocks("Kc", dofs, np.ascontiguousarray(-eta * (Ke @ _TURN))))
        return out

    def euler_bernoulli_gyroscopic(self, layout) -> list:
        """G in the Euler-Bernoulli form (shear parameter 0, rotary inertia on): the pattern
        ROSS's ``ShaftElement.Kst`` uses (rotorsim/fe/spin_acceleration.py, ``"ross"``)."""
        mesh = self.mesh
        if not mesh.n_elements:
            return []
        _, _, Ge = shaft_element_matrices(mesh.length, mesh.od, mesh.id, mesh.E, mesh.G, mesh.rho, mesh.kappa,
                                          False, True)
        return [Blocks("G", layout.element_dofs(), Ge)]


def rig_parts(rig) -> tuple:
    """What of the rig this kind is made from (the builder's reuse key: rotor_parts)."""
    return (rig.beam, rig.shaft)


def from_rig(rig, mesh):
    return [ShaftElements(mesh)]
