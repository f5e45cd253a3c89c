"""Structural elements: each kind one module declaring its DOFs and matrix contributions.

``KINDS`` lists the modules; each has ``from_rig(rig, mesh) -> [element, ...]`` and
``rig_parts(rig)``, what of the rig it is made from (so the builder's reuse key,
``rotor_parts``, is derived from the kinds and cannot miss one).  Only the builder
(:mod:`rotorsim.plant.build`) calls them.  A new element kind is a module here, its entry in
``KINDS``, its rig validation and its documentation: no solver changes.
"""
from . import attached, bearing, disk, housing, shaft, support
from .base import MATRICES, SPEED_DEPENDENT, Blocks, Entries  # noqa: F401

KINDS = (shaft, disk, bearing, housing, support, attached)


def rig_parts(rig) -> tuple:
    """What of ``rig`` the elements of every kind are made from, in ``KINDS`` order."""
    return tuple(kind.rig_parts(rig) for kind in KINDS)


def elements_from_rig(rig, mesh) -> list:
    """Every element of ``rig``'s structure, in ``KINDS`` order."""
    return [e for kind in KINDS for e in kind.from_rig(rig, mesh)]
