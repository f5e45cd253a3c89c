"""What actuators attach to their stations: a moving mass, a stiffness, a damping.

An actuator plug-in declares them (``Actuator.structure()``: ``mass`` kg, ``stiffness``
N/m, ``damping`` N s/m along its line of action); they are the structure's, so modes,
Campbell diagrams and every response see them as they would a disk or a bearing on that
one DOF.  The sign of the direction squares away: ``M[d, d] += m``.
"""
from __future__ import annotations

from dataclasses import dataclass

from .base import Entries

MATRIX_OF = {"mass": "M", "stiffness": "K", "damping": "C"}


@dataclass(frozen=True)
class Attached:
    """Mass, stiffness and damping an actuator ``name`` attaches at ``station`` along ``direction``."""

    name: str
    station: object         # rig.types.Station
    direction: str
    values: tuple           # ((kind, value), ...), kinds of MATRIX_OF
    key_path: str = ""

    def contributions(self, layout) -> list:
        d, _ = layout.station_dof(self.station, self.direction)
        return [Entries.constant(MATRIX_OF[kind], [d], [d], [value]) for kind, value in self.values if value]


def attached_values(model) -> tuple:
    """``((kind, value), ...)`` of a model's declared structure, in a fixed order."""
    declared = model.structure() if callable(getattr(model, "structure", None)) else {}
    return tuple((kind, float(declared[kind])) for kind in MATRIX_OF if kind in declared)


def rig_parts(rig) -> tuple:
    """What of the rig this kind is made from (the builder's reuse key: rotor_parts)."""
    return tuple((a.station, a.direction, attached_values(a.model) if a.model is not None else ())
                 for a in rig.actuators)


def from_rig(rig, mesh):
    out = []
    for i, a in enumerate(rig.actuators):
        values = attached_values(a.model) if a.model is not None else ()
        if any(v for _, v in values):
            out.append(Attached(a.name, a.station, a.direction, values, f"actuators[{i}]"))
    return out
