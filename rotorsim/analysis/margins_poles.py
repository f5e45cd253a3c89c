"""The poles that seed a margins search and count in its Nyquist test, at one speed.

With every actuator command cut (``u = r``), the loop ``Lu = K P`` has the poles of the
open-loop plant ``P`` (rotor, actuators and sensors, commands zero) and of the controller
``K``.  Their lightly damped ones seed the crossover search
(:func:`rotorsim.analysis.crossovers.seed_frequencies`); their growing ones are the
generalized Nyquist criterion's ``P`` (Maciejowski, *Multivariable Feedback Design*,
1989, section 2.8): the closed loop has ``Z = P - N`` growing poles, ``N`` the
counterclockwise encirclements of 0 by ``det(I + Lu(i w))``.  A sampled controller's poles
are ``s = ln(z)/T`` with their aliases ``+ 2 pi k / T`` (its frequency response is periodic
in ``w``), its growing ones ``|z| > 1``.  With several loops, the poles of each broken loop
``L_i`` (the others closed, :func:`cut_loop_poles`) seed its own search too.
"""
from __future__ import annotations

import numpy as np

from ..plant.state_space import first_order
from .growth import growing, judge
from .stability import reduced_rotor, rotor_matrices

REDUCE_ABOVE = 60          # free DOFs beyond which the poles come from the reduced rotor (30 modes)


def plant_open_poles(plant, speed_rpm: float) -> tuple[np.ndarray, int]:
    """``(poles, n_growing)`` of the open-loop plant at one speed (every command zero; the reduced
    rotor of 30 modes and its static corrections beyond 60 free DOFs: one eigen solution per
    speed of the full model would cost more than the frequency search, and a growing pole of
    the open-loop plant (a negative stiffness, an actuator's) is a low one the reduction keeps;
    its projections' round-off is counted by the growth rule)."""
    open_plant = plant.with_loop("open")
    reduced = reduced_rotor(plant, 30) if plant.n_free > REDUCE_ABOVE else None
    (M, D, K), basis = rotor_matrices(open_plant, float(speed_rpm), reduced)
    A = first_order(open_plant, M, D, K, basis).A
    data_error = None if reduced is None else reduced.data_error(float(speed_rpm), A.shape[0])
    lam, grows = judge(A, data_error)
    return lam, int(np.sum(grows))


def controller_poles(ctrl, f_hi: float) -> tuple[np.ndarray, int]:
    """``(poles, n_growing)`` of the controller block as its frequency response sees them
    (a sampled one's aliases up to ``f_hi`` Hz)."""
    if ctrl.sampled:
        T = ctrl.sample_period
        z = (np.linalg.eigvals(ctrl.discrete[0]) if ctrl.discrete[0].size else np.zeros(0)).astype(complex)
        z = z[np.abs(z) > 1e-12]
        s = np.log(z) / T
        n_grow = int(np.sum(growing(s)))
        k = np.arange(-int(np.ceil(f_hi * T)) - 1, int(np.ceil(f_hi * T)) + 2)
        return (s[:, None] + 2j * np.pi * k[None] / T).ravel(), n_grow
    A = ctrl.core[0] if ctrl.core is not None else ctrl.A
    lam = np.linalg.eigvals(A) if A.size else np.zeros(0, complex)
    return lam, int(np.sum(growing(lam)))


def cut_loop_poles(plant, speed_rpm: float, actuator: str) -> np.ndarray:
    """The poles of the broken loop ``L_i``: every pole of the closed loop with ``actuator``'s
    command held at zero (the controller's row for it cut, every other loop closed), by
    eigenvalues; for a sampled controller those of the continuous loop it discretizes.  A delay
    added by ``margins(delay_s=...)`` is not in them (it has no state space).  Seeds only: the
    Nyquist count reads the frequency response."""
    from dataclasses import replace

    from .stability import plant_poles
    ctrl = getattr(plant.controller, "ctrl", plant.controller)      # a margins delay wrapper's own
    row = list(ctrl.outputs).index(actuator)

    def cut(*mats):
        out = [m.copy() for m in mats]
        for m in out[2:]:               # C, D, E (or Cd, Dd): the command's row
            m[row] = 0.0
        return tuple(out)
    kw = {"A": ctrl.A, "B": ctrl.B}
    kw["C"], kw["D"], kw["E"] = cut(ctrl.A, ctrl.B, ctrl.C, ctrl.D, ctrl.E)[2:]
    if ctrl.core is not None:
        kw["core"] = cut(*ctrl.core)
    if ctrl.discrete is not None:
        kw["discrete"] = cut(*ctrl.discrete)
    if ctrl.sampled:
        # seeds for the fundamental-harmonic response: the continuous loop the sampled one
        # discretizes (its s = ln(z)/T would fold the mesh's high modes into the band)
        kw.update(sample_period=None, discrete=None, delay=0.0)
    cut_plant = replace(plant, controller=replace(ctrl, **kw))
    # seeds need only be near
    reduced = reduced_rotor(plant, 30) if plant.n_free > REDUCE_ABOVE else None
    return plant_poles(cut_plant, float(speed_rpm), reduced)
