"""Digital control: the sampled controller, the hold, the computation delay.

Model (``controller.sample_rate_hz`` = 1/T, ``controller.delay_s`` = tau):

* the sensors are sampled at t_k = k T; the controller (with its filters) is
  discretized by Tustin's rule, ``s -> (2/T)(z - 1)/(z + 1)``, its ideal derivative
  (a ``pd`` without ``derivative_filter_hz``) by the backward difference
  ``(1 - z^-1)/T``; commands ``u_k = -(Cd xd_k + Dd y_k)``, ``xd_{k+1} = Ad xd_k + Bd y_k``;
* command ``u_k`` reaches the actuators at ``t_k + tau`` and is held (zero-order
  hold) until ``u_{k+1}`` arrives.

Frequency domain (steady state, frf, margins): the fundamental harmonic of that
chain, ``K_d(e^{sT}) (1 - e^{-sT})/(sT) e^{-s tau}``, multiplies the structure's
response (aliased harmonics are left out, as in any sampled-data frequency
response).  Stability: the exact ZOH discretization of the continuous open-loop
plant, with ``tau = n T + e T`` (0 <= e < 1) held in ``n`` (+1 when e > 0) past
commands and the fractional part by the modified z-transform:

    x_{k+1} = Phi x_k + G0 u_{k-n} + G1 u_{k-n-1},
    G0 = int_0^{(1-e)T} e^{A r} dr B,   G1 = e^{A (1-e) T} int_0^{e T} e^{A r} dr B.

Eigenvalues ``z`` are reported as ``s = ln(z)/T`` (frequencies folded into the
Nyquist band; deadbeat states at z = 0 have no s and are dropped).
"""
from __future__ import annotations

import numpy as np
import scipy.linalg as sla

from ..lti import resolvent_at


def tustin(A, B, C, D, E, T):
    """Discrete ``(Ad, Bd, Cd, Dd)`` of ``u = -(C x + D y + E y')``, ``x' = A x + B y``.

    Tustin for the proper part; the derivative ``E y'`` as ``E (y_k - y_{k-1})/T``, one
    extra state (the last sample) per sensor column of ``E`` that is not zero.
    """
    n, ni = A.shape[0], B.shape[1]
    Q = np.linalg.inv(np.eye(n) - 0.5 * T * A) if n else np.zeros((0, 0))
    Ad = Q @ (np.eye(n) + 0.5 * T * A)
    Bd = Q @ B * T
    Cd = C @ Q
    Dd = D + Cd @ B * (0.5 * T)
    cols = np.flatnonzero(np.any(E != 0, axis=0))
    if cols.size:
        m = cols.size
        Ad = sla.block_diag(Ad, np.zeros((m, m)))
        Bd = np.vstack([Bd, np.eye(ni)[cols]])
        Cd = np.hstack([Cd, -E[:, cols] / T])
        Dd = Dd + E / T
    return Ad, Bd, Cd, Dd


def discrete_response(Ad, Bd, Cd, Dd, z) -> np.ndarray:
    """``Cd (zI - Ad)^-1 Bd + Dd`` at every ``z``: (len(z), n_out, n_in)."""
    z = np.atleast_1d(np.asarray(z, complex))
    out = np.broadcast_to(Dd.astype(complex), (z.size,) + Dd.shape).copy()
    n = Ad.shape[0]
    if n:
        out += Cd[None] @ resolvent_at(z, Ad, Bd)     # a sampled integrator's z = 1: its limit
    return out


def zoh_factor(s, T) -> np.ndarray:
    """``(1 - e^{-sT})/(sT)``, 1 at s = 0 (series near 0: no cancellation)."""
    x = np.atleast_1d(np.asarray(s, complex)) * T
    small = np.abs(x) < 1e-4
    out = np.ones_like(x)
    xs = x[~small]
    out[~small] = -np.expm1(-xs) / xs
    out[small] = 1 - x[small] / 2 + x[small] ** 2 / 6
    return out


def _integral(A, B, t):
    """(e^{A t}, int_0^t e^{A r} dr B) from one exponential of the block [[A, B], [0, 0]]."""
    n, m = B.shape
    big = np.zeros((n + m, n + m))
    big[:n, :n] = A * t
    big[:n, n:] = B * t
    e = sla.expm(big)
    return e[:n, :n], e[:n, n:]


