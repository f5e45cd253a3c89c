"""Models that double precision cannot carry: refused before anything is solved.

Every analysis works with the mass, stiffness and gyroscopic matrices together
(``M^-1 K``, ``K + s D + s^2 M``).  When one DOF's mass is a vanishing or an
enormous fraction of the others', the lowest modes are lost in round-off: a
housing of 1e-20 kg on the housing example gave damping ratios of -0.09 (the
limit of a massless housing is +0.0037), 1e-50 kg a first mode of 0.24 Hz, 1e-300
kg no modes at all.  These rules, checked once when the structure is assembled,
refuse such models naming the element that owns the DOF (docs/limits.md):

* ``MASS_SPREAD``: the translational masses on the diagonal of ``M`` (shaft nodes
  with their disks, housings) lie within a factor 1e12 of each other.  Measured
  on the housing example: a housing of 1e-10 kg (1e-11 of the disk) still gives
  every mode to 5 digits, 1e-12 kg the damping ratios 10 % wrong.
* ``INERTIA_SPREAD``: the rotational inertias within 1e16 (short Euler-Bernoulli
  elements carry rotary inertia ~ L^3, so this is looser; the eigen residual
  check of :mod:`rotorsim.analysis.eigen` catches what passes and still fails).
* ``GYRO_RATIO``: on every rotational DOF the gyroscopic coupling ``|G_ij|`` is at
  most 1e3 times the inertia ``M_ii``.  A rigid body has ``Ip <= 2 Id`` (its
  polar moment is at most the sum of the two diametral ones); rotation-rotation
  entries only, where the shaft's consistent matrices give at most 2.0 (shipped rigs).
* A positive definite mass: the symmetric part of ``M`` (its kinetic energy
  ``v' M v / 2``) is positive definite at every speed of the bearing mass tables (a
  table is linear between its speeds and constant beyond, and positive definite
  matrices are a convex set, so its speeds suffice).  A negative bearing mass
  coefficient larger than the mass it sits on gave a negative kinetic energy, modes
  of no meaning and a LinAlgError in the reduced models (issue 22).  An unsymmetric
  ``mxy != myx`` is accepted (solved by LU) as long as the symmetric part is.
* ``ECCENTRICITY``: an imbalance ``amount`` is at most the rotor's mass times its
  length (an eccentricity beyond the rotor itself is no imbalance); 1e308 kg m
  times the square of a speed overflowed to NaN responses.
"""
from __future__ import annotations

import numpy as np

from ..errors import InputError, Problem

__all__ = ["MASS_SPREAD", "INERTIA_SPREAD", "GYRO_RATIO", "refuse_ill_conditioned", "refuse_imbalance",
           "refuse_indefinite_mass"]

MASS_SPREAD = 1e12
INERTIA_SPREAD = 1e16
GYRO_RATIO = 1e3

# which rig key of an element carries the DOF's mass (translational), inertia
# (rotational) and gyroscopic coupling; an element not listed is named by its key path
_KEY = {"Disk": {"trans": "mass", "rot": "Id", "gyro": "Ip"},
        "Housing": {"trans": "mass"}}


def _kinds(layout, free) -> tuple[np.ndarray, np.ndarray]:
    """Free indices of the translational DOFs (nodes and housings) and of the rotations."""
    n = layout.n_dof
    rot = np.zeros(n, bool)
    for d in layout.node_dof:
        rot[int(d) + 2] = rot[int(d) + 3] = True
    rot = rot[free]
    return np.flatnonzero(~rot), np.flatnonzero(rot)


def _owner(layout, elements, free, dof: int, matrix: str):
    """The element contributing the largest diagonal (or, for G, row) entry at free DOF ``dof``."""
    from ..fe.assembly import assemble
    from ..fe.banded import band_to_sparse

    best, size = None, -1.0
    for e in elements:
        if not hasattr(e, "contributions"):
            continue
        mats = assemble(layout, [e])
        A = band_to_sparse(getattr(mats, matrix), mats.bw)[free][:, free]
        v = abs(A[dof, dof]) if matrix == "M" else float(np.max(np.abs(A[dof].toarray()), initial=0.0))
        if v > size:
            best, size = e, v
    return best


