"""Numba kernel for the run-up: trapezoidal steps of x' = A(Omega(t), alpha(t)) x + B u(t).

The system matrix depends on the speed Omega and, through the spin-acceleration
stiffness, linearly on alpha = dOmega/dt: A = A(Omega) + alpha E.  Within a block
the implicit part uses A_f = A(Omega_f) + alpha_f E frozen (so its inverse is
computed once per block) and the slow changes (Omega - Omega_f) A_d and
(alpha - alpha_f) E are carried explicitly with a linear extrapolation of the
new state, which keeps the step second-order accurate:

    x+ = Phi x + Gam B (u + u+) + Gam A_d [(W - W_f) x + (W+ - W_f) (2 x - x-)]
               + Gam E [(a - a_f) x + (a+ - a_f) (2 x - x-)]

with Phi = (I - h/2 A_f)^-1 (I + h/2 A_f) and Gam = (I - h/2 A_f)^-1 h/2.
For a linear ramp alpha is constant, alpha_f = alpha and the last term is zero
(the kernel then skips it).  The
trapezoidal rule is A-stable, so the actuators' stiff poles (3.6 and 21.6 kHz)
do not limit the step; it is chosen to resolve the running-speed response.
A command limit (saturation) and an amplifier current limit (a slew-rate limit on
the applied command, |dV/dt| <= I/C) are carried the same explicit way: with the
applied commands ``v`` (the demand ``U x`` moved at most ``slew`` per step from the
last applied value, then clipped to +-limit) the difference ``du = v - U x`` enters
through ``Gam B_c (du + du+)``, ``du+`` from the extrapolated state.
The plain twin :func:`trapezoid_block_numpy` is the same recurrence in numpy.
"""
from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True)
def _limit_gap(U, x, limit, slew, v_prev, v_new, gap):
    """The applied commands ``v_new`` for the demand ``c = U x`` and ``gap = v_new - c``.

    ``slew[a] > 0``: the applied command moves at most ``slew[a]`` from ``v_prev`` per step
    (an amplifier current limit, i = C dV/dt); ``limit > 0``: then clipped to +-limit.
    Without limits ``v_new = c`` exactly and the gap is zero.
    """
    for a in range(U.shape[0]):
        c = 0.0
        for i in range(x.shape[0]):
            c += U[a, i] * x[i]
        v = c
        if slew[a] > 0.0:
            if c - v_prev[a] > slew[a]:
                v = v_prev[a] + slew[a]
            elif c - v_prev[a] < -slew[a]:
                v = v_prev[a] - slew[a]
        if limit > 0.0 and v > limit:
            v = limit
        elif limit > 0.0 and v < -limit:
            v = -limit
        v_new[a] = v
        gap[a] = v - c


@njit(cache=True)
def _alpha_varies(alpha, alpha_f) -> bool:
    """Whether the spin acceleration differs from the block's frozen one anywhere."""
    for k in range(alpha.shape[0]):
        if alpha[k] != alpha_f:
            return True
    return False


@njit(cache=True)
def _start_point(U, x, v, du0, v_out, C_out, y):
    """The block's first point: the gap ``du0`` of the given applied commands ``v`` from the
    demand ``U x``, and the first rows of ``v_out`` and ``y = C_out x``."""
    for a in range(U.shape[0]):
        c = 0.0
        for i in range(x.shape[0]):
            c += U[a, i] * x[i]
        du0[a] = v[a] - c
        v_out[0, a] = v[a]
    _record_outputs(0, C_out, x, y)


@njit(cache=True)
def _record_outputs(k, C_out, x, y):
    for j in range(C_out.shape[0]):
        acc = 0.0
        for i in range(x.shape[0]):
            acc += C_out[j, i] * x[i]
        y[k, j] = acc


