"""The plant: structure (elements on DOFs) and blocks with named ports, built once from a rig.

``build(rig)`` makes it; the analyses in :mod:`rotorsim.analysis` are queries on it;
:mod:`rotorsim.plant.frequency` (dynamic stiffness) and :mod:`rotorsim.plant.state_space`
(first-order state space) join the parts, the controller being the reduction of the rig's
block diagram (:mod:`rotorsim.plant.diagram`).
"""
from ..errors import InputError, Problem
from .build import build  # noqa: F401
from .plant import Plant  # noqa: F401


def as_plant(rig_or_plant, avc: bool | None = None, loop: str | None = None) -> Plant:
    """The plant of a rig (built) or a plant, with the loop chosen once.

    ``loop`` ``"open"`` (actuators attached, zero command) or ``"closed"`` (a controller
    needed) is every query's loop argument; ``avc`` True/False is its older spelling, kept as
    an alias (True = closed).  Neither: the plant's own loop (a new plant: closed when there
    is a controller).  Both, disagreeing, is refused.
    """
    plant = build(rig_or_plant)
    if loop is not None:
        if loop not in ("open", "closed"):
            raise InputError([Problem("loop", loop, "open or closed", plant.source)])
        if avc is not None and bool(avc) != (loop == "closed"):
            raise InputError([Problem("avc", avc, f"no avc beside loop={loop!r} (avc is loop's older name: "
                                      "give one of them)", plant.source)])
        return plant.with_loop(loop)
    return plant if avc is None else plant.with_avc(avc)
