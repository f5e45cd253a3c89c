"""Bearing models: what a bearing element asks for its K, C and M at a speed.

- :class:`ConstantBearing`, :class:`TabulatedBearing` (the rig's ``kxx: ...`` keys);
- :class:`~rotorsim.bearings.plain_journal.PlainJournalBearing` (fluid film from
  geometry, oil and load: short-bearing closed form or the finite-length Reynolds
  equation);
- plug-ins through the entry point group ``rotorsim.bearings``
  (:mod:`rotorsim.bearings.registry`).

See docs/bearings.md.
"""
from .base import BEARING_COEFFICIENTS, BearingCoefficients, BearingModel  # noqa: F401
from .registry import BearingLoadError, get_bearing_type, registered_bearing_types  # noqa: F401
from .table import ZERO, Coefficient, ConstantBearing, TabulatedBearing  # noqa: F401