@njit(cache=True)
def _end_step(k, U, x, limit, slew, v, v_pred, du0, v_out, C_out, y):
    """After a step to time point ``k``: the applied commands (limits, :func:`_limit_gap`),
    their gap ``du0`` for the next step, and row ``k`` of ``v_out`` and ``y``."""
    _limit_gap(U, x, limit, slew, v, v_pred, du0)
    for a in range(U.shape[0]):
        v[a] = v_pred[a]
        v_out[k, a] = v_pred[a]
    _record_outputs(k, C_out, x, y)


def applied_numpy(U, xs, v_prev, limit, slew):
    """Plain twin of :func:`_limit_gap`: ``(v_new, gap)`` for the demand ``U xs``."""
    c = U @ xs
    w = np.where(slew > 0, np.clip(c, v_prev - slew, v_prev + slew), c)
    w = np.clip(w, -limit, limit) if limit > 0 else w
    return w, w - c


@njit(cache=True)
def trapezoid_block(x, x_prev, Phi, GB, GE, omega, omega_f, GA, alpha, alpha_f, u, C_out, y, U, GBc,
                    limit, slew, v, v_out):
    """Advance ``len(omega) - 1`` steps from ``x``; write outputs ``y[k] = C_out x_k``.

    ``omega`` (n+1,) speeds (rad/s) at the block's time points, ``alpha`` (n+1,)
    spin accelerations (rad/s^2) there, ``u`` (n+1, m) inputs; ``GE = Gam A_d``,
    ``GA = Gam E``; ``y`` (n+1, p) receives the outputs including the first point.
    Limits (:func:`_limit_gap`): ``limit``, ``slew`` (n_act,) per step; ``v`` (n_act,) the
    applied commands at the first point, updated to the last; ``v_out`` (n+1, n_act)
    receives the applied commands.  Returns the final state and the one before it.
    """
    n_steps = omega.shape[0] - 1
    N = x.shape[0]
    m = GB.shape[1]
    na = U.shape[0]
    x = x.copy()
    x_prev = x_prev.copy()
    x_new = np.empty(N)
    du0 = np.zeros(na)
    du1 = np.zeros(na)
    v_pred = np.zeros(na)
    xe = np.empty(N)
    varying = _alpha_varies(alpha, alpha_f)     # alpha constant over the block: its term is zero
    _start_point(U, x, v, du0, v_out, C_out, y)
    # The two N x N products of a step, Phi x and GE x (and GA x when alpha varies), as one
    # BLAS matrix-vector product of the stacked matrices; GE x_prev is the previous step's
    # GE x, so GE z = d0 GE x + d1 (2 GE x - GE x_prev) needs no second product.
    nb = 3 if varying else 2
    S = np.empty((nb * N, N))
    S[:N] = Phi
    S[N:2 * N] = GE
    if varying:
        S[2 * N:] = GA
    prev = np.dot(S[N:], x_prev)         # GE x_prev (and GA x_prev)
    for k in range(n_steps):
        d0 = omega[k] - omega_f
        d1 = omega[k + 1] - omega_f
        for i in range(N):
            xe[i] = 2.0 * x[i] - x_prev[i]
        _limit_gap(U, xe, limit, slew, v, v_pred, du1)
        r = np.dot(S, x)
        a0 = alpha[k] - alpha_f
        a1 = alpha[k + 1] - alpha_f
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
            x_new[i] = acc
        prev = r[N:]
        for i in range(N):
            x_prev[i] = x[i]
            x[i] = x_new[i]
        _end_step(k + 1, U, x, limit, slew, v, v_pred, du0, v_out, C_out, y)
    return x, x_prev


