"""The poles that seed a margins search and count in its Nyquist test, at one speed.

With every actuator command cut (``u = r``), the loop ``Lu = K P`` has the poles of the
open-loop plant ``P`` (rotor, actuators and sensors, commands zero) and of the controller
``K``.  Their lightly damped ones seed the crossover search
(:func:`rotorsim.analysis.crossovers.seed_frequencies`); their growing ones are the
generalized Nyquist criterion's ``P`` (Maciejowski, *Multivariable Feedback Design*,
1989, section 2.8): the closed loop has ``Z = P - N`` growing poles, ``N`` the
counterclockwise encirclements of 0 by ``det(I + Lu(i w))``.  A sampled controller's poles
are ``s = ln(z)/T`` with their aliases ``+ 2 pi k / T`` (its frequency response is periodic
in ``w``), its growing ones ``|z| > 1``.
"""
from __future__ import annotations

import numpy as np

from ..plant.state_space import first_order
from .growth import growing, judge
from .stability import FULL_LIMIT, reduced_rotor, rotor_matrices


def plant_open_poles(plant, speed_rpm: float) -> tuple[np.ndarray, int]:
    """``(poles, n_growing)`` of the open-loop plant at one speed (every command zero;
    the reduced rotor of 30 modes beyond ``FULL_LIMIT`` free DOFs)."""
    open_plant = plant.with_loop("open")
    reduced = reduced_rotor(plant, 30) if plant.n_free > FULL_LIMIT else None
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
