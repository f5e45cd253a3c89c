"""Closed-loop stability over speed: eigenvalues of rotor + actuators + loops."""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .. import budget
from ..fe.banded import band_to_sparse
from ..intervals import runs_where
from ..plant import as_plant
from ..plant.digital import sampled_poles
from ..plant.state_space import first_order
from ..results_repr import short_repr
from .eigen import system_at
from .growth import damping_ratios, growth_excess, judge, judge_sampled
from .reduction import reduce_rotor

FULL_LIMIT = 400   # free DOFs up to which the full model is used


def unstable_subject(plant) -> str:
    """What an instability warning is about: the bare rotor, or the loop with its actuators."""
    if not plant.actuators:
        return "the rotor"
    # with the loop open it is the rotor and its passive actuators, not a "closed loop (AVC off)"
    return "the closed loop (AVC on)" if plant.closed else "the rotor with its actuators (AVC off, zero command)"


def rotor_matrices(plant, speed_rpm, reduced=None, added_stiffness=None):
    """``((M, D, K), basis)`` of the rotor at one speed: dense full-model matrices with no
    basis, or ``reduced``'s with its Ritz basis.  ``added_stiffness``: a free-DOF
    stiffness added to K (projected on the basis), e.g. level I's cross-coupling."""
    if reduced is None:
        M, D, K = (band_to_sparse(a, plant.mats.bw).toarray() for a in system_at(plant.mats, speed_rpm))
        basis = None
    else:
        (M, D, K), basis = reduced.matrices_at(speed_rpm), reduced.T
    if added_stiffness is not None:
        K = K + (added_stiffness if basis is None else basis.T @ added_stiffness @ basis)
    return (M, D, K), basis


def plant_poles(plant, speed_rpm, reduced=None, added_stiffness=None) -> np.ndarray:
    """Every eigenvalue of the plant's first-order state space at one speed (loop as the
    plant says; full model, or ``reduced``).  A sampled controller (``sample_rate_hz``):
    the exact ZOH discretization of the loop, its eigenvalues as ``s = ln(z)/T``
    (:mod:`rotorsim.plant.digital`)."""
    (M, D, K), basis = rotor_matrices(plant, speed_rpm, reduced, added_stiffness)
    if plant.closed and plant.controller.sampled:
        return sampled_poles(plant, M, D, K, basis)
    return first_order(plant, M, D, K, basis).poles()


def plant_growing(plant, speed_rpm, reduced=None, added_stiffness=None) -> tuple[np.ndarray, np.ndarray]:
    """``(poles, growing mask)`` at one speed by the one rule (:func:`rotorsim.analysis.growth.judge`),
    counting a reduced model's projection round-off (:meth:`ReducedRotor.data_error`);
    ``added_stiffness`` as in :func:`rotor_matrices`."""
    (M, D, K), basis = rotor_matrices(plant, speed_rpm, reduced, added_stiffness)
    if plant.closed and plant.controller.sampled:
        from ..plant.digital import sampled_closed_loop
        return judge_sampled(sampled_closed_loop(plant, M, D, K, basis)[0], plant.controller.sample_period)
    A = first_order(plant, M, D, K, basis).A
    return judge(A, None if reduced is None else reduced.data_error(speed_rpm, A.shape[0]))


def least_stable_poles(plant, speeds_rpm, n_modes: int | None = None):
    """The plant's poles at each speed, with the reduced model beyond ``FULL_LIMIT`` free DOFs."""
    reduced = None
    if n_modes is not None or plant.n_free > FULL_LIMIT:
        reduced = reduced_rotor(plant, n_modes or 30)
    return [plant_poles(plant, s, reduced) for s in np.atleast_1d(speeds_rpm)]


def reduced_rotor(plant, n_modes: int):
    """The plant's reduced rotor at rest with ``n_modes`` modes, made once per plant."""
    key = ("reduced_rotor", n_modes)
    if key not in plant.derived:
        plant.derived[key] = reduce_rotor(plant, n_modes=n_modes)
    return plant.derived[key]


