"""Rigid disk on a shaft node: mass, diametral and polar inertia, gyroscopics."""
from __future__ import annotations

from dataclasses import dataclass

from .base import Entries


@dataclass(frozen=True)
class Disk:
    name: str
    x: float
    mass: float
    Ip: float
    Id: float
    key_path: str = ""     # where the rig declares it, for refusals (disks[0])

    def contributions(self, layout) -> list:
        d = layout.node_dof_at(self.x)
        mass = Entries.constant("M", [d, d + 1, d + 2, d + 3], [d, d + 1, d + 2, d + 3],
                               [self.mass, self.mass, self.Id, self.Id])
        # rot_x row: +Ip W rot_y'; rot_y row: -Ip W rot_x'
        gyro = Entries.constant("G", [d + 2, d + 3], [d + 3, d + 2], [self.Ip, -self.Ip])
        return [mass, gyro]


def rig_parts(rig) -> tuple:
    """What of the rig this kind is made from (the builder's reuse key: rotor_parts)."""
    return rig.disks


def from_rig(rig, mesh):
    return [Disk(d.name, d.x, d.mass, d.Ip, d.Id, f"disks[{i}]") for i, d in enumerate(rig.disks)]
