"""Errors for refused input.

Every refusal of user input (a rig file, a measurement file, actuator parameters,
command-line values) is an :class:`InputError` carrying one :class:`Problem` per
thing that is wrong.  The command line prints each problem on its own line and
exits with status 2; nothing numeric happens before the input is accepted.
"""
from __future__ import annotations

import re
import reprlib
from dataclasses import dataclass, replace

MAX_VALUE_CHARS = 200   # of a found value in a message: a 50 MB string is not echoed
# control characters (ANSI escapes start with ESC) and lone surrogates: text with them
# means nothing shown and breaks terminals and UTF-8 output
UNSHOWABLE = re.compile("[\x00-\x08\x0b-\x1f\x7f-\x9f\ud800-\udfff]")


def _make_repr() -> reprlib.Repr:
    r = reprlib.Repr()
    # bounded breadth and depth: a list built from YAML aliases may hold 9**9 items
    r.maxlevel, r.maxlist, r.maxtuple, r.maxdict, r.maxset = 4, 24, 24, 16, 16
    r.maxstring, r.maxother, r.maxlong = MAX_VALUE_CHARS, MAX_VALUE_CHARS, 60
    return r


_REPR = _make_repr()


def brief_repr(value) -> str:
    """``repr(value)`` with bounded work and length (at most ~``MAX_VALUE_CHARS``).

    Control characters are escaped (``repr`` does that for strings), so a value
    never writes terminal escapes into a message.
    """
    text = _REPR.repr(value)
    if len(text) > MAX_VALUE_CHARS + 20:
        text = text[:MAX_VALUE_CHARS] + "..."
    # repr keeps printable non-ASCII as is, but a lone surrogate cannot be encoded
    return text.encode("utf-8", "backslashreplace").decode("utf-8")


@dataclass(frozen=True)
class Problem:
    """One thing wrong with an input.

    Parameters
    ----------
    key_path : str
        Where it is, e.g. ``bearings[1].kxx.value``.
    value : object
        The value found (``None`` when the key is missing).
    expected : str
        What was expected, in words.
    source : str
        The file (or other source) the value came from.
    """

    key_path: str
    value: object
    expected: str
    source: str = ""

    def message(self) -> str:
        where = f"{self.source}: " if self.source else ""
        found = "missing" if self.value is _MISSING else f"found {brief_repr(self.value)}"
        return f"{where}{self.key_path}: {found}; expected {self.expected}"


class _Missing:
    def __repr__(self) -> str:  # pragma: no cover - only seen in messages
        return "<missing>"


_MISSING = _Missing()
MISSING = _MISSING  # public alias: the value of a Problem whose key is absent


class InputError(Exception):
    """Input refused, with one :class:`Problem` per issue found."""

    def __init__(self, problems: list[Problem]):
        self.problems = list(problems)
        super().__init__("\n".join(p.message() for p in self.problems))

    def with_source(self, source: str) -> "InputError":
        """Return a copy whose problems name ``source`` where they named none."""
        return InputError([
            # replace, not Problem(...): a subclass (a plug-in's failure) keeps its wording
            p if p.source else replace(p, source=source)
            for p in self.problems
        ])


def ill_conditioned_mass() -> InputError:
    """The mass matrix is positive definite in exact arithmetic (every mass > 0) but not
    in floating point: the rig mixes magnitudes too far apart."""
    return InputError([Problem("(model)", "the mass matrix",
                               "rig numbers whose masses and inertias give a positive definite "
                               "mass matrix in double precision (magnitudes too far apart)")])
