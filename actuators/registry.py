"""Finding actuator types: built-ins by name, third-party ones by entry point.

A package provides actuator types by declaring, in its ``pyproject.toml``::

    [project.entry-points."rotorsim.actuators"]
    my_type = "my_package.module:MyActuator"

A plug-in that fails to load (import error, not an :class:`Actuator`, name
taken) is reported with its name and error; it never stops the others loading.
That includes a plug-in that calls ``sys.exit`` or raises another
``BaseException`` on import (only a real Ctrl-C, ``KeyboardInterrupt``, passes),
and one whose import does not finish: it is given ``IMPORT_TIMEOUT_S`` seconds in a
helper thread and then reported as broken (an import cannot be interrupted, so the
thread is left behind as a daemon).  Names alone (:func:`registered_type_names`)
need no import at all.
"""
from __future__ import annotations

import importlib
import threading
from dataclasses import dataclass
from importlib import metadata

from .base import Actuator

ENTRY_POINT_GROUP = "rotorsim.actuators"
IMPORT_TIMEOUT_S = 10.0   # for one plug-in's import; the built-ins import in ~0.1 s

BUILTINS = {
    "piezohydraulic": "actuators.piezohydraulic:PiezohydraulicActuator",
    "hydraulic": "actuators.hydraulic:HydraulicActuator",
    "transfer_function": "actuators.transfer_function:TransferFunctionActuator",
    "pusher": "actuators.pusher:Pusher",
    "magnetic_bearing": "actuators.magnetic_bearing:MagneticBearing",
}


@dataclass(frozen=True)
class ActuatorTypeInfo:
    """One actuator type as ``rotorsim actuators`` lists it."""

    name: str
    description: str
    source: str  # "built-in" or "entry point <dist>:<module>"
    error: str | None = None


class ActuatorLoadError(KeyError):
    """A plug-in was found under that name but could not be loaded.

    A :class:`KeyError` so that callers that handle unknown names handle this too;
    ``args[0]`` is the message naming the plug-in and its error.
    """

    def __str__(self) -> str:
        return str(self.args[0])


def _load_target(target: str):
    module, _, attr = target.partition(":")
    obj = importlib.import_module(module)
    for part in attr.split("."):
        obj = getattr(obj, part)
    return obj


def _entry_points():
    return list(metadata.entry_points(group=ENTRY_POINT_GROUP))


def _source(ep) -> str:
    dist = getattr(ep, "dist", None)
    name = dist.metadata["Name"] if dist is not None else "?"
    return f"entry point {name}:{ep.module}"


def _check_class(obj, name: str) -> type[Actuator]:
    if not (isinstance(obj, type) and issubclass(obj, Actuator)):
        raise TypeError(f"{obj!r} is not a subclass of actuators.Actuator")
    if obj.type_name != name:
        raise TypeError(f"its type_name is {obj.type_name!r}, but it is registered as {name!r}")
    return obj


def _bounded_load(ep):
    """``ep.load()`` in a daemon thread, given ``IMPORT_TIMEOUT_S`` to finish."""
    box = {}

    def work():
        try:
            box["value"] = ep.load()
        except BaseException as err:  # SystemExit too: handed to the caller as an error
            box["error"] = err

    thread = threading.Thread(target=work, name=f"rotorsim-plugin-import-{ep.name}", daemon=True)
    thread.start()
    thread.join(IMPORT_TIMEOUT_S)   # interruptible: a Ctrl-C still ends the program
    if thread.is_alive():
        raise TimeoutError(f"its import did not finish within {IMPORT_TIMEOUT_S:g} s")
    if "error" in box:
        raise box["error"]
    return box["value"]


def _load_entry_point(ep) -> type[Actuator]:
    try:
        return _check_class(_bounded_load(ep), ep.name)
    except KeyboardInterrupt:
        raise
    except BaseException as err:  # a broken plug-in (even sys.exit) must not take the others down
        raise ActuatorLoadError(
            f"actuator plug-in {ep.name!r} ({_source(ep)}, {ep.value}) failed to load:"
            f" {type(err).__name__}: {err}") from err


def get_actuator_type(name: str) -> type[Actuator]:
    """The actuator class registered as ``name``.

    Raises
    ------
    KeyError
        ``KeyError(name)`` if no type has that name; :class:`ActuatorLoadError`
        (a KeyError whose message names the plug-in and its error) if a plug-in
        of that name exists but fails to load.

    Examples
    --------
    >>> get_actuator_type("pusher").type_name
    'pusher'
    """
    if name in BUILTINS:
        return _check_class(_load_target(BUILTINS[name]), name)
    for ep in _entry_points():
        if ep.name == name:
            return _load_entry_point(ep)
    raise KeyError(name)


def available_actuator_types() -> list[ActuatorTypeInfo]:
    """Every type, built-ins first, then plug-ins by name; broken ones carry ``error``."""
    out = []
    for name, target in BUILTINS.items():
        cls = _load_target(target)
        out.append(ActuatorTypeInfo(name, cls.description, "built-in"))
    seen = set(BUILTINS)
    for ep in sorted(_entry_points(), key=lambda e: e.name):
        source = _source(ep)
        if ep.name in seen:
            out.append(ActuatorTypeInfo(ep.name, "", source,
                                        f"name {ep.name!r} is already taken; this one is ignored"))
            continue
        seen.add(ep.name)
        try:
            cls = _load_entry_point(ep)
        except ActuatorLoadError as err:
            out.append(ActuatorTypeInfo(ep.name, "", source, str(err)))
            continue
        out.append(ActuatorTypeInfo(ep.name, cls.description, source))
    return out


def registered_type_names() -> list[str]:
    """Every registered name, built-ins first, without importing any plug-in.

    For messages such as "expected one of ...": a plug-in that hangs or exits on
    import cannot spoil the refusal of a misspelt type.
    """
    names = list(BUILTINS)
    names += sorted({ep.name for ep in _entry_points()} - set(BUILTINS))
    return names


def available_types() -> list[str]:
    """Names of the types that load (for messages such as "expected one of ...")."""
    return sorted(t.name for t in available_actuator_types() if t.error is None)
