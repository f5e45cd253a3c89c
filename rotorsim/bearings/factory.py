"""The bearing model of a rig's bearing entry (plain data -> a model object)."""
from __future__ import annotations

from .registry import get_bearing_type
from .table import TabulatedBearing


def model_for(bearing, key_path: str = "bearings", source: str = ""):
    """The :class:`~rotorsim.bearings.base.BearingModel` of a validated rig bearing.

    ``coefficients`` bearings (the rig's ``kxx: ...`` keys) are a
    :class:`TabulatedBearing` of exactly those coefficients; other types are made by
    their class from the validated ``params``.
    """
    kind = getattr(bearing, "type", "coefficients")
    if kind == "coefficients":
        return TabulatedBearing(bearing.coefficients)
    cls = get_bearing_type(kind)
    if kind == "plain_journal":     # its refusals (a load the film cannot carry) name the rig file
        return cls.from_params(dict(bearing.params), key_path, source)
    return cls.from_params(dict(bearing.params), key_path)
