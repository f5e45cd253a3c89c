"""The two forms of contribution an element declares to the global matrices.

- :class:`Blocks`: dense element blocks on DOF tuples, constant (the shaft's 8x8).
- :class:`Entries`: single entries ``A[row, col] += sign * coefficient(speed)``, each
  coefficient constant or tabulated over speed (bearings, housings, disks).

They belong to assembly (:mod:`rotorsim.fe.assembly` walks them); the elements
(:mod:`rotorsim.elements`) make them, so the elements depend on fe and not the reverse.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..bearings.table import Coefficient

MATRICES = ("M", "K", "C", "G", "Kc")
SPEED_DEPENDENT = ("M", "K", "C")    # G and Kc are already per unit spin speed


@dataclass(frozen=True)
class Blocks:
    """``A[dofs[e][i], dofs[e][j]] += values[e, i, j]`` for every block ``e``."""

    matrix: str
    dofs: np.ndarray        # (n_blocks, k) int64
    values: np.ndarray      # (n_blocks, k, k)


@dataclass(frozen=True)
class Entries:
    """``A[rows[e], cols[e]] += signs[e] * coefficients[e].at(speed)``."""

    matrix: str
    rows: tuple
    cols: tuple
    signs: tuple
    coefficients: tuple     # Coefficient per entry

    @staticmethod
    def constant(matrix: str, rows, cols, values) -> "Entries":
        values = [float(v) for v in values]
        return Entries(matrix, tuple(int(r) for r in rows), tuple(int(c) for c in cols),
                       (1.0,) * len(values), tuple(Coefficient(v) for v in values))
