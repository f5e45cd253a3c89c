"""Analyses: functions over a rig (or prepared system) returning small results."""
from .campbell import CampbellResult, campbell  # noqa: F401
from .closed_loop_sweep import ClosedLoopSweepResult, sweep  # noqa: F401
from .critical_map import CriticalSpeedMap, critical_speed_map  # noqa: F401
from .modes import ModesResult, modes  # noqa: F401
from .reduction import ReducedRotor, reduce_rotor  # noqa: F401
from .runup import RunupResult, runup  # noqa: F401
from .stability import StabilityResult, stability  # noqa: F401
from .sweep import SweepResult  # noqa: F401
from .system import RotorSystem, prepare  # noqa: F401
