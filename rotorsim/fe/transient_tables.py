"""Run-up kernel with speed-tabulated bearing coefficients taken implicitly at each step.

:func:`rotorsim.fe.transient_kernels.trapezoid_block` freezes ``A_f = A(Omega_f)`` per speed
band and carries ``(Omega - Omega_f) A_d`` explicitly.  That explicit term is stable only
while it stays small against the trapezoid's own damping of each pole: a film pole ``lambda``
with ``h |lambda| >> 1`` (a stiff, heavily damped oil film on the light shaft DOFs) is
mapped to ``-1 + 4 / (h |lambda|)``, and an explicit change ``eps`` of it (its relative change
over the band) moves that to ``-1 + 4 / (h |lambda|) - 4 eps``: outside the unit circle once
``|eps| > 1 / (h |lambda|)``.  On rigs/jeffcott_plain_journal.yaml at 500-700 rpm
``|lambda| = 5.9e6 1/s``, ``h = 1.2e-4 s``: the bound is 0.15 % while the films' damping
changes ~7 % over a band, and the recurrence grows by 1.2-1.3 a step although every frozen
model is stable.

The bearing coefficients enter the reduced first-order matrix as a low-rank term
``A_b(Omega) = P S(Omega) Q``: ``Q`` (q = 2 n_b rows) reads the positions and velocities of
the ``n_b`` DOFs the speed-dependent entries touch, ``S`` (n_b x q) holds the coefficients
``[K_BB, C_BB]`` interpolated at the instantaneous speed, and ``P`` (N x n_b) puts
``-M^-1 T_B^T`` into the velocity rows.  Here that term is implicit in the trapezoid, at
the step's two end speeds:

    L x+ = (I + h/2 A_f) x + h/2 e + h/2 P (D_k Q x + D_k+1 Q x+),   D = S(Omega) - S(Omega_f),

solved by a Woodbury step of size q: with ``R = Gam P`` and ``z`` the step of the dense
kernel plus ``R D_k y_k``,

    (I_q - Q R D_k+1) y+ = Q z,   x+ = z + R D_k+1 y+,   y = Q x.

It is the trapezoidal rule for the coefficients (A-stable, second order) whatever their
slope; the remaining explicit term ``A_d`` is the gyroscopic and circulatory part alone,
which is linear in speed and not stiff.  Arguments otherwise as ``trapezoid_block``; with
a plain twin :func:`trapezoid_tables_numpy`.
"""
from __future__ import annotations

import numpy as np
from numba import njit

from .transient_kernels import _alpha_varies, _end_step, _limit_gap, _start_point, applied_numpy


@njit(cache=True)
def _small_solve(A, b):
    """``b <- A^-1 b`` in place (``A`` overwritten): Gaussian elimination with partial
    pivoting, for the n_b x n_b system of a step (a LAPACK call costs more at this size)."""
    n = b.shape[0]
    for c in range(n):
        p = c
        for i in range(c + 1, n):
            if abs(A[i, c]) > abs(A[p, c]):
                p = i
        if p != c:
            for j in range(n):
                A[c, j], A[p, j] = A[p, j], A[c, j]
            b[c], b[p] = b[p], b[c]
        for i in range(c + 1, n):
            m = A[i, c] / A[c, c]
            for j in range(c, n):
                A[i, j] -= m * A[c, j]
            b[i] -= m * b[c]
    for i in range(n - 1, -1, -1):
        acc = b[i]
        for j in range(i + 1, n):
            acc -= A[i, j] * b[j]
        b[i] = acc / A[i, i]


