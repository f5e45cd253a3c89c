"""Rig files: load, validate, and the validated :class:`Rig` objects."""
from .types import (  # noqa: F401
    Bearing, Coefficient, ControllerSpec, ActuatorSpec, Disk, Housing, Imbalance, Loop,
    Material, Rig, Section, Sensor, Station, Support,
)
from .loader import load_rig, rig_from_dict  # noqa: F401
