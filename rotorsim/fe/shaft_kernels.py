"""Numba kernels: shaft element matrices for all elements at once, and scatter.

DOFs per node are (x, y, rot_x, rot_y).  In the x-z plane the slope is
dx/dz = +rot_y; in the y-z plane dy/dz = -rot_x (right-handed rotations).  Each
plane is a planar Timoshenko beam with DOFs (w1, slope1, w2, slope2); the y-plane
maps onto the node DOFs through T = diag(1, -1, 1, -1).  The gyroscopic matrix
couples the planes through the rotary-inertia shape integrals:
G = [[0, 2 Mr T], [-2 T Mr, 0]] in (x-plane; y-plane) ordering, for spin +z.

The plain-numpy twin in :mod:`rotorsim.fe.shaft_numpy` computes the same numbers
in a different way; the tests compare the two.
"""
from __future__ import annotations

import numpy as np
from numba import njit

# node-DOF positions of the planar (w1, s1, w2, s2) DOFs in the 8-DOF element
X_PLANE = np.array([0, 3, 4, 7], dtype=np.int64)
Y_PLANE = np.array([1, 2, 5, 6], dtype=np.int64)
Y_SIGN = np.array([1.0, -1.0, 1.0, -1.0])


@njit(cache=True)
def _planar(L, EI, rhoA, rhoI, phi, rotary, Kp, Mp, Mr):
    d = 1.0 + phi
    k = EI / (L**3 * d)
    L2 = L * L
    Kp[0, 0] = 12.0 * k
    Kp[0, 1] = 6.0 * L * k
    Kp[0, 2] = -12.0 * k
    Kp[0, 3] = 6.0 * L * k
    Kp[1, 1] = (4.0 + phi) * L2 * k
    Kp[1, 2] = -6.0 * L * k
    Kp[1, 3] = (2.0 - phi) * L2 * k
    Kp[2, 2] = 12.0 * k
    Kp[2, 3] = -6.0 * L * k
    Kp[3, 3] = (4.0 + phi) * L2 * k
    p2 = phi * phi
    mt = rhoA * L / (d * d)
    m1 = (13.0 / 35.0 + 7.0 * phi / 10.0 + p2 / 3.0) * mt
    m2 = (11.0 / 210.0 + 11.0 * phi / 120.0 + p2 / 24.0) * L * mt
    m3 = (9.0 / 70.0 + 3.0 * phi / 10.0 + p2 / 6.0) * mt
    m4 = (13.0 / 420.0 + 3.0 * phi / 40.0 + p2 / 24.0) * L * mt
    m5 = (1.0 / 105.0 + phi / 60.0 + p2 / 120.0) * L2 * mt
    m6 = (1.0 / 140.0 + phi / 60.0 + p2 / 120.0) * L2 * mt
    Mp[0, 0] = m1
    Mp[0, 1] = m2
    Mp[0, 2] = m3
    Mp[0, 3] = -m4
    Mp[1, 1] = m5
    Mp[1, 2] = m4
    Mp[1, 3] = -m6
    Mp[2, 2] = m1
    Mp[2, 3] = -m2
    Mp[3, 3] = m5
    if rotary:
        mr = rhoI / (L * d * d)
        r1 = 1.2 * mr
        r2 = (0.1 - 0.5 * phi) * L * mr
        r3 = (2.0 / 15.0 + phi / 6.0 + p2 / 3.0) * L2 * mr
        r4 = (-1.0 / 30.0 - phi / 6.0 + p2 / 6.0) * L2 * mr
    else:
        r1 = 0.0
        r2 = 0.0
        r3 = 0.0
        r4 = 0.0
    Mr[0, 0] = r1
    Mr[0, 1] = r2
    Mr[0, 2] = -r1
    Mr[0, 3] = r2
    Mr[1, 1] = r3
    Mr[1, 2] = -r2
    Mr[1, 3] = r4
    Mr[2, 2] = r1
    Mr[2, 3] = -r2
    Mr[3, 3] = r3
    for i in range(4):
        for j in range(i):
            Kp[i, j] = Kp[j, i]
            Mp[i, j] = Mp[j, i]
            Mr[i, j] = Mr[j, i]


@njit(cache=True)
def shaft_element_matrices(length, od, id_, E, G, rho, kappa, shear, rotary):
    """Stiffness, mass and gyroscopic matrices, each (n_elements, 8, 8).

    ``shear`` and ``rotary`` switch shear deformation and rotary inertia (with the
    shaft's own gyroscopic effect) on or off for every element.
    """
    n = length.shape[0]
    K = np.zeros((n, 8, 8))
    M = np.zeros((n, 8, 8))
    Gy = np.zeros((n, 8, 8))
    Kp = np.zeros((4, 4))
    Mp = np.zeros((4, 4))
    Mr = np.zeros((4, 4))
    for e in range(n):
        L = length[e]
        A = np.pi * (od[e] ** 2 - id_[e] ** 2) / 4.0
        I = np.pi * (od[e] ** 4 - id_[e] ** 4) / 64.0
        EI = E[e] * I
        phi = 12.0 * EI / (kappa[e] * G[e] * A * L * L) if shear else 0.0
        _planar(L, EI, rho[e] * A, rho[e] * I, phi, rotary, Kp, Mp, Mr)
        for a in range(4):
            xa = X_PLANE[a]
            ya = Y_PLANE[a]
            for b in range(4):
                xb = X_PLANE[b]
                yb = Y_PLANE[b]
                s = Y_SIGN[a] * Y_SIGN[b]
                K[e, xa, xb] = Kp[a, b]
                K[e, ya, yb] = s * Kp[a, b]
                M[e, xa, xb] = Mp[a, b] + Mr[a, b]
                M[e, ya, yb] = s * (Mp[a, b] + Mr[a, b])
                # G = [[0, 2 Mr T], [-2 T Mr, 0]]
                Gy[e, xa, yb] = 2.0 * Mr[a, b] * Y_SIGN[b]
                Gy[e, ya, xb] = -2.0 * Y_SIGN[a] * Mr[a, b]
    return K, M, Gy


@njit(cache=True)
def scatter_banded(ab, bw, element_dofs, matrices):
    """Add element matrices into LAPACK general-band storage ``ab`` (kl = ku = bw).

    ``ab[bw + i - j, j]`` holds global entry (i, j).
    """
    n_el, n_loc = element_dofs.shape
    for e in range(n_el):
        for a in range(n_loc):
            i = element_dofs[e, a]
            for b in range(n_loc):
                j = element_dofs[e, b]
                ab[bw + i - j, j] += matrices[e, a, b]
