"""Numba kernel for the run-up: trapezoidal steps of x' = A(Omega(t)) x + B u(t).

Within a block the implicit part uses A frozen at Omega_f (so its inverse is
computed once per block) and the slow change A(Omega) - A(Omega_f) =
(Omega - Omega_f) A_d is carried explicitly with a linear extrapolation of the
new state, which keeps the step second-order accurate:

    x+ = Phi x + Gam B (u + u+) + Gam A_d [(W - W_f) x + (W+ - W_f) (2 x - x-)]

with Phi = (I - h/2 A_f)^-1 (I + h/2 A_f) and Gam = (I - h/2 A_f)^-1 h/2.  The
trapezoidal rule is A-stable, so the actuators' stiff poles (3.6 and 21.6 kHz)
do not limit the step; it is chosen to resolve the running-speed response.
The plain twin :func:`trapezoid_block_numpy` is the same recurrence in numpy.
"""
from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True)
def trapezoid_block(x, x_prev, Phi, GB, GE, omega, omega_f, u, C_out, y):
    """Advance ``len(omega) - 1`` steps from ``x``; write outputs ``y[k] = C_out x_k``.

    ``omega`` (n+1,) speeds (rad/s) at the block's time points, ``u`` (n+1, m)
    inputs there; ``y`` (n+1, p) receives the outputs including the first point.
    Returns the final state and the one before it.
    """
    n_steps = omega.shape[0] - 1
    N = x.shape[0]
    p = C_out.shape[0]
    m = GB.shape[1]
    z = np.empty(N)
    x = x.copy()
    x_prev = x_prev.copy()
    x_new = np.empty(N)
    for j in range(p):
        acc = 0.0
        for i in range(N):
            acc += C_out[j, i] * x[i]
        y[0, j] = acc
    for k in range(n_steps):
        d0 = omega[k] - omega_f
        d1 = omega[k + 1] - omega_f
        for i in range(N):
            z[i] = d0 * x[i] + d1 * (2.0 * x[i] - x_prev[i])
        # preallocated loops: no temporary arrays per step
        for i in range(N):
            acc = 0.0
            for j in range(N):
                acc += Phi[i, j] * x[j] + GE[i, j] * z[j]
            for j in range(m):
                acc += GB[i, j] * (u[k, j] + u[k + 1, j])
            x_new[i] = acc
        for i in range(N):
            x_prev[i] = x[i]
            x[i] = x_new[i]
        for j in range(p):
            acc = 0.0
            for i in range(N):
                acc += C_out[j, i] * x[i]
            y[k + 1, j] = acc
    return x, x_prev


def trapezoid_block_numpy(x, x_prev, Phi, GB, GE, omega, omega_f, u, C_out, y):
    """Plain twin of :func:`trapezoid_block`."""
    y[0] = C_out @ x
    for k in range(omega.size - 1):
        z = (omega[k] - omega_f) * x + (omega[k + 1] - omega_f) * (2 * x - x_prev)
        x, x_prev = Phi @ x + GE @ z + GB @ (u[k] + u[k + 1]), x
        y[k + 1] = C_out @ x
    return x, x_prev
