"""Analyses: functions over a rig (or prepared system) returning small results."""
from .campbell import CampbellResult, campbell  # noqa: F401
from .modes import ModesResult, modes  # noqa: F401
from .sweep import SweepResult, sweep  # noqa: F401
from .system import RotorSystem, prepare  # noqa: F401