@dataclass
class StabilityResult:
    __repr__ = short_repr   # sizes, not arrays (print(result) stays short)
    speed_rpm: np.ndarray
    frequency_hz: np.ndarray     # of the least-damped mode at each speed
    damping_ratio: np.ndarray
    max_real_part: np.ndarray    # 1/s, largest real part of any pole
    unstable_ranges: list = field(default_factory=list)
    avc: bool = True
    model: str = "full"
    rig_name: str = ""
    has_controller: bool = True

    @property
    def title(self) -> str:
        """What was analysed: the closed loop (AVC on or off) or a rotor with no controller."""
        if not self.has_controller:
            return f"{self.rig_name}: stability (no controller)"
        return f"{self.rig_name}: closed-loop stability (AVC {'on' if self.avc else 'off'})"

    @property
    def stable(self) -> bool:
        return not self.unstable_ranges

    def to_dict(self) -> dict:
        return {"speed_rpm": self.speed_rpm.tolist(), "avc": "on" if self.avc else "off",
                "model": self.model, "stable": self.stable,
                "least_damped": {"frequency_hz": self.frequency_hz.tolist(),
                                 "damping_ratio": self.damping_ratio.tolist()},
                "max_real_part_per_s": self.max_real_part.tolist(),
                "unstable_ranges_rpm": [list(r) for r in self.unstable_ranges],
                "min_damping_ratio": float(np.min(self.damping_ratio))}

    def csv_table(self):
        return (["speed_rpm", "least_damped_frequency_hz", "least_damped_damping_ratio", "max_real_part_per_s"],
                [[float(s), float(f), float(z), float(r)] for s, f, z, r in
                 zip(self.speed_rpm, self.frequency_hz, self.damping_ratio, self.max_real_part)])

    def summary(self) -> str:
        k = int(np.argmin(self.damping_ratio))
        lines = [f"{self.title}, {self.model} model, {self.speed_rpm[0]:g}..{self.speed_rpm[-1]:g} rpm",
                 f"  least damped: zeta {self.damping_ratio[k]:.5f} at {self.frequency_hz[k]:.2f} Hz, "
                 f"{self.speed_rpm[k]:g} rpm"]
        if self.stable:
            lines.append("  stable over the whole range")
        for a, b in self.unstable_ranges:
            lines.append(f"  UNSTABLE from {a:g} to {b:g} rpm")
        return "\n".join(lines)

    def plot(self):
        from ..plots.stability import plot_stability
        return plot_stability(self)


def stability(rig, speeds_rpm, avc: bool | None = None, n_modes: int | None = None,
              max_frequency_hz: float | None = None, loop: str | None = None) -> StabilityResult:
    """Least-damped closed-loop mode at each speed, and the unstable speed ranges.

    The full model is used up to ``FULL_LIMIT`` free DOFs, else (or when
    ``n_modes`` is given) the reduced rotor of :mod:`rotorsim.analysis.reduction`.
    A pole counts as unstable by the rule of :mod:`rotorsim.analysis.growth` (its real
    part above 1e-9 of its magnitude and above its eigenvalue error bound).
    ``max_frequency_hz`` limits the least-damped search to poles up to that
    frequency (the shaft carries no structural damping, so its high modes are
    undamped and would otherwise always be "least damped"); instability is
    always judged on every pole.  Damping ratios within 1e-9 of zero read as 0.
    ``loop`` ``"closed"`` closes the loops (a controller needed), ``"open"`` leaves the
    actuators attached with zero command; ``avc`` True/False is the same switch under its older
    name (kept as an alias); neither: closed when the rig has a controller.
    """
    plant = as_plant(rig, avc, loop)
    budget.check_stability(plant, np.size(speeds_rpm), n_modes, source=plant.source)
    reduced = None
    if n_modes is not None or plant.n_free > FULL_LIMIT:
        reduced = reduced_rotor(plant, n_modes or 30)
    speeds = np.asarray(speeds_rpm, float)
    f, z, mr = (np.zeros(speeds.size) for _ in range(3))
    excess = np.zeros(speeds.size)
    for k, s in enumerate(speeds):
        lam, grows = plant_growing(plant, s, reduced)
        zeta = damping_ratios(lam, grows)
        excess[k] = growth_excess(lam, grows)
        band = np.ones(lam.size, bool) if max_frequency_hz is None else \
            np.abs(lam.imag) <= 2 * np.pi * max_frequency_hz
        j = int(np.flatnonzero(band)[np.argmin(zeta[band])]) if np.any(band) else int(np.argmin(zeta))
        f[k], z[k], mr[k] = abs(lam[j].imag) / (2 * np.pi), zeta[j], np.max(lam.real)
    return StabilityResult(speed_rpm=speeds, frequency_hz=f, damping_ratio=z, max_real_part=mr,
                           unstable_ranges=refine_ranges(plant, speeds, excess, reduced), avc=plant.closed,
                           model="full" if reduced is None else f"reduced ({reduced.size} coordinates)",
                           rig_name=plant.name, has_controller=plant.controller is not None)


