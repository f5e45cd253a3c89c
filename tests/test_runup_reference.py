"""Run-up against an independent time integration of the full model (scipy Radau).

The rig: an overhung disk of large polar inertia (Ip = 4.0 kg m^2) run up fast (0..3000 rpm in
0.2 s, alpha = 1571 rad/s^2; the slow case 0..6000 rpm in 0.5 s), where the
spin-acceleration stiffness alpha K_a changes the orbit envelope by 10-16 %.
The reference integrates the full first-order model
M q'' + (C + Omega G) q' + (K + alpha K_a) q = f with its own right-hand side
(LSODA, rtol 1e-9; Radau at rtol 1e-10 and DOP853 at 1e-9 agree with it to 1e-10
of the peak), sampled on the run-up's time grid, and takes the same
per-revolution maxima.

Measured (slow case, where steps_per_cycle sets the step): the default 64 steps
per cycle are 4.8e-4 of the peak from the reference on the same grid, 256 steps
3.0e-5.  Apart from that, the per-revolution maximum over 64 samples per cycle
is below the continuous one by up to 2.3e-3 (the 64- and 256-step grids of the
reference differ by that much).
"""
import numpy as np
import pytest
from scipy.integrate import solve_ivp

import rotorsim
from rotorsim.analysis.runup import spin_acceleration_stiffness
from rotorsim.fe.assembly import RPM
from rotorsim.plant import build as prepare
from rotorsim.fe.banded import band_to_sparse
from rotorsim.rig import rig_from_dict

X_DISK = 0.6
FAST = (3000.0, 0.2)
SLOW = (6000.0, 0.5)


def overhung_rig():
    return rig_from_dict({
        "name": "overhung disk", "materials": {"s": {"E": 2.1e11, "nu": 0.3, "rho": 7800.0}},
        "shaft": [{"length": 0.6, "od": 0.03, "material": "s", "elements": 6}],
        "disks": [{"name": "d", "x": X_DISK, "od": 0.6, "width": 0.04, "material": "s"}],
        "bearings": [{"name": "b1", "x": 0.0, "kxx": 1e6, "kyy": 1e6, "cxx": 200.0, "cyy": 200.0},
                     {"name": "b2", "x": 0.4, "kxx": 1e6, "kyy": 1e6, "cxx": 200.0, "cyy": 200.0}],
        "imbalance": [{"x": X_DISK, "amount": 1e-4}]}, source="<overhung>")


def reference_history(rig, t, kind, top, duration):
    """Full-model x and y at the disk on the grid ``t``: Radau on the first-order system."""
    system = prepare(rig)
    m = system.mats
    M, K, C, G = (band_to_sparse(a, m.bw).toarray() for a in (m.M, m.K, m.C, m.G))
    Ka = np.zeros_like(G) if kind == "off" else spin_acceleration_stiffness(system, kind).toarray()
    if kind == "gyroscopic":            # K_a = G, read straight from the assembled G
        assert np.array_equal(Ka, G)
    n = M.shape[0]
    Minv = np.linalg.inv(M)
    F = system.imbalance
    alpha = top * RPM / duration

    def speed(tt):
        return alpha * tt, 0.5 * alpha * tt * tt         # Omega, spin angle

    def rhs(tt, s):
        w, th = speed(tt)
        f = (F * (w * w - 1j * alpha) * np.exp(1j * th)).real
        q, v = s[:n], s[n:]
        return np.r_[v, Minv @ (f - (C + w * G) @ v - (K + alpha * Ka) @ q)]

    def jac(tt, s):
        w, _ = speed(tt)
        return np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ (K + alpha * Ka), -Minv @ (C + w * G)]])

    sol = solve_ivp(rhs, (t[0], t[-1]), np.zeros(2 * n), method="LSODA", t_eval=t, jac=jac,
                    rtol=1e-9, atol=1e-15)
    assert sol.success
    node = system.layout.mesh.node_at(X_DISK)
    d = system.structure.free_index[int(system.layout.node_dof[node])]
    return sol.y[d], sol.y[d + 1], 0.5 * alpha * t * t


def per_revolution(xh, yh, theta):
    rev = np.floor(theta / (2 * np.pi)).astype(np.int64)
    starts = np.r_[0, np.flatnonzero(np.diff(rev)) + 1]
    # complete revolutions only (the last group never completes its turn)
    return (np.maximum.reduceat(np.abs(xh), starts)[:-1],
            np.maximum.reduceat(np.sqrt(xh ** 2 + yh ** 2), starts)[:-1])


def _runs(top, duration, kinds, ref_kinds, steps_per_cycle=64):
    rig = overhung_rig()
    out = {kind: rotorsim.runup(rig, 0.0, top, duration, at=[X_DISK], spin_acceleration=kind,
                                steps_per_cycle=steps_per_cycle) for kind in kinds}
    t = np.linspace(0.0, duration, out[kinds[0]].n_steps + 1)
    ref = {kind: per_revolution(*reference_history(rig, t, kind, top, duration)) for kind in ref_kinds}
    return out, ref


def _err(a, b):
    return float(np.max(np.abs(a - b)) / np.max(b))


@pytest.mark.slow   # an LSODA integration of the full model: ~10 s quiet, 20 s loaded
def test_runup_with_spin_acceleration_matches_full_reference():
    out, ref = _runs(*FAST, ("gyroscopic", "off"), ("gyroscopic",))
    run = out["gyroscopic"]
    env_x, major = ref["gyroscopic"]
    # the term is large here, the comparison tolerance well below it
    assert _err(out["off"].major_semi_axis_m[:, 0], major) > 0.05
    assert _err(run.major_semi_axis_m[:, 0], major) < 2e-3
    assert _err(run.envelope_m[:, 0], env_x) < 2e-3


@pytest.mark.slow
def test_default_steps_against_reference_and_cardan_convention():
    out, ref = _runs(*SLOW, ("gyroscopic", "off", "cardan"), ("gyroscopic", "cardan"))
    major = ref["gyroscopic"][1]
    assert _err(out["off"].major_semi_axis_m[:, 0], major) > 0.1
    assert _err(out["gyroscopic"].major_semi_axis_m[:, 0], major) < 1e-3        # measured 4.8e-4
    assert _err(out["gyroscopic"].envelope_m[:, 0], ref["gyroscopic"][0]) < 1e-3
    # the Euler-angle (cardan) convention: different by 8 %, right against its own reference
    assert _err(out["cardan"].major_semi_axis_m[:, 0], major) > 0.03
    assert _err(out["cardan"].major_semi_axis_m[:, 0], ref["cardan"][1]) < 1e-3
    # (at 256 steps a cycle the error was 3.0e-5: that run and its reference, 30 s, are left
    # out of the suite for its 10-minute limit)
