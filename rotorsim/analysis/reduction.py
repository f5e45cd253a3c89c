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
from ..fe.assembly import RPM
from ..plant import as_plant
from .eigen import lowest_oscillatory
from ..results_repr import NotebookDisplay


@dataclass
class ReducedRotor(NotebookDisplay):
    T: np.ndarray                 # (n_free, r)
    K0: np.ndarray                # speed-independent stiffness, (r, r)
    C0: np.ndarray
    G: np.ndarray
    Kc: np.ndarray                # circulatory stiffness per unit spin speed (rad/s)
    k_parts: list                 # [(Coefficient, (r, r) matrix)]
    c_parts: list
    n_modes: int
    M0: np.ndarray | None = None  # projected mass when it is not the identity (bearing mass)
    m_parts: list = None
    roundoff: dict | None = None  # entrywise error bounds of the projections (_roundoff)

    @property
    def size(self) -> int:
        return self.T.shape[1]

    def matrices_at(self, speed_rpm: float):
        """(M, D, K) at ``speed_rpm``; M is the identity (M-orthonormal basis) unless elements
        make the mass depend on speed or unsymmetric."""
        K = self.K0 + sum((c.at(speed_rpm) * P for c, P in self.k_parts), np.zeros_like(self.K0))
        C = self.C0 + sum((c.at(speed_rpm) * P for c, P in self.c_parts), np.zeros_like(self.C0))
        M = np.eye(self.size) if self.M0 is None else \
            self.M0 + sum((c.at(speed_rpm) * P for c, P in self.m_parts or []), np.zeros_like(self.M0))
        return M, C + speed_rpm * RPM * self.G, K + speed_rpm * RPM * self.Kc

    def data_error(self, speed_rpm: float, n_states: int) -> np.ndarray | None:
        """Entrywise error bound of a first-order matrix built on this basis (``n_states``
        states, the rotor's ``(eta, eta')`` first): the projections' round-off in the
        velocity rows (:func:`rotorsim.analysis.growth.pole_errors`)."""
        if self.roundoff is None:
            return None
        e, w, r = self.roundoff, abs(speed_rpm * RPM), self.size
        dK = e["K"] + w * e["Kc"] + sum((abs(c.at(speed_rpm)) * P for c, P in e["k"]), np.zeros((r, r)))
        dD = e["C"] + w * e["G"] + sum((abs(c.at(speed_rpm)) * P for c, P in e["c"]), np.zeros((r, r)))
        if self.M0 is not None:
            Minv = np.abs(np.linalg.inv(self.matrices_at(speed_rpm)[0]))
            dK, dD = Minv @ dK, Minv @ dD
        out = np.zeros((n_states, n_states))
        out[r:2 * r, :r], out[r:2 * r, r:2 * r] = dK, dD
        return out


def _roundoff(m, T, k_parts_abs, c_parts_abs) -> dict:
    """``eps |T|^T |X| |T|`` per projected matrix: the error bound of ``T^T X T`` in floating
    point (each entry a sum of products of the full matrix's entries).  On a free-free rotor
    the rigid-body block of ``T^T K T`` is all round-off, ~ eps max|lambda_full|^2: with it
    the growth rule does not read those poles as growing."""
    aT = np.abs(T)
    eps = np.finfo(float).eps

    def proj(band):
        return eps * (aT.T @ (abs(band_to_sparse(band, m.bw)) @ aT))
    return {"K": proj(m.K), "C": proj(m.C), "G": proj(m.G), "Kc": proj(m.Kc),
            "k": [(c, eps * P) for c, P in k_parts_abs], "c": [(c, eps * P) for c, P in c_parts_abs]}


def _project_entries(entries, T, absolute: bool = False):
    parts = {}
    for row, col, sign, w in zip(entries.rows, entries.cols, entries.signs, entries.which):
        parts.setdefault(int(w), np.zeros((T.shape[1],) * 2))
        parts[int(w)] += np.outer(np.abs(T[row]), np.abs(T[col])) if absolute else sign * np.outer(T[row], T[col])
    return [(entries.coefficients[w], P) for w, P in parts.items()]


