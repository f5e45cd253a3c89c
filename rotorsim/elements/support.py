"""Ideal support: lateral motions held at zero at a shaft node (removed from the system)."""
from __future__ import annotations

from dataclasses import dataclass

_OFFSET = {"x": 0, "y": 1, "rx": 2, "ry": 3}


@dataclass(frozen=True)
class Support:
    x: float
    fix: tuple
    key_path: str = ""     # where the rig declares it, for refusals (supports[0])

    def contributions(self, layout) -> list:
        return []

    def constrained_dofs(self, layout) -> list:
        d = layout.node_dof_at(self.x)
        return [d + _OFFSET[f] for f in self.fix]


def rig_parts(rig) -> tuple:
    """What of the rig this kind is made from (the builder's reuse key: rotor_parts)."""
    return rig.supports


def from_rig(rig, mesh):
    return [Support(s.x, tuple(s.fix), f"supports[{i}]") for i, s in enumerate(rig.supports)]
