"""Spin-acceleration stiffness K_a of ``M q'' + (C + W G) q' + (K + W' K_a) q = f`` (run-ups).

docs/runup.md derives the forms from the Lagrangian of a spinning disk: the kinetic
energy holds ``Ip W rot_x' rot_y``-type terms, and which rotation the drive prescribes
(a Cardan angle of one sequence or the other, the rate about the bearing axis) decides
in which rows the ``W'`` term lands and with which sign.  On the node DOFs
``(u, v, rot_x, rot_y)``, with ``P_x`` keeping the x-plane rows (u, rot_y) and ``P_y``
the y-plane rows (v, rot_x):

* ``"gyroscopic"``: ``K_a = G`` (the drive holds the spin rate about the bearing axis z;
  the default);
* ``"cardan"``: ``K_a = P_y G`` (the drive holds the last Cardan angle of the sequence
  rot_x, rot_y, spin);
* ``"ross"``: ``K_a = -P_x G_eb``: ROSS 2.3's assembled ``Ksdt`` (its ``DiskElement.Kdt``
  and ``ShaftElement.Kst``, read from ROSS's source; docs/runup.md), in which each shaft
  element carries the Euler-Bernoulli rotary-inertia pattern ``rho I / (15 L) [36, 3L,
  ...]`` whatever the beam theory (``G_eb``: every element's G with the shaft elements'
  shear parameter set to 0 and rotary inertia on).  It equals ``(P_y G_eb)^T``, the
  transpose of the Cardan form, and is offered to compare with ROSS's run-ups;
* ``"off"``: zero.
"""
from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from .banded import band_to_sparse

FORMS = ("gyroscopic", "cardan", "ross", "off")


def plane_rows(structure, plane: str) -> np.ndarray:
    """1.0 on the free DOFs of one bending plane's node rows: ``"x"`` (u, rot_y) or ``"y"`` (v, rot_x)."""
    rows = np.zeros(structure.layout.n_dof)
    offsets = (0, 3) if plane == "x" else (1, 2)
    for d in structure.layout.node_dof:       # node DOFs: u, v, rot_x, rot_y
        for k in offsets:
            rows[int(d) + k] = 1.0
    return rows[structure.free]


def euler_bernoulli_gyroscopic(structure) -> sp.csr_matrix:
    """G on the free DOFs with each shaft element's block in its Euler-Bernoulli form
    (shear parameter 0, rotary inertia on): the pattern ROSS's ``ShaftElement.Kst`` uses."""
    layout = structure.layout
    rows, cols, vals = [], [], []
    for element in structure.elements:
        # a shaft declares its Euler-Bernoulli form; every other element's G is as assembled
        own = getattr(element, "euler_bernoulli_gyroscopic", None)
        for c in (own(layout) if own is not None else element.contributions(layout)):
            if c.matrix != "G":
                continue
            if hasattr(c, "dofs"):           # Blocks
                k = c.dofs.shape[1]
                rows.append(np.repeat(c.dofs, k, axis=1).ravel())
                cols.append(np.tile(c.dofs, (1, k)).ravel())
                vals.append(np.asarray(c.values).ravel())
            else:                            # Entries (constant per unit spin speed)
                rows.append(np.asarray(c.rows))
                cols.append(np.asarray(c.cols))
                vals.append(np.array([s * float(q.value) for s, q in zip(c.signs, c.coefficients)]))
    n = layout.n_dof
    if not rows:
        return sp.csr_matrix((structure.mats.n, structure.mats.n))
    full = sp.coo_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(n, n)).tocsr()
    return full[structure.free][:, structure.free].tocsr()


def spin_acceleration_stiffness(structure, kind: str = "gyroscopic") -> sp.csr_matrix:
    """K_a on the free DOFs (sparse) for one of :data:`FORMS` (module docstring)."""
    mats = structure.mats
    G = band_to_sparse(mats.G, mats.bw).tocsr()
    if kind == "gyroscopic":
        return G
    if kind == "cardan":
        return (sp.diags(plane_rows(structure, "y")) @ G).tocsr()
    if kind == "ross":
        return (-(sp.diags(plane_rows(structure, "x")) @ euler_bernoulli_gyroscopic(structure))).tocsr()
    if kind == "off":
        return sp.csr_matrix(G.shape)
    raise ValueError(kind)
