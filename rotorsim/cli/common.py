"""Pieces shared by the subcommands: output options and writing results."""
from __future__ import annotations

import argparse
import json
import os
from pathlib import Path

from ..errors import InputError, Problem
from ..io import csv_bytes, json_bytes, plot_png, write_file_set


def check_out_folder(text) -> None:
    """Refuse an ``--out`` that cannot be a folder of results, before anything is rendered:
    ``""``, an existing file (``/dev/full`` too), a path whose nearest existing parent is
    not a folder we may write in.  (Failures only writing can show, such as ``/proc``,
    are refused when they happen.)"""
    if text is None:
        return
    if not str(text).strip():
        raise refuse("--out", text, "a folder path (it is empty)")
    from ..io import path_length_problem
    too_long = path_length_problem(text)
    if too_long:
        raise refuse("--out", str(text), too_long)
    path = Path(text)
    if path.exists() and not path.is_dir():
        raise refuse("--out", str(text), "a folder (or a path to create one), not an existing file")
    parent = path if path.exists() else next((p for p in path.absolute().parents if p.exists()), None)
    if parent is None or not parent.is_dir() or not os.access(parent, os.W_OK | os.X_OK):
        raise refuse("--out", str(text), f"a folder that can be made and written (at {parent})")


def add_output_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--out", metavar="DIR", default=None,
                        help="folder for the plot (PNG) and data (JSON, CSV); all are written "
                             "before any replaces an old one")
    parser.add_argument("--json", action="store_true", help="print the result as JSON on stdout")


def _grammar_number(text: str) -> float:
    """``text`` read by the one number grammar (rotorsim/number_grammar.py), as the rig file's
    numbers are: ``0x10``, ``1_000``, ``1:00``, ``nan`` and Unicode digits are not numbers."""
    from ..number_grammar import number_problem, read_number
    problem = number_problem(text)
    if problem is not None:
        if read_number(text) is None:
            problem = "a number in ASCII decimal such as 12, -0.5 or 1e6 (0x10, 1_000 and 1:00 are not)"
        else:
            problem = f"a number that is {problem}"
        raise argparse.ArgumentTypeError(f"expected {problem}, found {text!r}")
    return read_number(text)


def whole_number(minimum: int | None):
    """An argparse type: a whole number (>= ``minimum``), by the number grammar (``2e1`` is 20)."""
    bound = "" if minimum is None else f" >= {minimum}"

    def parse(text: str) -> int:
        try:
            value = _grammar_number(text)
        except argparse.ArgumentTypeError:
            value = None
        if value is None or not value.is_integer() or (minimum is not None and value < minimum):
            raise argparse.ArgumentTypeError(f"expected a whole number{bound}, found {text!r}")
        return int(value)
    return parse


positive_int = whole_number(1)
any_int = whole_number(None)

#: ``--points`` everywhere: how many values a range is sampled at, both ends included
POINTS_RULE = "a whole number of points >= 2 (both ends of the range are included)"


def points(text: str) -> int:
    """An argparse type for ``--points``: :data:`POINTS_RULE`, the same message for 0, 1, -3, x."""
    try:
        value = whole_number(2)(text)
    except argparse.ArgumentTypeError:
        raise argparse.ArgumentTypeError(f"expected {POINTS_RULE}, found {text!r}") from None
    return value


def finite_float(text: str) -> float:
    """An argparse type: a finite number by the number grammar."""
    return _grammar_number(text)


def speed_rpm(text: str) -> float:
    """An argparse type for a speed in rpm: finite, magnitude <= ``budget.MAX_SPEED_RPM``."""
    from ..budget import MAX_SPEED_RPM
    value = finite_float(text)
    if abs(value) > MAX_SPEED_RPM:
        raise argparse.ArgumentTypeError(f"expected a speed of magnitude <= {MAX_SPEED_RPM:g} rpm "
                                         f"(faster than any rotating machine), found {text!r}")
    return value


class _BudgetAction(argparse.Action):
    """Sets the process-wide work budget as the option is read, so that the rig's
    ``analysis:`` block, checked while the rig loads, is judged by it too."""

    def __call__(self, parser, namespace, values, option_string=None):
        from .. import budget
        setattr(namespace, self.dest, values)
        if self.dest == "budget_gib":
            budget.configure(gib=values)
        else:
            budget.configure(seconds=values)


def _positive_float(text: str) -> float:
    value = finite_float(text)
    if not value > 0:
        raise argparse.ArgumentTypeError(f"expected a number > 0, found {text!r}")
    return value


