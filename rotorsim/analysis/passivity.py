"""Whether a rotor without actuators could be unstable at all (cheap, from the rig).

With symmetric positive semi-definite stiffness, damping whose symmetric part is
positive semi-definite and a skew gyroscopic matrix, ``M q'' + (C + W G) q' + K q = 0``
cannot gain energy: ``d/dt (q'M q' + q'K q) / 2 = -q'^T C q' <= 0``.  The shaft
contributes such terms (its stationary damping is ``alpha M + beta K``, both >= 0);
what can break it is a bearing or housing (cross-coupled ``kxy != kyx``, a negative
or indefinite block) and the circulatory term of internal shaft damping.  Tabulated
coefficients are linear between their table points, and a straight line between
symmetric PSD matrices stays symmetric PSD, so the table points inside the speed
range and its ends are the only speeds to check.
"""
from __future__ import annotations

import numpy as np

from ..elements.shaft import ShaftElements
from ..rig.types import BEARING_COEFFICIENTS


def _blocks(plant):
    """The coefficient look-up of every connection element (bearings, housings)."""
    for e in plant.structure.elements:
        if hasattr(e, "coefficient"):
            yield e.coefficient


def _speeds(plant, lo: float, hi: float) -> np.ndarray:
    points = [lo, hi]
    for coefficient in _blocks(plant):
        for key in BEARING_COEFFICIENTS:
            table = coefficient(key).speed_rpm
            if table is not None:
                points.extend(s for s in table if lo < s < hi)
    return np.unique(points)


def _psd(a: np.ndarray) -> bool:
    """Every (2 x 2) matrix of the stack ``a`` (n, 2, 2) has a positive semi-definite symmetric part."""
    sym = 0.5 * (a + np.swapaxes(a, -1, -2))
    scale = np.maximum(np.max(np.abs(sym), axis=(-2, -1)), 1e-300)
    return bool(np.all(np.linalg.eigvalsh(sym) >= -1e-12 * scale[:, None]))


def _stack(coefficient, prefix: str, speeds: np.ndarray) -> np.ndarray:
    """The (n, 2, 2) matrices ``[[pxx, pxy], [pyx, pyy]]`` of a block at every speed."""
    out = np.empty((speeds.size, 2, 2))
    for i, a in enumerate("xy"):
        for j, b in enumerate("xy"):
            out[:, i, j] = coefficient(f"{prefix}{a}{b}").at(speeds)
    return out


def passive_rotor(plant, speeds_rpm) -> bool:
    """True when no speed in the range of ``speeds_rpm`` can make the bare rotor (``plant``'s
    structure, actuators left out) unstable.

    Examples
    --------
    >>> import rotorsim
    >>> passive_rotor(rotorsim.build(rotorsim.load_rig("rigs/friswell_5_9_1.yaml")), [0, 4000])   # doctest: +SKIP
    True
    """
    from ..plant import as_plant

    plant = as_plant(plant)
    if any(isinstance(e, ShaftElements) and np.any(e.mesh.damping_internal > 0.0) for e in plant.structure.elements):
        return False
    if not plant.mats.mass_symmetric():
        return False
    speeds = np.asarray(speeds_rpm, float)
    points = _speeds(plant, float(speeds.min()), float(speeds.max()))
    for coefficient in _blocks(plant):
        k = _stack(coefficient, "k", points)
        cross = np.abs(k[:, 0, 1] - k[:, 1, 0]) > 1e-12 * np.max(np.abs(k), axis=(1, 2))
        if np.any(cross) or not _psd(k) or not _psd(_stack(coefficient, "c", points)) or \
                not _psd(_stack(coefficient, "m", points)):
            return False
    return True
