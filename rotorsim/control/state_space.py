"""First-order state space of rotor + actuators + loops.

The rotor enters as second-order matrices in some coordinates ``q = T eta``
(``T`` the identity for the full model, a Ritz basis for a reduced one):

    M eta'' + D eta' + K eta = T^T (f_ext + sum_i sigma_i e_{a_i} F_i)

State ``x = [eta, eta', actuator states..., loop states..., MIMO sensor states...,
MIMO controller states]``.  Commands are ``u_i = -sum_l (C_l x_l + D_l y_l + v_l y_l')``
with ``y_l = sigma_l q[d_l]`` (zero when AVC is off), plus ``-(C_c x_c + D_c y)`` of a
MIMO controller whose inputs ``y_j`` are its sensors' outputs; forces
``F_i = C_i xa_i + Dc_i u_i + Dm_i m_i``.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla

from ..errors import InputError, Problem, ill_conditioned_mass
from .wiring import Wiring


@dataclass
class ClosedLoop:
    A: np.ndarray           # (N, N)
    B: np.ndarray           # (N, k) external force inputs
    n_coords: int           # r: rotor coordinates (positions are x[:r])
    command_rows: np.ndarray  # (n_actuators, N): u = command_rows @ x
    command_inputs: np.ndarray | None = None  # (N, n_actuators): x' += command_inputs @ du

    def poles(self) -> np.ndarray:
        return np.linalg.eigvals(self.A)


def closed_loop(M, D, K, T, wiring: Wiring, avc: bool, forces=None) -> ClosedLoop:
    """Assemble the closed loop.

    Parameters
    ----------
    M, D, K : (r, r) arrays
        Rotor mass, damping (+ gyroscopic at the speed), stiffness in ``eta``.
    T : (n_free, r) array or None
        Basis; None means the full model (T = I).
    wiring : Wiring
    avc : bool
        False: commands are zero, actuators stay attached (passive).
    forces : (n_free, k) array, optional
        External force patterns on the free DOFs (inputs of ``B``).
    """
    r = M.shape[0]
    row = (lambda d: np.eye(r)[d]) if T is None else (lambda d: T[d])
    acts = [p.realization for p in wiring.actuators]
    paths = [lp.realization for lp in wiring.loops]
    mimo = wiring.mimo if avc else None
    sens = list(mimo.sensor_realizations) if mimo is not None else []
    na = [a.n_states for a in acts]
    nl = [p.n_states for p in paths]
    ns = [S.n_states for S in sens]
    nc = mimo.A.shape[0] if mimo is not None else 0
    N = 2 * r + sum(na) + sum(nl) + sum(ns) + nc
    a0 = 2 * r + np.concatenate([[0], np.cumsum(na)]).astype(int)
    l0 = a0[-1] + np.concatenate([[0], np.cumsum(nl)]).astype(int)
    s0 = l0[-1] + np.concatenate([[0], np.cumsum(ns)]).astype(int)
    q, v = slice(0, r), slice(r, 2 * r)
    A = np.zeros((N, N))
    A[q, v] = np.eye(r)
    # commands as rows over the state
    U = np.zeros((len(acts), N))
    if avc:
        for k, (lp, P) in enumerate(zip(wiring.loops, paths)):
            c = lp.sign * row(lp.dof)
            xs = slice(l0[k], l0[k + 1])
            U[lp.actuator, xs] -= P.C[0]
            U[lp.actuator, q] -= P.D[0, 0] * c
            U[lp.actuator, v] -= lp.path.velocity_gain * c
            A[xs, q] += np.outer(P.B[:, 0], c)
            A[xs, xs] += P.A
    if mimo is not None:
        Y = np.zeros((len(sens), N))         # sensor outputs y_j as rows over the state
        for j, S in enumerate(sens):
            c = mimo.signs[j] * row(mimo.dofs[j])
            xs = slice(s0[j], s0[j + 1])
            Y[j, xs] = S.C[0]
            Y[j, q] += S.D[0, 0] * c
            A[xs, q] += np.outer(S.B[:, 0], c)
            A[xs, xs] += S.A
        xc = slice(s0[-1], N)
        A[xc, xc] += mimo.A
        A[xc] += mimo.B @ Y
        for i, a in enumerate(mimo.outputs):
            U[a, xc] -= mimo.C[i]
            U[a] -= mimo.D[i] @ Y
    force_rows = np.zeros((r, N))  # T^T sum_i b_i F_i, before M^-1
    cmd_force = np.zeros((r, len(acts)))   # the same for an extra command du_i
    Bcmd = np.zeros((N, len(acts)))
    for i, (port, S) in enumerate(zip(wiring.actuators, acts)):
        b = port.sign * row(port.dof)
        xs = slice(a0[i], a0[i + 1])
        Fi = np.zeros(N)
        Fi[xs] = S.C[0]
        Fi += S.D[0, 0] * U[i]
        Fi[q] += S.D[0, 1] * b
        force_rows += np.outer(b, Fi)
        cmd_force[:, i] = b * S.D[0, 0]
        Bcmd[xs, i] = S.B[:, 0]
        A[xs, xs] += S.A
        A += np.outer(np.r_[np.zeros(a0[i]), S.B[:, 0], np.zeros(N - a0[i + 1])], U[i])
        A[xs, q] += np.outer(S.B[:, 1], b)
    if np.array_equal(M, np.eye(r)):   # an M-orthonormal reduced basis
        solve = lambda X: X  # noqa: E731
    else:
        try:
            cho = sla.cho_factor(M)
        except np.linalg.LinAlgError:
            raise ill_conditioned_mass() from None
        solve = lambda X: sla.cho_solve(cho, X)  # noqa: E731
    A[v, :] += solve(force_rows)
    Bcmd[v] = solve(cmd_force)
    A[v, q] -= solve(K)
    A[v, v] -= solve(D)
    if not np.all(np.isfinite(A)):
        # each number of the rig is finite, but a stiffness-to-mass ratio can still
        # overflow (a housing of 1e-300 kg on a 1e12 N/m spring)
        raise InputError([Problem("(model)", "the first-order system matrix",
                                  "rig numbers whose stiffness-to-mass ratios are finite in "
                                  "double precision")])
    B = np.zeros((N, 0))
    if forces is not None:
        f = np.asarray(forces, float)
        f = f if T is None else T.T @ f
        B = np.zeros((N, f.shape[1]))
        B[v] = solve(f)
    return ClosedLoop(A=A, B=B, n_coords=r, command_rows=U, command_inputs=Bcmd)
