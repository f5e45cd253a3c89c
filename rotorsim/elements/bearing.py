"""Bearing: a linear connection from a shaft node to ground or to its housing.

The element asks its bearing model (:mod:`rotorsim.bearings`) for the twelve
coefficients: stiffness ``k``, damping ``c`` and mass ``m`` (seals, squeeze-film
dampers: added mass), each ``xx xy yx yy``.  The force on the shaft is
``-(K d + C d' + M d'')`` with ``d`` the shaft motion relative to the housing (or to
ground).  A model that depends on its static load (a fluid film) is resolved by the
builder from the rotor's statics (:func:`rotorsim.fe.statics.resolve_bearing_loads`)
before the element is assembled.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

from ..bearings.base import BEARING_COEFFICIENTS, BearingModel
from ..bearings.factory import model_for
from .base import connection_entries


@dataclass(frozen=True)
class Bearing:
    name: str
    x: float
    model: BearingModel
    housed: bool
    key_path: str = ""     # where the rig declares it, for refusals (bearings[1])

    def coefficient(self, key: str):
        """One coefficient of the model (``at(speed)``), as assembly reads it."""
        return self.model.entry(key)

    @property
    def needs_load(self) -> bool:
        return bool(self.model.needs_load)

    def at_load(self, loads) -> "Bearing":
        """This bearing with its model evaluated at static ``loads`` (n_speeds, 2)."""
        return replace(self, model=self.model.at_load(loads))

    def contributions(self, layout) -> list:
        if self.needs_load:    # pragma: no cover - the builder resolves loads first
            raise ValueError(f"bearing {self.name!r}: its model needs the static load first")
        house = layout.extra_dof[("housing", self.name)] if self.housed else None
        return connection_entries(self.coefficient, BEARING_COEFFICIENTS, layout.node_dof_at(self.x), house)


def rig_parts(rig) -> tuple:
    """What of the rig this kind is made from (the builder's reuse key: rotor_parts)."""
    return rig.bearings


def from_rig(rig, mesh):
    return [Bearing(b.name, b.x, model_for(b, f"bearings[{i}]", rig.source), b.housing is not None, f"bearings[{i}]")
            for i, b in enumerate(rig.bearings)]
