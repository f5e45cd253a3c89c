"""Bearing housing: a lumped mass with its own x and y DOFs, tied to ground.

The housing's DOFs follow its node's, which keeps the matrices banded.
"""
from __future__ import annotations

from dataclasses import dataclass

from ..rig.types import BEARING_COEFFICIENTS
from .base import Entries, connection_entries


@dataclass(frozen=True)
class Housing:
    bearing: str
    x: float
    mass: float
    coefficient: object      # key -> Coefficient, housing to ground
    key_path: str = ""       # where the rig declares it, for refusals (bearings[1].housing)

    @property
    def key(self):
        return ("housing", self.bearing)

    def extra_dofs(self) -> list:
        return [(self.key, self.x, 2)]

    def contributions(self, layout) -> list:
        h = layout.extra_dof[self.key]
        return [Entries.constant("M", [h, h + 1], [h, h + 1], [self.mass, self.mass]),
                *connection_entries(self.coefficient, BEARING_COEFFICIENTS, h, None)]


def rig_parts(rig) -> tuple:
    """What of the rig this kind is made from (the builder's reuse key: rotor_parts)."""
    return tuple((b.name, b.x, b.housing) for b in rig.bearings if b.housing is not None)


def from_rig(rig, mesh):
    return [Housing(b.name, b.x, b.housing.mass, b.housing.coefficient, f"bearings[{i}].housing")
            for i, b in enumerate(rig.bearings) if b.housing is not None]
