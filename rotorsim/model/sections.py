"""Cross-section properties of hollow circular shaft sections."""
from __future__ import annotations

import numpy as np


def area_and_inertia(od, id_):
    """Area and diametral second moment of area of a hollow circular section."""
    od = np.asarray(od, dtype=float)
    id_ = np.asarray(id_, dtype=float)
    area = np.pi * (od**2 - id_**2) / 4.0
    inertia = np.pi * (od**4 - id_**4) / 64.0
    return area, inertia


def cowper_shear_coefficient(od, id_, nu):
    """Cowper's (1966) shear coefficient for a hollow circular section.

    kappa = 6 (1 + nu)(1 + m^2)^2 / ((7 + 6 nu)(1 + m^2)^2 + (20 + 12 nu) m^2),
    m = id / od.  For a solid section this is 6 (1 + nu) / (7 + 6 nu).

    Examples
    --------
    >>> round(float(cowper_shear_coefficient(0.05, 0.0, 0.3)), 6)
    0.886364
    """
    m2 = (np.asarray(id_, dtype=float) / np.asarray(od, dtype=float)) ** 2
    nu = np.asarray(nu, dtype=float)
    a = (1.0 + m2) ** 2
    return 6.0 * (1.0 + nu) * a / ((7.0 + 6.0 * nu) * a + (20.0 + 12.0 * nu) * m2)


def shear_parameter(E, G, kappa, od, id_, length, shear: bool):
    """Timoshenko's phi = 12 E I / (kappa G A L^2); zero without shear."""
    area, inertia = area_and_inertia(od, id_)
    if not shear:
        return np.zeros_like(np.asarray(length, float))
    return 12.0 * E * inertia / (kappa * G * area * np.asarray(length) ** 2)
