"""Bearing: a linear connection from a shaft node to ground or to its housing.

Twelve coefficients, each constant or tabulated over speed: stiffness ``k``,
damping ``c`` and mass ``m`` (seals, squeeze-film dampers: added mass), each
``xx xy yx yy``.  The force on the shaft is ``-(K d + C d' + M d'')`` with ``d`` the
shaft motion relative to the housing (or to ground).
"""
from __future__ import annotations

from dataclasses import dataclass

from ..rig.types import BEARING_COEFFICIENTS
from .base import connection_entries


@dataclass(frozen=True)
class Bearing:
    name: str
    x: float
    coefficient: object      # key -> Coefficient (the rig's Bearing.coefficient)
    housed: bool
    key_path: str = ""     # where the rig declares it, for refusals (bearings[1])

    def contributions(self, layout) -> list:
        house = layout.extra_dof[("housing", self.name)] if self.housed else None
        return connection_entries(self.coefficient, BEARING_COEFFICIENTS, layout.node_dof_at(self.x), house)


def rig_parts(rig) -> tuple:
    """What of the rig this kind is made from (the builder's reuse key: rotor_parts)."""
    return rig.bearings


def from_rig(rig, mesh):
    return [Bearing(b.name, b.x, b.coefficient, b.housing is not None, f"bearings[{i}]")
            for i, b in enumerate(rig.bearings)]
