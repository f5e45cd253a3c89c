"""Modal reduction of the supported rotor, with static correction vectors.

Basis ``T`` (free DOFs x r): the ``n_modes`` lowest undamped modes of the
non-rotating rotor at a reference speed (symmetric part of K, with M), plus the
static deflections ``K^-1 b`` under each actuator's unit force and under the
imbalance pattern (residual flexibility: the static response to those forces is
exact in the reduced model).  The combined set is made M-orthonormal by a Ritz
step.  Gyroscopic, damping and speed-dependent bearing terms are projected,
never dropped, so the reduced model keeps the full model's speed dependence.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla
from scipy.sparse.linalg import eigsh, splu

from ..fe.banded import band_to_sparse
from .eigen import lowest_oscillatory
from .system import RPM, RotorSystem, prepare


@dataclass
class ReducedRotor:
    T: np.ndarray                 # (n_free, r)
    K0: np.ndarray                # speed-independent stiffness, (r, r)
    C0: np.ndarray
    G: np.ndarray
    Kc: np.ndarray                # circulatory stiffness per unit spin speed (rad/s)
    k_parts: list                 # [(Coefficient, (r, r) matrix)]
    c_parts: list
    n_modes: int

    @property
    def size(self) -> int:
        return self.T.shape[1]

    def matrices_at(self, speed_rpm: float):
        """(M, D, K) at ``speed_rpm``; M is the identity (M-orthonormal basis)."""
        K = self.K0 + sum((c.at(speed_rpm) * P for c, P in self.k_parts), np.zeros_like(self.K0))
        C = self.C0 + sum((c.at(speed_rpm) * P for c, P in self.c_parts), np.zeros_like(self.C0))
        return np.eye(self.size), C + speed_rpm * RPM * self.G, K + speed_rpm * RPM * self.Kc


def _project_entries(entries, T):
    parts = {}
    for row, col, sign, w in zip(entries.rows, entries.cols, entries.signs, entries.which):
        parts.setdefault(int(w), np.zeros((T.shape[1],) * 2))
        parts[int(w)] += sign * np.outer(T[row], T[col])
    return [(entries.coefficients[w], P) for w, P in parts.items()]


def reduce_rotor(rig, n_modes: int = 20, ref_speed_rpm: float = 0.0, force_patterns=None,
                 wiring=None) -> ReducedRotor:
    """Build the reduced rotor.

    ``force_patterns`` (n_free, k) are extra static-correction loads; the
    imbalance pattern and, with ``wiring``, every actuator's unit force are
    always included.
    """
    system: RotorSystem = prepare(rig)
    m = system.mats
    K, C = m.stiffness_damping_at(ref_speed_rpm)
    Ks = band_to_sparse(K, m.bw)
    Ks = ((Ks + Ks.T) * 0.5).tocsc()
    Ms = band_to_sparse(m.M, m.bw).tocsc()
    n = m.n
    k = min(n_modes, n - 2)
    if n <= 400:
        _, phi = sla.eigh(Ks.toarray(), Ms.toarray(), subset_by_index=[0, k - 1])
    else:
        _, phi = eigsh(Ks, k=k, M=Ms, sigma=0.0, which="LM")
    loads = [system.imbalance_force().real, system.imbalance_force().imag]
    if wiring is not None:
        for port in wiring.actuators:
            e = np.zeros(n)
            e[port.dof] = 1.0
            loads.append(e)
    if force_patterns is not None:
        loads.extend(np.asarray(force_patterns, float).T)
    loads = [f for f in loads if np.any(f)]
    if loads:
        try:
            static = splu(Ks).solve(np.array(loads).T)
        except RuntimeError:  # free-free: shift off the rigid-body modes
            static = splu((Ks + 1e-6 * Ks.diagonal().mean() * Ms).tocsc()).solve(np.array(loads).T)
        basis = np.hstack([phi, static])
    else:
        basis = phi
    # each column to unit M-norm first (static deflections are ~1/k, tiny), then
    # M-orthonormal, dropping directions the others already span
    basis = basis / np.sqrt(np.einsum("ij,ij->j", basis, Ms @ basis))
    Mb = basis.T @ (Ms @ basis)
    w, V = np.linalg.eigh(Mb)
    keep = w > 1e-10 * w.max()
    Q = basis @ (V[:, keep] / np.sqrt(w[keep]))
    Kr = Q.T @ (Ks @ Q)
    _, R = sla.eigh(0.5 * (Kr + Kr.T))
    T = Q @ R
    K0 = T.T @ (band_to_sparse(m.K, m.bw) @ T)
    C0 = T.T @ (band_to_sparse(m.C, m.bw) @ T)
    G = T.T @ (band_to_sparse(m.G, m.bw) @ T)
    Kc = T.T @ (band_to_sparse(m.Kc, m.bw) @ T)
    return ReducedRotor(T=T, K0=K0, C0=C0, G=G, Kc=Kc, k_parts=_project_entries(m.k_speed, T),
                        c_parts=_project_entries(m.c_speed, T), n_modes=k)


def reduced_modes(reduced: ReducedRotor, speed_rpm: float, count: int):
    """Damped eigenvalues of the reduced rotor (no actuators), ascending frequency."""
    M, D, K = reduced.matrices_at(speed_rpm)
    r = reduced.size
    A = np.block([[np.zeros((r, r)), np.eye(r)], [-K, -D]])
    lam = np.linalg.eigvals(A)
    return lam[lowest_oscillatory(lam, count)]


def reduced_sweep(reduced: ReducedRotor, system, speeds_rpm, wiring=None, avc: bool = False) -> np.ndarray:
    """Steady-state imbalance response of the reduced model on the free DOFs (n_speeds, n_free)."""
    from ..control.state_space import closed_loop

    F = system.imbalance_force()
    out = np.zeros((len(speeds_rpm), reduced.T.shape[0]), complex)
    for k, s in enumerate(speeds_rpm):
        w = s * RPM
        M, D, K = reduced.matrices_at(s)
        if wiring is None or wiring.empty:
            eta = np.linalg.solve(K - w * w * M + 1j * w * D, reduced.T.T @ F * w * w)
        else:
            cl = closed_loop(M, D, K, reduced.T, wiring, avc, forces=np.c_[F.real, -F.imag])
            x = np.linalg.solve(1j * w * np.eye(cl.A.shape[0]) - cl.A, cl.B @ np.array([1.0, -1j]) * w * w)
            eta = x[:reduced.size]
        out[k] = reduced.T @ eta
    return out


@dataclass
class ReductionReport:
    """How far the reduced rotor is from the full one over a speed range."""

    n_modes: int
    size: int
    critical_speeds_full_rpm: list
    critical_speeds_reduced_rpm: list
    max_amplitude_error: float      # relative to the full model's peak, at the probes
    max_critical_speed_error: float

    def to_dict(self) -> dict:
        return dict(self.__dict__)


def compare_reduced(rig, speeds_rpm, n_modes: int = 20, count: int = 6) -> ReductionReport:
    """Critical speeds and imbalance response of the reduced vs the full rotor (no actuators)."""
    from scipy.optimize import brentq

    from .campbell import campbell
    from .sweep import sweep as full_sweep

    system = prepare(rig)
    red = reduce_rotor(system, n_modes=n_modes, ref_speed_rpm=float(np.mean(speeds_rpm)))
    speeds = np.asarray(speeds_rpm, float)
    full_crit = campbell(system, np.linspace(speeds[0], speeds[-1], 41), count=count).critical_speeds_rpm
    red_crit = []
    for c in full_crit:
        def g(s, c=c):
            lam = reduced_modes(red, s, 2 * count)
            f = lam.imag / (2 * np.pi)
            return f[np.argmin(np.abs(f - c / 60))] - s / 60
        lo, hi = 0.97 * c, 1.03 * c
        red_crit.append(float(brentq(g, lo, hi)) if g(lo) * g(hi) < 0 else float("nan"))
    xd, yd = system.model.translational_dofs()
    full = full_sweep(system, speeds)
    q = system.expand(reduced_sweep(red, system, speeds).T)
    ref = np.concatenate([np.abs(full.node_x), np.abs(full.node_y)], axis=1)
    got = np.concatenate([np.abs(q[xd].T), np.abs(q[yd].T)], axis=1)
    amp_err = float(np.max(np.abs(got - ref)) / np.max(ref)) if np.max(ref) > 0 else 0.0
    crit_err = float(np.nanmax(np.abs(np.array(red_crit) / np.array(full_crit) - 1))) if full_crit else 0.0
    return ReductionReport(n_modes=red.n_modes, size=red.size, critical_speeds_full_rpm=list(full_crit),
                           critical_speeds_reduced_rpm=red_crit, max_amplitude_error=amp_err,
                           max_critical_speed_error=crit_err)
