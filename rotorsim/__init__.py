"""rotorsim: finite-element rotordynamics with actuator plug-ins and active vibration control.

The analyses are imported on first use, so that ``import actuators`` or
``rotorsim actuators`` do not load the finite-element and numba machinery. Each
analysis reached here runs with one BLAS thread unless ``OMP_NUM_THREADS``,
``OPENBLAS_NUM_THREADS`` or ``MKL_NUM_THREADS`` is set (:mod:`rotorsim.threads`).

Examples
--------
>>> import numpy as np, rotorsim
>>> rig = rotorsim.load_rig("rigs/friswell_5_9_1.yaml")           # doctest: +SKIP
>>> rotorsim.modes(rig, 4000.0).to_dict()["modes"][0]             # doctest: +SKIP
>>> rotorsim.campbell(rig, np.linspace(0, 10000, 41)).critical_speeds_rpm  # doctest: +SKIP
>>> rotorsim.sweep(rig, np.linspace(0, 6000, 301), avc=True)      # doctest: +SKIP
>>> avc = rotorsim.load_rig(rotorsim.shipped_rig("nasa_lewis_avc"))  # doctest: +SKIP
"""
from .errors import InputError, Problem  # noqa: F401
from .shipped import shipped_rig, shipped_rigs  # noqa: F401

__version__ = "0.1.0"

from .registry import NAMES as _ANALYSES  # every analysis, declared once (rotorsim/registry.py)
__all__ = ["load_rig", "shipped_rig", "shipped_rigs", "InputError", "Problem", "study", "load_study", "tune", *_ANALYSES]


def load_rig(path, overrides=None, allow_implausible=False):
    """Load and validate a rig file; raises :class:`InputError` when it is refused.

    ``overrides`` (key path -> value, e.g. ``{"controller.kp": 8.0, "bearings[1].kxx": 2e7}``)
    are set on the file's values before they are checked (:mod:`rotorsim.rig.overrides`).
    ``allow_implausible=True`` accepts magnitudes outside their quantity's plausible range
    (a shaft in mm, E in GPa: :mod:`rotorsim.rig.plausible`) with a warning each.
    """
    from .rig import load_rig as _load
    return _load(path, overrides=overrides, allow_implausible=allow_implausible)


def __getattr__(name):
    if name in _ANALYSES:
        from .registry import analysis  # its module loads numpy and scipy: the limit reaches their BLAS
        from .threads import one_blas_thread

        func = one_blas_thread(analysis(name).load())
        globals()[name] = func  # wrapped once: rotorsim.modes is rotorsim.modes
        return func
    if name in ("study", "load_study"):
        # rotorsim.study is the package rotorsim/study, callable as the function study()
        import importlib
        pkg = importlib.import_module(".study", __name__)
        return pkg if name == "study" else pkg.load_study
    if name == "tune":
        from .study.tune import tune
        return tune
    raise AttributeError(f"module 'rotorsim' has no attribute {name!r}")


def __dir__():
    # the analyses are loaded on first use; list them so dir() and tab completion find them
    return sorted(set(globals()) | set(__all__))