def add_budget_options(parser: argparse.ArgumentParser) -> None:
    """``--budget-gib`` and ``--budget-s``: raise (or lower) the work budget.

    Building the parser forgets a budget an earlier ``main()`` in this process set.
    """
    from ..budget import DEFAULT_GIB, DEFAULT_SECONDS, ENV_GIB, ENV_SECONDS, reset
    reset()
    parser.add_argument("--budget-gib", type=_positive_float, action=_BudgetAction, metavar="GIB",
                        help=f"memory the analysis may use (default {DEFAULT_GIB:g}, or {ENV_GIB})")
    parser.add_argument("--budget-s", type=_positive_float, action=_BudgetAction, metavar="S",
                        help=f"estimated seconds of work allowed (default {DEFAULT_SECONDS:g}, "
                             f"or {ENV_SECONDS})")


def _set_item(text: str):
    """An argparse type for ``--set KEY.PATH=VALUE``: (key path, value read as YAML)."""
    from ..rig.loader import parse_yaml
    from ..rig.overrides import PATH_RULE, parse_key_path
    key, eq, value = text.partition("=")
    key = key.strip()
    if not eq or parse_key_path(key) is None:
        raise argparse.ArgumentTypeError(f"expected KEY.PATH=VALUE with {PATH_RULE}, found {text!r}")
    if not value.strip():
        raise argparse.ArgumentTypeError(f"expected a value after '=' (as it would be written in the rig "
                                         f"file), found {text!r}")
    # the value is read as the rig file's YAML is: 2.0e7 a number, [1, 2] a list, on a string
    parsed, problems = parse_yaml(value, "--set")
    if problems:
        raise argparse.ArgumentTypeError(f"expected a YAML value for {key}, found {value!r} "
                                         f"({problems[0].expected})")
    return key, parsed


def add_set_option(parser: argparse.ArgumentParser, implausible: bool = True) -> None:
    """``--set KEY.PATH=VALUE`` (repeatable): change a rig value for this run; see :func:`load_cli_rig`.

    With ``implausible`` (every command that loads its rig through :func:`load_cli_rig`),
    ``--allow-implausible`` too."""
    parser.add_argument("--set", type=_set_item, action="append", default=[], metavar="KEY.PATH=VALUE",
                        dest="set_values",
                        help="set a rig value by its key path before the rig is checked, e.g. "
                             "--set controller.kp=8 --set bearings[1].kxx=2.0e7; repeatable")
    if implausible:
        parser.add_argument("--allow-implausible", action="store_true",
                            help="accept magnitudes outside their quantity's plausible range (a shaft "
                                 "in mm, E in GPa; docs/rig-format.md) with a warning, instead of "
                                 "refusing the rig")


def set_overrides(args) -> dict:
    """The ``--set`` values as an overrides mapping; a key path given twice is refused."""
    out, problems = {}, []
    for key, value in getattr(args, "set_values", None) or []:
        if key in out:
            problems.append(Problem("--set", key, "each key path set once (it is given twice)", "command line"))
        out[key] = value
    if problems:
        raise InputError(problems)
    return out


def load_cli_rig(args, path=None):
    """The command's rig (``args.rig``, or ``path``) with its ``--set`` overrides applied and checked."""
    from ..rig import load_rig
    return load_rig(args.rig if path is None else path, overrides=set_overrides(args),
                    allow_implausible=getattr(args, "allow_implausible", False))


def emit_result(result, args, stem: str) -> int:
    """Write ``stem``.png/.json (and .csv when the result has rows) and print JSON.

    Results provide ``to_dict()`` and ``plot()``; ``csv_table()`` (header, rows)
    is optional.  Every file is rendered in memory first (a plot that fails leaves no
    files), then the set is written whole (:func:`rotorsim.io.write_file_set`).
    """
    check_out_folder(args.out)
    data = result.to_dict()
    if args.out is not None:
        files = {f"{stem}.json": json_bytes(data)}
        if hasattr(result, "csv_table"):
            files[f"{stem}.csv"] = csv_bytes(*result.csv_table())
        files[f"{stem}.png"] = plot_png(result)
        try:
            write_file_set(args.out, stem, files)
        except OSError as err:     # disk full, permissions changed since the start
            raise refuse("--out", args.out, f"a folder the results can be written to "
                         f"({err.strerror or err})") from None
    from .busy import finish
    finish()     # the elapsed-time line goes before the result is printed
    if args.json:
        print_text(json.dumps(data, indent=2))
    elif hasattr(result, "summary"):
        print_text(result.summary())
    return 0


def print_text(text: str) -> None:
    """Print ``text`` on stdout with control characters escaped (a rig name's ANSI
    escapes are not sent to the terminal) and lone surrogates written as escapes."""
    from ..plots.base import showable
    print(showable(text))


def refuse(key_path: str, value, expected: str, source: str = "command line") -> InputError:
    """An :class:`InputError` for one bad command-line value."""
    return InputError([Problem(key_path, value, expected, source)])
