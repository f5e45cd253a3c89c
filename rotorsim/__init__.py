"""rotorsim: finite-element rotordynamics with actuator plug-ins and active vibration control.

Examples
--------
>>> import numpy as np, rotorsim
>>> rig = rotorsim.load_rig("rigs/friswell_5_9_1.yaml")           # doctest: +SKIP
>>> rotorsim.modes(rig, 4000.0).to_dict()["modes"][0]             # doctest: +SKIP
>>> rotorsim.campbell(rig, np.linspace(0, 10000, 41)).critical_speeds_rpm  # doctest: +SKIP
"""
from .analysis import campbell, modes, prepare, reduce_rotor, runup, stability, sweep  # noqa: F401
from .errors import InputError, Problem  # noqa: F401

__version__ = "0.1.0"


def load_rig(path):
    """Load and validate a rig file; raises :class:`InputError` when it is refused."""
    from .rig import load_rig as _load
    return _load(path)