def trapezoid_block_numpy(x, x_prev, Phi, GB, GE, omega, omega_f, GA, alpha, alpha_f, u, C_out, y, U, GBc,
                          limit, slew, v, v_out):
    """Plain twin of :func:`trapezoid_block`."""
    def applied(xs, v_prev):
        return applied_numpy(U, xs, v_prev, limit, slew)

    du0 = v - U @ x
    v_out[0] = v
    y[0] = C_out @ x
    for k in range(omega.size - 1):
        xe = 2 * x - x_prev
        z = (omega[k] - omega_f) * x + (omega[k + 1] - omega_f) * xe
        za = (alpha[k] - alpha_f) * x + (alpha[k + 1] - alpha_f) * xe
        du1 = applied(xe, v)[1]
        x, x_prev = Phi @ x + GE @ z + GA @ za + GB @ (u[k] + u[k + 1]) + GBc @ (du0 + du1), x
        v[:], du0 = applied(x, v)
        v_out[k + 1] = v
        y[k + 1] = C_out @ x
    return x, x_prev


# -- the closed loop split at its controller (rotorsim/analysis/runup_split.py) ---------
#
# The same trapezoidal recurrence, written with one solve per step:
#     L x+ = (I + h/2 A_f) x + h/2 e   <=>   x+ = 2 L^-1 (x + h/4 e) - x,   L = I - h/2 A_f,
# e the explicit terms above (inputs, speed and alpha corrections, limit gaps).  With the
# state split into the plant's ``n_p`` states and the controller's (in its real modal
# coordinates, so L_cc = I - h/2 Lambda is block diagonal with 1x1 and 2x2 blocks) and the
# couplings of rank <= the number of actuators / sensors, the solve is a Schur complement:
#     w = L_cc^-1 r_c,  s_p = S^-1 (r_p - P1 (P2 w)),  s_c = w - W1 (Q2 s_p),
# S = L_pp - L_pc L_cc^-1 L_cp, L_pc = P1 P2, L_cp = Q1 Q2, W1 = L_cc^-1 Q1: a step costs
# O(n_p^2 + (n_a + n_s) N + n_c), not O(N^2).  The explicit terms act on the plant's
# states only (the runup checks that before it takes this path).

@njit(cache=True)
def _block_solve(first, size, blocks, r, out):
    """``out = L_cc^-1 r`` for L_cc^-1 stored as 1x1 / 2x2 diagonal blocks."""
    for b in range(first.shape[0]):
        j = first[b]
        if size[b] == 1:
            out[j] = blocks[b, 0, 0] * r[j]
        else:
            r0, r1 = r[j], r[j + 1]
            out[j] = blocks[b, 0, 0] * r0 + blocks[b, 0, 1] * r1
            out[j + 1] = blocks[b, 1, 0] * r0 + blocks[b, 1, 1] * r1


