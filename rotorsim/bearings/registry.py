"""Finding bearing models: built-ins by name, third-party ones by entry point.

A package provides a bearing model by declaring, in its ``pyproject.toml``::

    [project.entry-points."rotorsim.bearings"]
    my_bearing = "my_package.module:MyBearing"

and a rig uses it as ``{name, x, type: my_bearing, params: {...}}``.  The class is a
:class:`~rotorsim.bearings.base.BearingModel` with ``type_name`` equal to the name it
is registered under and a classmethod ``from_params(params, key_path)``.  Loading is
contained as for actuator plug-ins (:mod:`actuators.registry`): a plug-in that fails
to import, exits, hangs or is not a bearing model is reported by name with its
error and never stops the others loading.
"""
from __future__ import annotations

from importlib import metadata

from actuators.registry import _bounded_load, _load_target, _source

from .base import BearingModel

ENTRY_POINT_GROUP = "rotorsim.bearings"

BUILTINS = {
    "coefficients": "rotorsim.bearings.table:TabulatedBearing",
    "constant": "rotorsim.bearings.table:ConstantBearing",
    "plain_journal": "rotorsim.bearings.plain_journal:PlainJournalBearing",
}


class BearingLoadError(KeyError):
    """A plug-in was found under that name but could not be loaded (a KeyError whose
    ``args[0]`` is the message naming the plug-in and its error)."""

    def __str__(self) -> str:
        return str(self.args[0])


def _entry_points():
    return list(metadata.entry_points(group=ENTRY_POINT_GROUP))


def _check_class(obj, name: str) -> type[BearingModel]:
    if not (isinstance(obj, type) and issubclass(obj, BearingModel)):
        raise TypeError(f"{obj!r} is not a subclass of rotorsim.bearings.BearingModel")
    if obj.type_name != name:
        raise TypeError(f"its type_name is {obj.type_name!r}, but it is registered as {name!r}")
    if name not in BUILTINS and not callable(getattr(obj, "from_params", None)):
        raise TypeError("it has no classmethod from_params(params, key_path)")
    return obj


def get_bearing_type(name: str) -> type[BearingModel]:
    """The bearing model class registered as ``name``.

    Raises
    ------
    KeyError
        ``KeyError(name)`` if no model has that name; :class:`BearingLoadError` if a
        plug-in of that name exists but fails to load.

    Examples
    --------
    >>> get_bearing_type("plain_journal").type_name
    'plain_journal'
    """
    if name in BUILTINS:
        return _check_class(_load_target(BUILTINS[name]), name)
    for ep in _entry_points():
        if ep.name == name:
            try:
                return _check_class(_bounded_load(ep), ep.name)
            except KeyboardInterrupt:
                raise
            except BaseException as err:  # a broken plug-in (even sys.exit) must not take the others down
                raise BearingLoadError(
                    f"bearing plug-in {ep.name!r} ({_source(ep)}, {ep.value}) failed to load:"
                    f" {type(err).__name__}: {err}") from err
    raise KeyError(name)


def registered_bearing_types() -> list[str]:
    """Every registered name, built-ins first, without importing any plug-in."""
    return list(BUILTINS) + sorted({ep.name for ep in _entry_points()} - set(BUILTINS))
