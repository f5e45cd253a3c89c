"""Speed ranges from the command line, falling back on the rig's ``analysis:`` block."""
from __future__ import annotations

import argparse

import numpy as np

from ..errors import InputError, Problem
from .common import finite_float, positive_int


def add_range_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--from-rpm", type=finite_float, default=None, help="first speed (rpm)")
    parser.add_argument("--to-rpm", type=finite_float, default=None, help="last speed (rpm)")
    parser.add_argument("--points", type=positive_int, default=None, help="number of speeds")


def speed_range(args, rig, block: str, fallback_blocks=()) -> np.ndarray:
    """Speeds from --from-rpm/--to-rpm/--points, else the rig's ``analysis.<block>``."""
    defaults = {}
    for name in (block, *fallback_blocks):
        if name in rig.analysis:
            defaults = rig.analysis[name]
            break
    start = args.from_rpm if args.from_rpm is not None else defaults.get("start_rpm")
    stop = args.to_rpm if args.to_rpm is not None else defaults.get("stop_rpm")
    points = args.points if args.points is not None else defaults.get("points", 201)
    problems = []
    if start is None:
        problems.append(Problem("--from-rpm", None, f"a start speed (or analysis.{block}.start_rpm in the rig)",
                                "command line"))
    if stop is None:
        problems.append(Problem("--to-rpm", None, f"a stop speed (or analysis.{block}.stop_rpm in the rig)",
                                "command line"))
    if start is not None and start < 0:
        problems.append(Problem("--from-rpm", start, "a speed >= 0", "command line"))
    if start is not None and stop is not None and stop <= start:
        problems.append(Problem("--to-rpm", stop, f"a speed above --from-rpm ({start:g})", "command line"))
    if points is not None and int(points) < 2:
        problems.append(Problem("--points", points, "at least 2 speeds", "command line"))
    if problems:
        raise InputError(problems)
    return np.linspace(float(start), float(stop), int(points))