def _problem(element, kind: str, found: float, expected: str, source: str) -> Problem:
    key = _KEY.get(type(element).__name__, {}).get(kind)
    path = getattr(element, "key_path", "") or type(element).__name__
    value = getattr(element, key) if key else found
    return Problem(f"{path}.{key}" if key else path, value, expected, source)


def _spread(values, limit):
    """(index of the outlier, ratio) when max/min of ``values`` > ``limit``, else None.

    The outlier is the extreme further (in decades) from the median: one light housing
    among kilogram nodes is the lightest; one enormous disk is the heaviest."""
    lo, hi = int(np.argmin(values)), int(np.argmax(values))
    if values[lo] > 0 and values[hi] <= limit * values[lo]:
        return None
    med = np.median(values)
    with np.errstate(divide="ignore"):
        far_lo = np.log10(med) - np.log10(values[lo]) if values[lo] > 0 else np.inf
    return (lo if far_lo >= np.log10(values[hi]) - np.log10(med) else hi), values[hi] / max(values[lo], 1e-308)


def refuse_ill_conditioned(layout, elements, mats, free, source: str) -> None:
    """Raise :class:`InputError` when the assembled ``mats`` break a rule of this module."""
    trans, rot = _kinds(layout, free)
    diag = np.abs(mats.M[mats.bw])
    for idx, kind, limit, what in ((trans, "trans", MASS_SPREAD, "masses"),
                                   (rot, "rot", INERTIA_SPREAD, "rotational inertias")):
        if idx.size < 2:
            continue
        hit = _spread(diag[idx], limit)
        if hit is not None:
            dof = int(idx[hit[0]])
            owner = _owner(layout, elements, free, dof, "M")
            raise InputError([_problem(owner, kind, diag[dof], (
                f"{what} within a factor {limit:.0e} of the model's others (here {hit[1]:.3g}: "
                "the lowest modes would be lost in round-off of double precision)"), source)])
    if rot.size:
        G = np.abs(mats.G)
        # rotation-rotation entries only: those are Ip against Id (a disk's exactly); the
        # shaft's rotation-translation couplings carry a 1/length and other units
        mask = np.zeros(mats.n, bool)
        mask[rot] = True
        row = _row_max(G, mats.bw, mask)
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            ratio = row[rot] / diag[rot]
        bad = np.flatnonzero(~(ratio <= GYRO_RATIO) & (row[rot] > 0))
        if bad.size:
            dof = int(rot[bad[np.argmax(np.nan_to_num(ratio[bad], nan=np.inf))]])
            owner = _owner(layout, elements, free, dof, "G")
            with np.errstate(over="ignore"):
                here = row[dof] / diag[dof]
            raise InputError([_problem(owner, "gyro", row[dof], (
                f"a polar inertia at most {GYRO_RATIO:.0e} times the diametral inertia on its node "
                f"(here {here:.3g}; a rigid body has Ip <= 2 Id)"), source)])


def _row_max(ab: np.ndarray, bw: int, cols: np.ndarray | None = None) -> np.ndarray:
    """Largest |entry| of each row of a band-stored matrix (``ab[bw + i - j, j] = A[i, j]``),
    over the columns where ``cols`` (a boolean mask) is True."""
    n = ab.shape[1]
    out = np.zeros(n)
    j = np.arange(n)
    use = np.ones(n, bool) if cols is None else cols
    for k in range(2 * bw + 1):     # band row k holds A[j + k - bw, j]
        i = j + k - bw
        ok = (i >= 0) & (i < n) & use
        np.maximum.at(out, i[ok], np.abs(ab[k, ok]))
    return out


