"""What an element declares: its DOFs and its contributions to the global matrices.

The structure of a rotor is a list of elements.  Each element says which DOFs it
adds (a bearing housing adds two; shaft nodes are the mesh's) and what it adds to
the equation of motion

    M(W) q'' + (C(W) + W G) q' + (K(W) + W Kc) q = f,

``W`` the spin speed (rad/s).  Assembly (:mod:`rotorsim.fe.assembly`) walks the
contributions and knows no element kind by name, so a new kind is one module here
plus its rig validation.

Two forms of contribution:
- :class:`Blocks`: dense element blocks on DOF tuples, constant (the shaft's 8x8).
- :class:`Entries`: single entries ``A[row, col] += sign * coefficient(speed)``, each
  coefficient constant or tabulated over speed (bearings, housings, disks).
``matrix`` is one of ``M``, ``K``, ``C`` (may depend on speed), ``G`` (per unit
spin speed: gyroscopic) or ``Kc`` (per unit spin speed: circulatory); an element
that makes ``M`` depend on speed, or unsymmetric, says so by what it contributes,
and the solvers handle or refuse it (none assumes M constant or symmetric).
"""
from __future__ import annotations

from ..fe.contributions import MATRICES, SPEED_DEPENDENT, Blocks, Entries  # noqa: F401  (the contract)

PAIR = {"xx": (0, 0), "xy": (0, 1), "yx": (1, 0), "yy": (1, 1)}
KIND_MATRIX = {"k": "K", "c": "C", "m": "M"}


def connection_entries(coefficient, keys, a: int, b: int | None) -> list[Entries]:
    """A 2x2 connection between the (x, y) DOFs starting at ``a`` and those at ``b``
    (ground when ``b`` is None): per key ``k|c|m`` + ``xx|xy|yx|yy``, ``+`` on the
    diagonal blocks, ``-`` on the off-diagonal ones (the relative motion ``q_a - q_b``)."""
    by_matrix: dict[str, list] = {}
    for key in keys:
        coef = coefficient(key)
        if coef.is_constant and coef.value == 0.0:
            continue
        i, j = PAIR[key[1:]]
        out = by_matrix.setdefault(KIND_MATRIX[key[0]], [])
        out.append((a + i, a + j, 1.0, coef))
        if b is not None:
            out.append((a + i, b + j, -1.0, coef))
            out.append((b + i, a + j, -1.0, coef))
            out.append((b + i, b + j, 1.0, coef))
    return [Entries(m, *(tuple(col) for col in zip(*items))) for m, items in by_matrix.items()]
