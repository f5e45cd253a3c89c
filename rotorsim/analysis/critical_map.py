"""Critical speed map: undamped synchronous critical speeds against bearing stiffness.

Every bearing gets the same isotropic stiffness ``k`` (``kxx = kyy = k``, no
cross-coupling, no damping; housings keep their own stiffness and mass).  A
forward synchronous whirl ``q = Re(Q e^{i W t})`` at ``W`` solves

    (K - W^2 (M - i G)) Q = 0,

a generalized eigenproblem for ``W^2`` whose pencil is Hermitian but, with disks
whose polar inertia exceeds their diametral one, indefinite.  Its positive
eigenvalues are the speeds where a mode crosses 1X: forward ones where ``Q``
whirls forward (``|X + iY| > |X - iY|``), backward ones otherwise, the same
crossings a Campbell diagram finds.  ``K`` is linear in ``k``, so the rotor is
assembled twice (k = 0 and k = 1) and combined.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
import scipy.linalg as sla
from scipy.sparse.linalg import LinearOperator, eigs, splu

from ..results_repr import short_repr
from ..rig.types import Coefficient, Rig
from .. import budget
from ..errors import InputError, Problem
from ..fe.assembly import RPM
from ..plant import build

DENSE_LIMIT = 400   # free DOFs up to which a dense eigensolver is used


@dataclass
class CriticalSpeedMap:
    """Forward critical speeds (rpm), (n_stiffness, count); NaN where fewer exist."""
    __repr__ = short_repr   # sizes, not arrays (print(result) stays short)


    stiffness_n_per_m: np.ndarray
    critical_speeds_rpm: np.ndarray
    rig_bearing_stiffness_n_per_m: list
    rig_bearing_criticals_rpm: np.ndarray     # (n_rig_stiffness, count), solved at those k
    rig_name: str = ""
    whirl: str = "forward"

    def to_dict(self) -> dict:
        crit = self.critical_speeds_rpm
        return {"stiffness_n_per_m": self.stiffness_n_per_m.tolist(), "whirl": self.whirl,
                "critical_speeds_rpm": [[None if np.isnan(v) else float(v) for v in crit[:, m]]
                                        for m in range(crit.shape[1])],
                "rig_bearing_stiffness_n_per_m": self.rig_bearing_stiffness_n_per_m,
                "rig_bearing_critical_speeds_rpm": [[None if np.isnan(v) else float(v) for v in row]
                                                    for row in self.rig_bearing_criticals_rpm]}

    def csv_table(self):
        """One row per stiffness; an empty cell where the rotor has fewer critical speeds
        (fewer forward 1X crossings, e.g. the conical mode of a disk with Ip > Id never
        meets the running speed): never ``nan``, as ``null`` in the JSON."""
        n = self.critical_speeds_rpm.shape[1]
        return (["stiffness_n_per_m"] + [f"critical{m + 1}_rpm" for m in range(n)],
                [[float(k)] + [None if np.isnan(v) else float(v) for v in row]
                 for k, row in zip(self.stiffness_n_per_m, self.critical_speeds_rpm)])

    def summary(self) -> str:
        k = self.stiffness_n_per_m
        lines = [f"{self.rig_name}: critical speed map, bearing stiffness {k[0]:.3g}..{k[-1]:.3g} N/m"]
        for kb, at in zip(self.rig_bearing_stiffness_n_per_m, self.rig_bearing_criticals_rpm):
            lines.append(f"  at the rig's k = {kb:.4g} N/m: "
                         + ", ".join(f"{v:.0f}" for v in at if np.isfinite(v)) + " rpm")
        return "\n".join(lines)

    def plot(self):
        from ..plots.critical_map import plot_critical_map
        return plot_critical_map(self)


def _isotropic(rig: Rig, k: float) -> Rig:
    # bearing mass stays: it belongs to the rotor's inertia, not to the varied stiffness
    # (a bearing model, a plain journal bearing say, becomes the varied linear spring)
    bearings = tuple(replace(b, type="coefficients", params={},
                             coefficients={"kxx": Coefficient(k), "kyy": Coefficient(k),
                                           **{key: c for key, c in b.coefficients.items() if key[0] == "m"}})
                     for b in rig.bearings)
    return replace(rig, bearings=bearings, actuators=(), sensors=(), controller=None)


def _criticals(K, B, count, xd, yd, forward_only):
    """1X crossing speeds (rad/s), ascending, at most ``count``: the positive eigenvalues
    W^2 of K Q = W^2 B Q, forward-whirling ones only if ``forward_only``."""
    n = K.shape[0]
    if n <= DENSE_LIMIT:
        lam, vec = sla.eig(K.toarray(), B.toarray())
    else:
        lu = splu(K.tocsc().astype(complex))
        op = LinearOperator((n, n), matvec=lambda v: lu.solve(B @ v), dtype=complex)
        v0 = np.random.default_rng(7).standard_normal(n) + 0j
        mu, vec = eigs(op, k=min(4 * count + 6, n - 2), which="LM", v0=v0, tol=1e-12)
        with np.errstate(divide="ignore"):
            lam = 1.0 / mu
    ok = np.isfinite(lam) & (np.abs(lam.imag) <= 1e-8 * np.abs(lam)) & (lam.real > 0)
    if forward_only:
        # a planar shape (no gyroscopics: x and y modes coincide) whirls both ways;
        # it counts as forward, and its twin in the other plane is dropped below
        X, Y = vec[xd], vec[yd]
        ok &= np.linalg.norm(X + 1j * Y, axis=0) >= (1 - 1e-6) * np.linalg.norm(X - 1j * Y, axis=0)
    w = np.sort(np.sqrt(lam[ok].real))
    if forward_only and w.size:
        w = w[np.r_[True, np.diff(w) > 1e-6 * w[1:]]]
    return w[:count]


def critical_speed_map(rig: Rig, stiffness_n_per_m, count: int = 4,
                       whirl: str = "forward") -> CriticalSpeedMap:
    """Synchronous critical speeds for each isotropic bearing stiffness.

    ``whirl="forward"`` (the ones an imbalance excites on an isotropic rotor) or
    ``"all"`` (backward 1X crossings too).

    Examples
    --------
    >>> import numpy as np, rotorsim                                   # doctest: +SKIP
    >>> rig = rotorsim.load_rig("rigs/friswell_5_9_1.yaml")            # doctest: +SKIP
    >>> rotorsim.critical_speed_map(rig, np.logspace(5, 9, 41)).plot() # doctest: +SKIP
    """
    if whirl not in ("forward", "all"):
        raise ValueError(f"whirl must be 'forward' or 'all', not {whirl!r}")
    ks = np.asarray(stiffness_n_per_m, float)
    budget.check_critical_map(rig, ks.size, count, source=rig.source)
    if not rig.bearings:
        raise ValueError("a critical speed map needs bearings")
    if np.any(ks <= 0) or not np.all(np.isfinite(ks)):
        raise ValueError("bearing stiffnesses must be finite and > 0")
    s0, s1 = build(_isotropic(rig, 0.0)).structure, build(_isotropic(rig, 1.0)).structure
    m = s0.mats
    if m.mass_varies or not m.mass_symmetric():
        raise InputError([Problem("bearings", "m..", "bearing mass coefficients that are constant and "
                                  "symmetric (mxy = myx) for a critical speed map (an undamped Hermitian pencil)",
                                  rig.source)])
    K0 = m.to_sparse(m.K)
    dK = s1.mats.to_sparse(s1.mats.K) - K0
    B = (m.to_sparse(m.M) - 1j * m.to_sparse(m.G)).tocsc()
    xd, yd = s0.pairs()

    def solve(stiffnesses):
        out = np.full((len(stiffnesses), count), np.nan)
        for i, k in enumerate(stiffnesses):
            w = _criticals((K0 + k * dK).tocsc(), B, count, xd, yd, whirl == "forward")
            out[i, :w.size] = w / RPM
        return out

    rig_k = sorted({float(b.coefficient(key).at(0.0)) for b in rig.bearings for key in ("kxx", "kyy")
                    if b.coefficient(key).at(0.0) > 0})
    return CriticalSpeedMap(stiffness_n_per_m=ks, critical_speeds_rpm=solve(ks),
                            rig_bearing_stiffness_n_per_m=rig_k, rig_bearing_criticals_rpm=solve(rig_k),
                            rig_name=rig.name, whirl=whirl)