def reduce_rotor(rig, n_modes: int = 20, ref_speed_rpm: float = 0.0, force_patterns=None) -> ReducedRotor:
    """Build the reduced rotor of a rig or plant.

    ``force_patterns`` (n_free, k) are extra static-correction loads; the
    imbalance pattern and every actuator's unit force are always included.
    The basis comes from the symmetric parts of K and M at ``ref_speed_rpm``; the
    full speed-dependent matrices are projected on it.
    """
    plant = as_plant(rig)
    m = plant.mats
    K, C = m.stiffness_damping_at(ref_speed_rpm)
    Ks = band_to_sparse(K, m.bw)
    Ks = ((Ks + Ks.T) * 0.5).tocsc()
    Mref = band_to_sparse(m.mass_at(ref_speed_rpm), m.bw)
    Ms = ((Mref + Mref.T) * 0.5).tocsc()
    n = m.n
    k = min(n_modes, n - 2)
    if n <= 400:
        _, phi = sla.eigh(Ks.toarray(), Ms.toarray(), subset_by_index=[0, k - 1])
    else:
        _, phi = eigsh(Ks, k=k, M=Ms, sigma=0.0, which="LM")
    loads = [plant.imbalance.real, plant.imbalance.imag, *(a.motion for a in plant.actuators)]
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
    M0, m_parts = None, []
    if m.mass_varies or not m.mass_symmetric():
        M0 = T.T @ (band_to_sparse(m.M, m.bw) @ T)
        m_parts = _project_entries(m.m_speed, T)
    return ReducedRotor(T=T, K0=K0, C0=C0, G=G, Kc=Kc, k_parts=_project_entries(m.k_speed, T),
                        c_parts=_project_entries(m.c_speed, T), n_modes=k, M0=M0, m_parts=m_parts,
                        roundoff=_roundoff(m, T, _project_entries(m.k_speed, T, True),
                                           _project_entries(m.c_speed, T, True)))


def reduced_modes(reduced: ReducedRotor, speed_rpm: float, count: int):
    """Damped eigenvalues of the reduced rotor (no actuators), ascending frequency."""
    M, D, K = reduced.matrices_at(speed_rpm)
    r = reduced.size
    A = np.block([[np.zeros((r, r)), np.eye(r)], [-np.linalg.solve(M, K), -np.linalg.solve(M, D)]])
    lam = np.linalg.eigvals(A)
    return lam[lowest_oscillatory(lam, count)]


def reduced_sweep(reduced: ReducedRotor, plant, speeds_rpm) -> np.ndarray:
    """Steady-state imbalance response of the reduced model on the free DOFs (n_speeds, n_free),
    from the plant's first-order state space (loop as the plant says)."""
    from ..plant.state_space import first_order

    F = plant.imbalance
    patterns = [("imbalance.re", F.real), ("imbalance.im", -F.imag)]
    out = np.zeros((len(speeds_rpm), reduced.T.shape[0]), complex)
    for k, s in enumerate(speeds_rpm):
        w = s * RPM
        M, D, K = reduced.matrices_at(s)
        fo = first_order(plant, M, D, K, reduced.T, inputs=patterns)
        x = np.linalg.solve(1j * w * np.eye(fo.A.shape[0]) - fo.A, fo.B @ np.array([1.0, -1j]) * w * w)
        out[k] = reduced.T @ x[:reduced.size]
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

    plant = as_plant(rig, avc=False)
    red = reduce_rotor(plant, n_modes=n_modes, ref_speed_rpm=float(np.mean(speeds_rpm)))
    speeds = np.asarray(speeds_rpm, float)
    full_crit = campbell(plant, np.linspace(speeds[0], speeds[-1], 41), count=count).critical_speeds_rpm
    red_crit = []
    for c in full_crit:
        def g(s, c=c):
            lam = reduced_modes(red, s, 2 * count)
            f = lam.imag / (2 * np.pi)
            return f[np.argmin(np.abs(f - c / 60))] - s / 60
        lo, hi = 0.97 * c, 1.03 * c
        red_crit.append(float(brentq(g, lo, hi)) if g(lo) * g(hi) < 0 else float("nan"))
    xd, yd = plant.layout.translational_dofs()
    full = full_sweep(plant, speeds, refine=False)
    q = plant.structure.expand(reduced_sweep(red, plant, speeds).T)
    ref = np.concatenate([np.abs(full.node_x), np.abs(full.node_y)], axis=1)
    got = np.concatenate([np.abs(q[xd].T), np.abs(q[yd].T)], axis=1)
    amp_err = float(np.max(np.abs(got - ref)) / np.max(ref)) if np.max(ref) > 0 else 0.0
    crit_err = float(np.nanmax(np.abs(np.array(red_crit) / np.array(full_crit) - 1))) if full_crit else 0.0
    return ReductionReport(n_modes=red.n_modes, size=red.size, critical_speeds_full_rpm=list(full_crit),
                           critical_speeds_reduced_rpm=red_crit, max_amplitude_error=amp_err,
                           max_critical_speed_error=crit_err)