@njit(cache=True)
def trapezoid_tables(x, x_prev, Phi, GB, GE, omega, omega_f, GA, alpha, alpha_f, u, C_out, y, U, GBc,
                     limit, slew, v, v_out, R, Q, QR, D):
    """``trapezoid_block`` (its arguments first) plus the implicit coefficient term:
    ``R = Gam P`` (N, n_b), ``Q`` (q, N), ``QR = Q R`` (q, n_b), ``D`` (n+1, n_b, q) the
    coefficients' difference from the band's at each time point."""
    n_steps = omega.shape[0] - 1
    N = x.shape[0]
    m = GB.shape[1]
    na = U.shape[0]
    nb = R.shape[1]
    nq = Q.shape[0]
    x = x.copy()
    x_prev = x_prev.copy()
    x_new = np.empty(N)
    du0 = np.zeros(na)
    du1 = np.zeros(na)
    v_pred = np.zeros(na)
    xe = np.empty(N)
    Mf = np.empty((nb, nb))
    qz = np.empty(nq)
    f0 = np.empty(nb)
    f1 = np.empty(nb)
    varying = _alpha_varies(alpha, alpha_f)     # alpha constant over the block: its term is zero
    _start_point(U, x, v, du0, v_out, C_out, y)
    nbk = 3 if varying else 2
    S = np.empty((nbk * N, N))
    S[:N] = Phi
    S[N:2 * N] = GE
    if varying:
        S[2 * N:] = GA
    prev = np.dot(S[N:], x_prev)
    yq = np.dot(Q, x)                      # Q x_k: the film DOFs' positions and velocities
    for k in range(n_steps):
        d0 = omega[k] - omega_f
        d1 = omega[k + 1] - omega_f
        for i in range(N):
            xe[i] = 2.0 * x[i] - x_prev[i]
        _limit_gap(U, xe, limit, slew, v, v_pred, du1)
        r = np.dot(S, x)
        a0 = alpha[k] - alpha_f
        a1 = alpha[k + 1] - alpha_f
        for a in range(nb):                # the coefficients' change acting at the step's start
            acc = 0.0
            for i in range(nq):
                acc += D[k, a, i] * yq[i]
            f0[a] = acc
        for i in range(N):
            g = r[N + i]
            acc = r[i] + d0 * g + d1 * (2.0 * g - prev[i])
            if varying:
                ga = r[2 * N + i]
                acc += a0 * ga + a1 * (2.0 * ga - prev[N + i])
            for j in range(m):
                acc += GB[i, j] * (u[k, j] + u[k + 1, j])
            for j in range(na):
                acc += GBc[i, j] * (du0[j] + du1[j])
            for j in range(nb):
                acc += R[i, j] * f0[j]
            x_new[i] = acc
        # and at its end, implicitly: f = D_k+1 y+ from (I - D_k+1 Q R) f = D_k+1 Q z, n_b x n_b
        for i in range(nq):
            acc = 0.0
            for j in range(N):
                acc += Q[i, j] * x_new[j]
            qz[i] = acc
        for a in range(nb):
            acc = 0.0
            for i in range(nq):
                acc += D[k + 1, a, i] * qz[i]
            f1[a] = acc
            for b in range(nb):
                acc = 0.0
                for i in range(nq):
                    acc += D[k + 1, a, i] * QR[i, b]
                Mf[a, b] = -acc
            Mf[a, a] += 1.0
        _small_solve(Mf, f1)
        for i in range(nq):
            acc = qz[i]
            for b in range(nb):
                acc += QR[i, b] * f1[b]
            yq[i] = acc
        for i in range(N):
            acc = x_new[i]
            for j in range(nb):
                acc += R[i, j] * f1[j]
            x_new[i] = acc
        prev = r[N:]
        for i in range(N):
            x_prev[i] = x[i]
            x[i] = x_new[i]
        _end_step(k + 1, U, x, limit, slew, v, v_pred, du0, v_out, C_out, y)
    return x, x_prev


def trapezoid_tables_numpy(x, x_prev, Phi, GB, GE, omega, omega_f, GA, alpha, alpha_f, u, C_out, y, U, GBc,
                           limit, slew, v, v_out, R, Q, QR, D):
    """Plain twin of :func:`trapezoid_tables`."""
    def applied(xs, v_prev):
        return applied_numpy(U, xs, v_prev, limit, slew)

    du0 = v - U @ x
    v_out[0] = v
    y[0] = C_out @ x
    for k in range(omega.size - 1):
        xe = 2 * x - x_prev
        zs = (omega[k] - omega_f) * x + (omega[k + 1] - omega_f) * xe
        za = (alpha[k] - alpha_f) * x + (alpha[k + 1] - alpha_f) * xe
        du1 = applied(xe, v)[1]
        z = Phi @ x + GE @ zs + GA @ za + GB @ (u[k] + u[k + 1]) + GBc @ (du0 + du1) + R @ (D[k] @ (Q @ x))
        yq = np.linalg.solve(np.eye(Q.shape[0]) - QR @ D[k + 1], Q @ z)
        x, x_prev = z + R @ (D[k + 1] @ yq), x
        v[:], du0 = applied(x, v)
        v_out[k + 1] = v
        y[k + 1] = C_out @ x
    return x, x_prev
