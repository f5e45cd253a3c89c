"""Contiguous runs of a grid where a condition holds (unstable speed ranges, active bands)."""
from __future__ import annotations

import numpy as np


def runs_where(grid, flags) -> list[tuple[float, float]]:
    """``[(first, last), ...]`` grid values of each run of consecutive True flags.

    Examples
    --------
    >>> runs_where([0, 1, 2, 3, 4, 5], [False, True, True, False, True, True])
    [(1.0, 2.0), (4.0, 5.0)]
    """
    grid = np.asarray(grid, dtype=float)
    f = np.asarray(flags, dtype=bool)
    edges = np.diff(np.concatenate([[0], f.astype(np.int8), [0]]))
    starts, stops = np.flatnonzero(edges == 1), np.flatnonzero(edges == -1) - 1
    return [(float(grid[a]), float(grid[b])) for a, b in zip(starts, stops)]