def is_unstable(plant, speed_rpm: float, reduced=None) -> bool:
    """A growing pole (:mod:`rotorsim.analysis.growth`, the rule of :func:`stability`)."""
    return bool(np.any(plant_growing(plant, speed_rpm, reduced)[1]))


def refine_ranges(plant, speeds, excess, reduced=None, tol_rpm: float = 0.1) -> list:
    """Unstable speed ranges with each end inside the grid found to ``tol_rpm``:
    ``(onset, end)``, the onset the lowest speed found unstable, the end the highest
    (within ``tol_rpm`` of the true boundaries); an end at the grid's edge stays there.
    ``excess``: :func:`~rotorsim.analysis.growth.growth_excess` at each speed (> 0: unstable)."""
    speeds = np.asarray(speeds, float)
    excess = np.asarray(excess, float)
    out = []
    for a, b in runs_where(np.arange(speeds.size), excess > 0):
        a, b = int(a), int(b)
        lo = speeds[a] if a == 0 else _boundary(plant, (speeds[a - 1], excess[a - 1]), (speeds[a], excess[a]),
                                                reduced, tol_rpm)
        hi = speeds[b] if b == speeds.size - 1 else \
            _boundary(plant, (speeds[b + 1], excess[b + 1]), (speeds[b], excess[b]), reduced, tol_rpm)
        out.append((float(lo), float(hi)))
    return out


def _boundary(plant, stable, unstable, reduced, tol_rpm) -> float:
    """The unstable end of a bracket ``(speed, excess)`` of a stable and an unstable speed,
    within ``tol_rpm`` of the boundary.  A pole's real part is smooth in speed, so Brent's
    method on the growth excess finds the crossing to tol/4 in a few eigen solutions
    (bisection takes log2(step / tol), 13 for a 650 rpm step); the point tol/2 past it on
    the unstable side is then checked (brentq keeps a sign change within tol/4 of its
    root), and a bracket with more than one crossing there falls back to bisection, so
    the answer is always a speed found unstable."""
    from scipy.optimize import brentq
    (s, fs), (u, fu) = (tuple(map(float, stable)), tuple(map(float, unstable)))

    def excess(m):
        return growth_excess(*plant_growing(plant, m, reduced))

    if abs(u - s) > tol_rpm and np.isfinite(fs) and np.isfinite(fu):
        root = brentq(lambda m: (excess(m) if m not in (s, u) else (fs if m == s else fu)) or -1e-300,
                      s, u, xtol=0.25 * tol_rpm)
        past = root + 0.5 * tol_rpm * np.sign(u - s)
        if (past - s) * (u - past) > 0:            # inside the bracket
            # brentq keeps a sign change within tol/4 of its root: past it by tol/2 and
            # unstable is within tol of a boundary
            if excess(past) > 0:
                return float(past)
            s = past
    while abs(u - s) > tol_rpm:
        m = 0.5 * (s + u)
        if excess(m) > 0:
            u = m
        else:
            s = m
    return u


def unstable_ranges(plant, lo_rpm: float, hi_rpm: float, points: int = 61, n_modes: int | None = None) -> list:
    """The ranges :func:`stability` names over ``lo..hi`` (``points`` speeds, onsets bisected)."""
    reduced = None
    if n_modes is not None or plant.n_free > FULL_LIMIT:
        reduced = reduced_rotor(plant, n_modes or 30)
    speeds = np.linspace(lo_rpm, hi_rpm, points)
    return refine_ranges(plant, speeds, [growth_excess(*plant_growing(plant, s, reduced)) for s in speeds], reduced)


def describe_ranges(ranges) -> str:
    """``4750.3..6000, 8000..9000`` (rpm) for a warning."""
    return ", ".join(f"{a:.1f}..{b:.1f}" for a, b in ranges)
