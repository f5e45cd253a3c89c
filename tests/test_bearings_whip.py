"""Oil whip of a rigid rotor on two short plain journal bearings: the onset rotorsim
finds (FE rotor, bearing loads from its statics, coefficient tables from the closed
form) against an independent 4-DOF rigid-rotor eigenvalue computation with
coefficients from the integrated short-bearing film (tests/film_helpers.py)."""
import numpy as np
import pytest
from scipy.optimize import brentq

import rotorsim
from rotorsim.rig import load_rig

from film_helpers import short_coefficients

G = 9.80665
RIG = "rigs/jeffcott_plain_journal.yaml"


def rigid_rotor_growth(speed_rpm):
    """Largest real part of the 4-DOF rigid rotor (u, v, theta, psi) at ``speed_rpm``."""
    omega = speed_rpm * 2 * np.pi / 60
    r, length, rho = 0.025, 0.4, 1000.0        # the rig's shaft (a rigid link) and disk
    ms = rho * np.pi * r ** 2 * length
    m = 20.0 + ms
    Id = 0.06 + ms * (length ** 2 / 12 + r ** 2 / 4)
    Ip = 0.1 + ms * r ** 2 / 2
    K, C, _ = short_coefficients(0.02, 0.015, 0.025, 8.0e-5, omega, m * G / 2)
    M = np.diag([m, m, Id, Id])
    Kt, Ct = np.zeros((4, 4)), np.zeros((4, 4))
    for z in (-0.2, 0.2):    # bearing motion (u + z psi, v - z theta); force -(K d + C d')
        T = np.array([[1, 0, 0, z], [0, 1, -z, 0]], float)
        # force on the rotor -K T q acts at z: on u, v directly, moments M_x = -z F_y, M_y = z F_x
        Kt += T.T @ K @ T
        Ct += T.T @ C @ T
    Gy = np.zeros((4, 4))
    Gy[2, 3], Gy[3, 2] = Ip * omega, -Ip * omega     # Id th'' + Ip W psi' = Mx, Id psi'' - Ip W th' = My
    A = np.block([[np.zeros((4, 4)), np.eye(4)], [-np.linalg.solve(M, Kt), -np.linalg.solve(M, Ct + Gy)]])
    return np.linalg.eigvals(A).real.max()


def independent_onset():
    speeds = np.linspace(1000, 12000, 45)
    growth = [rigid_rotor_growth(s) for s in speeds]
    k = next(i for i, g in enumerate(growth) if g > 0)
    return brentq(rigid_rotor_growth, speeds[k - 1], speeds[k], xtol=1e-6)


def test_whip_onset_against_the_rigid_rotor():
    onset = independent_onset()
    plant = rotorsim.build(load_rig(RIG))
    result = rotorsim.stability(plant, np.linspace(500, 12000, 47))
    assert len(result.unstable_ranges) == 1
    found = result.unstable_ranges[0][0]
    assert found == pytest.approx(onset, rel=0.01)
    # past the onset the least damped mode whirls at about half the spin speed (oil whirl)
    k = int(np.searchsorted(result.speed_rpm, found))
    assert result.damping_ratio[k] < 0
    assert 0.4 < result.frequency_hz[k] * 60 / result.speed_rpm[k] < 0.55


def test_bearing_loads_are_half_the_weight():
    plant = rotorsim.build(load_rig(RIG))
    ms = 1000.0 * np.pi * 0.025 ** 2 * 0.4
    for e in plant.structure.elements:
        if getattr(e, "name", None) in ("b1", "b2"):
            assert e.model.states[0].load == pytest.approx([0.0, -(20.0 + ms) * G / 2], rel=1e-9, abs=1e-9)
