"""The sign rule every actuator keeps, built-in or plug-in, checked once after loading.

rig-format.md: "a passive actuator resists motion: at low frequency, force per
motion is negative".  A motion channel with ``H_motion(0) > 0`` is a negative
stiffness on the rotor (a magnetic bearing's, say): with zero command it can
make a stable rotor unstable, so it is refused unless the actuator's params say
``allow_unstable: true``.  The key belongs to rotorsim, so the rule is the same
for types that never heard of it: it is taken out of the params before the
plug-in's ``from_params`` sees them, unless the class says
``reads_allow_unstable = True`` (the built-ins read it to accept unstable poles).
"""
from __future__ import annotations

import numpy as np

from .validate import Checker, join

KEY = "allow_unstable"
#: built-in types whose negative stiffness is their physics, not a fitting or sign slip:
#: an active magnetic bearing pulls towards the nearer magnet (ks > 0) by nature and is
#: only ever run under feedback; with zero command the analyses report the rotor unstable
NEGATIVE_STIFFNESS_BY_NATURE = {"magnetic_bearing": "actuators.magnetic_bearing"}


def split_allow_unstable(ck: Checker, cls, params: dict, path: str):
    """``(params for from_params, allowed)``; a non-boolean value is a problem (None)."""
    allowed = params.get(KEY, False)
    if not isinstance(allowed, bool):
        ck.add(join(path, KEY), allowed, "true or false")
        return params, None
    if getattr(cls, "reads_allow_unstable", False):
        return params, allowed
    return {k: v for k, v in params.items() if k != KEY}, allowed


def check_motion_sign(ck: Checker, model, params: dict, path: str, allowed: bool) -> bool:
    """Record a problem and return False when the motion channel has negative stiffness."""
    if allowed or _by_nature(model):
        return True
    with np.errstate(all="ignore"):
        # the transfer function at s = 0 exactly (no realization round-off around zero)
        hm0 = complex(np.asarray(model.transfer(np.array([0j]))[1]).ravel()[0])
    if not np.isfinite(hm0) or hm0.real <= 0.0:
        return True
    ck.add(path, params,
           f"a motion channel that resists motion, H_motion(0) <= 0 N/m (found {hm0.real:.6g} N/m,"
           f" a negative stiffness on the rotor that can make it unstable with zero command);"
           f" set {join(path, KEY)}: true if that is intended")
    return False


def _by_nature(model) -> bool:
    """The built-in class itself (a plug-in cannot take a built-in's name), not a look-alike."""
    cls = type(model)
    return NEGATIVE_STIFFNESS_BY_NATURE.get(getattr(cls, "type_name", None)) == cls.__module__