def hold_matrices(A, B, T, tau):
    """``(Phi, G0, G1, n)``: the ZOH plant over one period with a delay ``tau = n T + e T``."""
    n = int(np.floor(tau / T + 1e-12))
    e = tau / T - n
    if e < 1e-12:
        e = 0.0
    Phi, _ = _integral(A, B, T)
    E1, G0 = _integral(A, B, (1 - e) * T)
    if e == 0.0:
        return Phi, G0, np.zeros_like(G0), n
    _, Ge = _integral(A, B, e * T)
    return Phi, G0, E1 @ Ge, n


def sampled_loop(A, Bu, Cy, discrete, T, tau):
    """The sampled closed loop ``X_{k+1} = Az X_k`` and its state slices.

    ``A, Bu, Cy``: the continuous open-loop plant (commands in, sensor signals out,
    no feedthrough); ``discrete = (Ad, Bd, Cd, Dd)`` on all actuators x all sensors.
    State ``X = [x, xd, u_{k-1}, ..., u_{k-m}]``.
    """
    N, na = Bu.shape
    Ad, Bd, Cd, Dd = discrete
    nd = Ad.shape[0]
    Phi, G0, G1, n = hold_matrices(A, Bu, T, tau)
    m = n + (1 if np.any(G1) else 0)
    size = N + nd + m * na
    xs, ds = slice(0, N), slice(N, N + nd)
    U = np.zeros((na, size))              # u_k as a row over X
    U[:, xs] = -Dd @ Cy
    U[:, ds] = -Cd

    def past(j):                          # u_{k-j} as a row over X
        if j == 0:
            return U
        r = np.zeros((na, size))
        r[:, N + nd + (j - 1) * na:N + nd + j * na] = np.eye(na)
        return r
    Az = np.zeros((size, size))
    Az[xs, xs] = Phi
    Az[xs] += G0 @ past(n)
    if m > n:
        Az[xs] += G1 @ past(n + 1)
    Az[ds, ds] = Ad
    Az[ds, xs] = Bd @ Cy
    if m:
        b0 = N + nd
        Az[b0:b0 + na] = U
        for j in range(2, m + 1):
            Az[b0 + (j - 1) * na:b0 + j * na] = past(j - 1)
    return Az, {"plant": xs, "controller_states": ds, "delay_states": slice(N + nd, size)}


def z_to_s(z, T) -> tuple[np.ndarray, np.ndarray]:
    """``s = ln(z)/T`` of the eigenvalues away from 0, and the mask of those kept."""
    z = np.asarray(z, complex)
    keep = np.abs(z) > 1e-12
    return np.log(z[keep]) / T, keep


def sampled_closed_loop(plant, M, D, K, basis=None):
    """The plant's sampled closed loop at one speed: ``(Az, parts, open_loop)``.

    The open-loop first-order plant (commands in, sensor signals out) is discretized
    exactly and closed by the plant's discrete controller (:func:`sampled_loop`);
    ``parts`` also holds the continuous plant's own slices (actuator and sensor states).
    """
    from .state_space import first_order
    ctrl = plant.controller
    fo = first_order(plant.with_loop("open"), M, D, K, basis, inputs=plant.actuator_names,
                     outputs=plant.sensor_names)
    Ad, Bd, Cd, Dd = ctrl.discrete
    rows = [plant.index_of("actuator", a) for a in ctrl.outputs]
    cols = [plant.index_of("sensor", s) for s in ctrl.inputs]
    na, ns = len(plant.actuators), len(plant.sensors)
    Bf = np.zeros((Ad.shape[0], ns))
    Bf[:, cols] = Bd
    Cf = np.zeros((na, Ad.shape[0]))
    Cf[rows] = Cd
    Df = np.zeros((na, ns))
    Df[np.ix_(rows, cols)] = Dd
    Az, parts = sampled_loop(fo.A, fo.B, fo.C, (Ad, Bf, Cf, Df), ctrl.sample_period, ctrl.delay)
    return Az, dict(fo.parts, **parts), fo


def sampled_poles(plant, M, D, K, basis=None) -> np.ndarray:
    """``s = ln(z)/T`` of the sampled closed loop's eigenvalues (deadbeat ones dropped)."""
    Az, _, _ = sampled_closed_loop(plant, M, D, K, basis)
    return z_to_s(np.linalg.eigvals(Az), plant.controller.sample_period)[0]