def refuse_imbalance(mats, layout, free, imbalances, source: str) -> None:
    """Refuse imbalance amounts above the rotor's mass times its length (``imbalances``:
    the rig's entries, with ``amount``)."""
    if not imbalances:
        return
    x = np.zeros(layout.n_dof)
    x[layout.node_dof] = 1.0
    x = x[free]
    from ..fe.banded import band_to_sparse
    mass = float(x @ (band_to_sparse(mats.M, mats.bw) @ x))   # rigid translation: the total mass
    span = float(layout.mesh.node_x[-1] - layout.mesh.node_x[0])
    limit = mass * span
    problems = [Problem(f"imbalance[{i}].amount", u.amount,
                        f"an imbalance of at most the rotor's mass times its length ({limit:.4g} kg m: "
                        "mass x eccentricity, and no eccentricity exceeds the rotor)", source)
                for i, u in enumerate(imbalances) if not abs(u.amount) <= limit]
    if problems:
        raise InputError(problems)


def _symmetric_upper_band(ab: np.ndarray, bw: int) -> np.ndarray:
    """The upper band form (LAPACK's, ``cholesky_banded``) of the symmetric part of a band matrix."""
    n = ab.shape[1]
    up = np.zeros((bw + 1, n))
    for u in range(min(bw, n - 1) + 1):          # s[j-u, j] = (a[j-u, j] + a[j, j-u]) / 2
        up[bw - u, u:] = 0.5 * (ab[bw - u, u:] + ab[bw + u, :n - u])
    return up


def refuse_indefinite_mass(layout, elements, mats, free, source: str) -> None:
    """Raise :class:`InputError` when the symmetric part of ``M`` is not positive definite at
    some speed of the bearing mass tables (module docstring), naming the bearing or housing
    mass coefficient that makes it so."""
    from scipy.linalg import LinAlgError, cholesky_banded
    speeds = [0.0]
    if mats.mass_varies:
        speeds = sorted({0.0, *(float(s) for c in mats.m_speed.coefficients if c.speed_rpm is not None
                                for s in c.speed_rpm)})
    for rpm in speeds:
        M = mats.mass_at(rpm)
        try:
            cholesky_banded(_symmetric_upper_band(M, mats.bw), lower=False, check_finite=False)
            continue
        except LinAlgError:
            pass
        path, found = _indefinite_owner(elements, rpm)
        if path is None:     # not reached by the shipped elements (shaft and disk masses are definite)
            path, found = "(model)", f"a mass matrix of least diagonal {M[mats.bw].min():.4g} kg"
        if mats.mass_varies:
            found = f"{found} at {rpm:g} rpm"
        raise InputError([Problem(path, found,
                                  "mass coefficients that keep the rotor's mass matrix positive definite "
                                  "(a kinetic energy v'Mv/2 > 0 for every motion: a negative bearing mass "
                                  "no larger than the mass it sits on, cross terms below the direct ones; "
                                  "a tabulated one at every speed of its table)", source)])


def _indefinite_owner(elements, rpm: float):
    """(key path, value) of the bearing or housing mass coefficient whose own symmetric 2 x 2
    mass is the most indefinite (shaft and disk masses are positive definite, so a sum that
    is not has such a term), or (None, None)."""
    worst, out = 0.0, (None, None)
    for e in elements:
        if not callable(getattr(e, "coefficient", None)):
            continue
        m = {k: float(e.coefficient(k).at(rpm)) for k in ("mxx", "myy", "mxy", "myx")}
        cross = 0.5 * (m["mxy"] + m["myx"])
        low = float(np.linalg.eigvalsh([[m["mxx"], cross], [cross, m["myy"]]])[0])
        if low < worst:
            key = (min(("mxx", "myy"), key=m.get) if min(m["mxx"], m["myy"]) < 0
                   else max(("mxy", "myx"), key=lambda k: abs(m[k])))    # the cross terms make it indefinite
            worst, out = low, (f"{e.key_path}.{key}", m[key])
    return out
