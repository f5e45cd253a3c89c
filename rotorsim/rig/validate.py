"""Checking primitives shared by the rig validators.

A :class:`Checker` walks untrusted data (what YAML gave us, or a dict from a
Python caller) and never raises on bad input: each check records a
:class:`~rotorsim.errors.Problem` and returns ``None``, so a single pass
reports every problem in the file instead of stopping at the first.
"""
from __future__ import annotations

import difflib
from typing import Any, Iterable

from ..errors import MISSING, UNSHOWABLE, Problem, brief_repr
# YAML 1.1 loaders leave `1e6` (no dot) as a string, so numeric strings are numbers
# here, by the grammar every input shares (`1_000`, `0x10`, `nan`, Unicode digits and
# subnormals are refused on purpose)
from ..number_grammar import SMALLEST_NORMAL, parse_number, read_number

REQUIRED = object()  # default meaning "the key must be present"
#: added to the message for a string outside the number grammar (number_grammar.py)
NOT_DECIMAL = " written in ASCII decimal such as 12, -0.5 or 1e6 (0x10, 0b101, 1_000 and 1:00 are not numbers)"


def join(path: str, key: Any) -> str:
    """Key path of ``key`` inside ``path`` (``bearings[1]`` + ``kxx``)."""
    return f"{path}.{key}" if path else str(key)


def item(path: str, index: int) -> str:
    """Key path of list element ``index`` inside ``path``."""
    return f"{path}[{index}]"


def as_list(value: Any) -> list | None:
    """``value`` as a list if it is a sequence of entries, else ``None``.

    YAML gives lists; a Python caller of ``rig_from_dict`` may pass tuples or
    1-D numpy arrays, which mean the same.  Strings are not sequences here.
    """
    if isinstance(value, list):
        return value
    if isinstance(value, tuple):
        return list(value)
    if type(value).__module__ == "numpy" and getattr(value, "ndim", None) == 1:
        return value.tolist()
    return None


def _brief(value: Any) -> Any:
    """``value``, or a short description of it when its repr would flood the message."""
    # brief_repr is bounded: the repr of a list built from YAML aliases can be exponential
    if isinstance(value, (dict, list)) and len(brief_repr(value)) > 80:
        kind = "mapping" if isinstance(value, dict) else "list"
        return f"a {kind} of {len(value)} items"
    return value


def describe_bounds(gt=None, ge=None, lt=None, le=None, nonzero=False) -> str:
    parts = []
    if gt is not None:
        parts.append(f"> {gt:g}")
    if ge is not None:
        parts.append(f">= {ge:g}")
    if lt is not None:
        parts.append(f"< {lt:g}")
    if le is not None:
        parts.append(f"<= {le:g}")
    if nonzero:
        parts.append("not 0")
    return (" " + " and ".join(parts)) if parts else ""