@njit(cache=True)
def split_block(x, x_prev, n_p, Sinv, P1, P2, W1, Q2, first, size, blocks, Ad, omega, omega_f, E, alpha,
                alpha_f, B, u, C_out, y, U, Bc, limit, slew, v, v_out, h):
    """Advance ``len(omega) - 1`` steps of the split closed loop (block comment above).

    ``x``, ``x_prev`` (N,) in split coordinates; ``Ad``, ``E`` (n_p, n_p) the speed and alpha
    derivatives of the plant block; ``B`` (n_p, m), ``Bc`` (n_p, n_a) the inputs' and the
    limit gaps' columns; ``C_out``, ``U`` over the split state.  Other arguments and the
    outputs as :func:`trapezoid_block`.  Returns the final state and the one before it.
    """
    n_steps = omega.shape[0] - 1
    N = x.shape[0]
    m = B.shape[1]
    na = U.shape[0]
    x = x.copy()
    x_prev = x_prev.copy()
    du0 = np.zeros(na)
    du1 = np.zeros(na)
    v_pred = np.zeros(na)
    xe = np.empty(N)
    r = np.empty(N)
    w = np.zeros(N)
    rp = np.empty(n_p)
    varying = _alpha_varies(alpha, alpha_f)     # alpha constant over the block: its term is zero
    _start_point(U, x, v, du0, v_out, C_out, y)
    xp = np.ascontiguousarray(x_prev[:n_p])
    prev = np.dot(Ad, xp)
    prev_a = np.dot(E, xp) if varying else np.zeros(n_p)
    q = 0.25 * h
    for k in range(n_steps):
        d0 = omega[k] - omega_f
        d1 = omega[k + 1] - omega_f
        for i in range(N):
            xe[i] = 2.0 * x[i] - x_prev[i]
        _limit_gap(U, xe, limit, slew, v, v_pred, du1)
        xp = np.ascontiguousarray(x[:n_p])
        g = np.dot(Ad, xp)
        ga = np.dot(E, xp) if varying else prev_a
        a0 = alpha[k] - alpha_f
        a1 = alpha[k + 1] - alpha_f
        for i in range(n_p):
            acc = d0 * g[i] + d1 * (2.0 * g[i] - prev[i])
            if varying:
                acc += a0 * ga[i] + a1 * (2.0 * ga[i] - prev_a[i])
            for j in range(m):
                acc += B[i, j] * (u[k, j] + u[k + 1, j])
            for j in range(na):
                acc += Bc[i, j] * (du0[j] + du1[j])
            r[i] = x[i] + q * acc
        for i in range(n_p, N):
            r[i] = x[i]
        prev = g
        prev_a = ga
        # the solve: w = L_cc^-1 r_c, s_p = S^-1 (r_p - P1 P2 w), s_c = w - W1 Q2 s_p
        _block_solve(first, size, blocks, r, w)
        t = np.dot(P2, np.ascontiguousarray(w[n_p:]))
        for i in range(n_p):
            acc = r[i]
            for j in range(t.shape[0]):
                acc -= P1[i, j] * t[j]
            rp[i] = acc
        sp = np.dot(Sinv, rp)
        t2 = np.dot(Q2, sp)
        for i in range(N):
            x_prev[i] = x[i]
        for i in range(n_p):
            x[i] = 2.0 * sp[i] - x_prev[i]
        for i in range(n_p, N):
            acc = w[i]
            for j in range(t2.shape[0]):
                acc -= W1[i - n_p, j] * t2[j]
            x[i] = 2.0 * acc - x_prev[i]
        _end_step(k + 1, U, x, limit, slew, v, v_pred, du0, v_out, C_out, y)
    return x, x_prev


def split_block_numpy(x, x_prev, n_p, Sinv, P1, P2, W1, Q2, first, size, blocks, Ad, omega, omega_f, E, alpha,
                      alpha_f, B, u, C_out, y, U, Bc, limit, slew, v, v_out, h):
    """Plain twin of :func:`split_block` (L_cc^-1 applied as a dense matrix)."""
    n_c = x.size - n_p
    Lcc_inv = np.zeros((n_c, n_c))
    for j, s, blk in zip(first, size, blocks):
        j = int(j) - n_p
        Lcc_inv[j:j + s, j:j + s] = blk[:s, :s]

    def applied(xs, v_prev):
        return applied_numpy(U, xs, v_prev, limit, slew)

    du0 = v - U @ x
    v_out[0] = v
    y[0] = C_out @ x
    for k in range(omega.size - 1):
        xe = 2 * x - x_prev
        zp = (omega[k] - omega_f) * x[:n_p] + (omega[k + 1] - omega_f) * xe[:n_p]
        za = (alpha[k] - alpha_f) * x[:n_p] + (alpha[k + 1] - alpha_f) * xe[:n_p]
        du1 = applied(xe, v)[1]
        r = x.copy()
        r[:n_p] += 0.25 * h * (Ad @ zp + E @ za + B @ (u[k] + u[k + 1]) + Bc @ (du0 + du1))
        wc = Lcc_inv @ r[n_p:]
        sp = Sinv @ (r[:n_p] - P1 @ (P2 @ wc))
        s = np.concatenate([sp, wc - W1 @ (Q2 @ sp)])
        x, x_prev = 2 * s - x, x
        v[:], du0 = applied(x, v)
        v_out[k + 1] = v
        y[k + 1] = C_out @ x
    return x, x_prev
