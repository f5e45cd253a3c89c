"""A plug-in's own code failing, told as its failure (not as a bad rig value).

When an actuator plug-in's ``from_params``, ``channels``, ``transfer`` or
``state_space`` raises something other than :class:`~rotorsim.errors.InputError`,
the rig's numbers are not what is wrong: the plug-in's code is.  Its author needs
the plug-in named, the exception, the method it came from and (``rotorsim --debug``)
the traceback, so the problem keeps the formatted exception chain as text (text, not
the exception: it travels to and from study worker processes by pickling).
"""
from __future__ import annotations

import os
import traceback
from dataclasses import dataclass, field

from .errors import Problem

#: the methods the framework calls on a plug-in; a failure is named by the first of them
#: found in the traceback (a helper the plug-in calls from there is its own business)
ENTRY_POINTS = ("from_params", "channels", "transfer", "state_space", "structure")


@dataclass(frozen=True)
class PluginFailure(Problem):
    """A :class:`~rotorsim.errors.Problem` whose message is the plug-in's failure itself
    (``expected`` holds it) and which carries the traceback text for ``--debug``."""

    trace: str = field(default="", compare=False, repr=False)

    def message(self) -> str:
        where = f"{self.source}: " if self.source else ""
        return f"{where}{self.key_path}: {self.expected}"


def _entry_point(cls, err: BaseException, default: str) -> str:
    """The plug-in method the framework called when ``err`` was raised (``default`` if unseen)."""
    try:
        import inspect
        own = os.path.abspath(inspect.getfile(cls))
    except (TypeError, OSError):   # a class made at run time has no file
        own = None
    tb = err.__traceback__
    while tb is not None:
        code = tb.tb_frame.f_code
        if code.co_name in ENTRY_POINTS and (own is None or os.path.abspath(code.co_filename) == own):
            return code.co_name
        tb = tb.tb_next
    return default


def plugin_failure(cls, err: BaseException, called: str, key_path: str, source: str = "") -> PluginFailure:
    """The problem "plug-in NAME (module:Class) raised Type: text in METHOD".

    ``called`` is the method the framework called; the method named is the plug-in's
    own that the traceback passes through first (``channels`` under the base class's
    ``transfer``), else ``called``.
    """
    name = getattr(cls, "type_name", "") or cls.__name__
    where = _entry_point(cls, err, called)
    text = (f"plug-in {name} ({cls.__module__}:{cls.__qualname__}) raised "
            f"{type(err).__name__}: {err} in {where}")
    trace = "".join(traceback.format_exception(type(err), err, err.__traceback__))
    return PluginFailure(key_path, name, text, source, trace)