class Checker:
    """Collects problems for one source while the data is checked.

    Parameters
    ----------
    source : str
        The file (or other origin) named in every problem.
    """

    def __init__(self, source: str):
        self.source = source
        self.problems: list[Problem] = []

    # -- recording -------------------------------------------------------
    def add(self, key_path: str, value: Any, expected: str) -> None:
        """Record one problem."""
        self.problems.append(Problem(key_path, value, expected, self.source))

    def merge(self, problems: Iterable[Problem]) -> None:
        """Record problems found by someone else (a plug-in), naming our source."""
        for p in problems:
            self.problems.append(
                p if p.source else Problem(p.key_path, p.value, p.expected, self.source))

    # -- containers ------------------------------------------------------
    def mapping(self, value: Any, path: str, what: str = "a mapping of keys to values"):
        """``value`` if it is a mapping, else record a problem and return ``None``."""
        if isinstance(value, dict):
            return value
        self.add(path, MISSING if value is MISSING else value, what)
        return None

    def sequence(self, data: dict, key: str, path: str, what: str, required: bool = False):
        """The list under ``key``; ``[]`` if absent (or empty) and optional.

        An optional list left empty in YAML (``disks:`` with nothing after it)
        reads as ``None``; that is taken as "no entries", not as an error.
        """
        where = join(path, key)
        value = data.get(key, MISSING)
        if value is MISSING or value is None:
            if required:
                self.add(where, MISSING, what)
                return None
            return []
        if as_list(value) is None:
            self.add(where, value, what)
            return None
        value = as_list(value)
        if required and not value:
            self.add(where, value, what)
            return None
        return value

    def keys(self, data: dict, path: str, allowed: Iterable[str]) -> None:
        """Refuse keys outside ``allowed``, suggesting the closest known key."""
        allowed = list(allowed)
        for key in data:
            if isinstance(key, str) and key in allowed:
                continue
            hint = ""
            if isinstance(key, str):
                close = difflib.get_close_matches(key, allowed, n=1)
                if close:
                    hint = f" (did you mean {close[0]!r}?)"
            self.add(join(path, key), _brief(data[key]),
                     f"no such key{hint}; allowed keys here: {', '.join(allowed)}")

    # -- scalars ---------------------------------------------------------
    def number(self, data: dict, key: str, path: str, default: Any = REQUIRED,
               **bounds) -> float | None:
        """The number under ``key``, within ``bounds`` (gt, ge, lt, le, nonzero).

        Returns ``default`` when the key is absent and a default is given,
        ``None`` after recording a problem.
        """
        where = join(path, key)
        if key not in data:
            if default is REQUIRED:
                self.add(where, MISSING, "a number" + describe_bounds(**bounds))
                return None
            return default
        return self.value_number(data[key], where, **bounds)

    def value_number(self, value: Any, where: str, gt=None, ge=None, lt=None, le=None,
                     nonzero=False) -> float | None:
        """``value`` as a number within bounds, or ``None`` after recording why not."""
        bounds = describe_bounds(gt, ge, lt, le, nonzero)
        number = parse_number(value)
        if number is None:
            x = read_number(value)
            if isinstance(value, bool):
                self.add(where, value, f"a number{bounds}, not a boolean")
            elif x is not None and x != 0.0 and abs(x) < SMALLEST_NORMAL:
                self.add(where, value, f"a number{bounds} that is 0 or of magnitude >= "
                                       f"{SMALLEST_NORMAL:.4g} (a subnormal carries almost no digits)")
            elif x is None and isinstance(value, str):
                self.add(where, value, f"a finite number{bounds}{NOT_DECIMAL}")
            else:
                self.add(where, value, f"a finite number{bounds}")
            return None
        if ((gt is not None and not number > gt) or (ge is not None and not number >= ge)
                or (lt is not None and not number < lt) or (le is not None and not number <= le)
                or (nonzero and number == 0.0)):
            self.add(where, value, f"a number{bounds}")
            return None
        return number

    def integer(self, data: dict, key: str, path: str, default: Any = REQUIRED,
                ge: int | None = None, le: int | None = None) -> int | None:
        """A whole number under ``key`` (``20``, ``20.0`` and ``"2e1"`` all qualify)."""
        where = join(path, key)
        bound = " and ".join(b for b in (f">= {ge}" if ge is not None else "",
                                          f"<= {le}" if le is not None else "") if b)
        bound = f" {bound}" if bound else ""
        if key not in data:
            if default is REQUIRED:
                self.add(where, MISSING, f"a whole number{bound}")
                return None
            return default
        value = data[key]
        number = parse_number(value)
        if (number is None or not number.is_integer() or (ge is not None and number < ge)
                or (le is not None and number > le)):
            grammar = NOT_DECIMAL if isinstance(value, str) and read_number(value) is None else ""
            self.add(where, value, f"a whole number{bound}{grammar}")
            return None
        return int(number)

    def text(self, data: dict, key: str, path: str, default: Any = REQUIRED,
             choices: Iterable[str] | None = None, what: str = "a non-empty string"):
        """A non-empty string under ``key``, optionally one of ``choices``."""
        where = join(path, key)
        if key not in data:
            if default is REQUIRED:
                self.add(where, MISSING, self._text_expected(choices, what))
                return None
            return default
        value = data[key]
        if not isinstance(value, str) or not value.strip():
            self.add(where, value, self._text_expected(choices, what))
            return None
        if UNSHOWABLE.search(value):
            self.add(where, value, self._text_expected(choices, what) + " of printable characters "
                     "(no control characters such as ESC, no lone surrogates)")
            return None
        if choices is not None and value not in choices:
            self.add(where, value, self._text_expected(choices, what))
            return None
        return value

    @staticmethod
    def _text_expected(choices, what):
        if choices is None:
            return what
        return "one of " + ", ".join(repr(c) for c in choices)

    def unique(self, name: str | None, seen: set, where: str, what: str) -> None:
        """Refuse a second use of ``name`` within one list."""
        if name is None:
            return
        if name in seen:
            self.add(where, name, f"a {what} name not used before in this list")
        seen.add(name)

    def position(self, data: dict, key: str, path: str, length: float | None) -> float | None:
        """An axial position in [0, shaft length].

        Positions a rounding error outside the shaft (relative 1e-12, e.g. a
        sum of section lengths) are pulled onto its end, so a bearing at the
        right end never lands off the mesh.
        """
        where = join(path, key)
        if length is None:  # the shaft is broken; its own problems say so
            return self.number(data, key, path, ge=0.0)
        tol = 1e-12 * length
        if key not in data:
            self.add(where, MISSING, f"a position in [0, {length:g}] m (the shaft length)")
            return None
        x = parse_number(data[key])
        if x is None or not (-tol <= x <= length + tol):
            self.add(where, data[key], f"a position in [0, {length:g}] m (the shaft length)")
            return None
        return min(max(x, 0.0), length)
