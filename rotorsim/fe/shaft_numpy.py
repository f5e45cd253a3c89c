"""Plain-numpy twins of :mod:`rotorsim.fe.shaft_kernels`, for tests and reference.

Built the other way round: planar matrices as polynomial coefficients in the
shear parameter phi, combined over all elements by broadcasting, then placed in
the 8-DOF pattern with an explicit transformation.
"""
from __future__ import annotations

import numpy as np

from ..model.sections import area_and_inertia

_XP = [0, 3, 4, 7]
_YP = [1, 2, 5, 6]
_T = np.diag([1.0, -1.0, 1.0, -1.0])


def _planar_stiffness(L, EI, phi):
    L = L[:, None, None]
    phi_ = phi[:, None, None]
    base = np.array([[12, 6, -12, 6], [6, 4, -6, 2], [-12, -6, 12, -6], [6, 2, -6, 4]], float)
    shear = np.array([[0, 0, 0, 0], [0, 1, 0, -1], [0, 0, 0, 0], [0, -1, 0, 1]], float)
    scale = np.array([0, 1, 0, 1])  # powers of L for the slope DOFs
    lpow = L ** (scale[:, None] + scale[None, :])
    return (EI[:, None, None] / (L**3 * (1 + phi_))) * (base + phi_ * shear) * lpow


def _poly_matrix(coeffs, phi):
    """sum_k coeffs[k] phi^k, for coeffs (3, 4, 4) and phi (n,)."""
    return sum(c[None] * phi[:, None, None] ** k for k, c in enumerate(coeffs))


def _planar_mass(L, rhoA, rhoI, phi, rotary):
    c0 = np.array([[312, 44, 108, -26], [44, 8, 26, -6], [108, 26, 312, -44], [-26, -6, -44, 8]]) / 840.0
    c1 = np.array([[588, 77, 252, -63], [77, 14, 63, -14], [252, 63, 588, -77], [-63, -14, -77, 14]]) / 840.0
    c2 = np.array([[280, 35, 140, -35], [35, 7, 35, -7], [140, 35, 280, -35], [-35, -7, -35, 7]]) / 840.0
    s = np.array([0, 1, 0, 1])
    lpow = L[:, None, None] ** (s[:, None] + s[None, :])
    d2 = (1 + phi[:, None, None]) ** 2
    mt = rhoA[:, None, None] * L[:, None, None] / d2 * _poly_matrix([c0, c1, c2], phi) * lpow
    r0 = np.array([[36, 3, -36, 3], [3, 4, -3, -1], [-36, -3, 36, -3], [3, -1, -3, 4]]) / 30.0
    r1 = np.array([[0, -15, 0, -15], [-15, 5, 15, -5], [0, 15, 0, 15], [-15, -5, 15, 5]]) / 30.0
    r2 = np.array([[0, 0, 0, 0], [0, 10, 0, 5], [0, 0, 0, 0], [0, 5, 0, 10]]) / 30.0
    mr = rhoI[:, None, None] / (L[:, None, None] * d2) * _poly_matrix([r0, r1, r2], phi) * lpow
    if not rotary:
        mr = np.zeros_like(mr)
    return mt, mr


def shaft_element_matrices_numpy(length, od, id_, E, G, rho, kappa, shear, rotary):
    """Same contract as :func:`rotorsim.fe.shaft_kernels.shaft_element_matrices`."""
    length = np.asarray(length, float)
    A, I = area_and_inertia(od, id_)
    EI = np.asarray(E) * I
    phi = 12 * EI / (np.asarray(kappa) * np.asarray(G) * A * length**2) if shear else np.zeros_like(length)
    kp = _planar_stiffness(length, EI, phi)
    mt, mr = _planar_mass(length, np.asarray(rho) * A, np.asarray(rho) * I, phi, rotary)
    n = length.size
    K = np.zeros((n, 8, 8))
    M = np.zeros((n, 8, 8))
    Gy = np.zeros((n, 8, 8))
    ix = np.ix_(range(n), _XP, _XP)
    iy = np.ix_(range(n), _YP, _YP)
    K[ix] = kp
    K[iy] = _T @ kp @ _T
    M[ix] = mt + mr
    M[iy] = _T @ (mt + mr) @ _T
    Gy[np.ix_(range(n), _XP, _YP)] = 2 * mr @ _T
    Gy[np.ix_(range(n), _YP, _XP)] = -2 * _T @ mr
    return K, M, Gy


def scatter_banded_numpy(ab, bw, element_dofs, matrices):
    """Same contract as :func:`rotorsim.fe.shaft_kernels.scatter_banded`."""
    i = np.repeat(element_dofs[:, :, None], element_dofs.shape[1], axis=2)
    j = np.repeat(element_dofs[:, None, :], element_dofs.shape[1], axis=1)
    np.add.at(ab, (bw + i - j, j), matrices)
