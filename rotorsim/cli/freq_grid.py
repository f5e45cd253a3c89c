"""Frequency grids from the command line: ``--from-hz --to-hz --points [--spacing]``."""
from __future__ import annotations

import argparse

import numpy as np

from ..errors import InputError, Problem
from .common import finite_float, points


def add_frequency_options(parser: argparse.ArgumentParser, from_hz: float, to_hz: float, n: int,
                          what: str = "frequencies") -> None:
    parser.add_argument("--from-hz", type=finite_float, default=from_hz, help=f"lowest of the {what}, Hz")
    parser.add_argument("--to-hz", type=finite_float, default=to_hz, help=f"highest of the {what}, Hz")
    parser.add_argument("--points", type=points, default=n, metavar="N",
                        help=f"number of {what}, both ends included, >= 2")
    parser.add_argument("--spacing", choices=("log", "linear"), default="log",
                        help="log: equal ratios (a Bode plot's axis; --from-hz > 0); linear: equal steps")


def frequency_grid(args, check=None) -> np.ndarray:
    """The grid, refused with every problem named; ``check(n, key_path, source)`` (the work
    budget) runs before the grid is made."""
    problems = []
    low = 0.0 if args.spacing == "linear" else np.nextafter(0.0, 1.0)
    if args.from_hz < low:
        problems.append(Problem("--from-hz", args.from_hz, "a frequency > 0 Hz for --spacing log (or "
                                "--spacing linear, which starts at 0)" if args.spacing == "log"
                                else "a frequency >= 0 Hz", "command line"))
    from ..budget import MAX_FREQUENCY_HZ
    for flag, value in (("--from-hz", args.from_hz), ("--to-hz", args.to_hz)):
        if abs(value) > MAX_FREQUENCY_HZ:
            problems.append(Problem(flag, value, f"a frequency of at most {MAX_FREQUENCY_HZ:g} Hz (beyond any "
                                    "sensor's or actuator's bandwidth)", "command line"))
    if problems:
        raise InputError(problems)
    if not args.to_hz > args.from_hz:
        problems.append(Problem("--to-hz", args.to_hz, f"a frequency above --from-hz ({args.from_hz:g})",
                                "command line"))
    if problems:
        raise InputError(problems)
    if check is not None:
        check(args.points, "--points", "command line")
    if args.spacing == "log":
        return np.geomspace(args.from_hz, args.to_hz, args.points)
    return np.linspace(args.from_hz, args.to_hz, args.points)
