"""Run-up of a rotor whose bearing coefficients are steep speed tables.

Before the fix the run-up froze the system matrix per band (1 % of the top speed wide) and
carried the bearing coefficients' change across the band explicitly.  The rigid-shaft rigs
here have lightly damped shaft modes near 5.9e6 rad/s, far beyond the step (h |lambda| ~ 690),
where the trapezoid leaves almost no damping margin; the explicit change of the films'
coefficients over a band (~7 %) pushed them outside the unit circle: over one band of 182
steps at 540-700 rpm the old recurrence grew by 440-5300 while the frozen models decay
(0.996), and the run-up of rigs/jeffcott_plain_journal.yaml from 500 rpm stopped as diverged
at 1041 rpm (this file's steep rig, the same coefficients as tables: at 1051 rpm).  The
coefficients are now taken implicitly at each step's own speed
(rotorsim/fe/transient_tables.py).

The reference is independent of the run-up code: the full (unreduced) model
M q'' + (C(W) + W G) q' + (K(W) + alpha G) q = Re[F (W^2 - i alpha) e^{i theta}], the
bearing coefficients interpolated (np.interp) at the instantaneous speed W(t) and put at the
bearing DOFs by this file, integrated by scipy's Radau (stiff, implicit, exact Jacobian;
rtol 1e-6, and 1e-7 agrees with it to 1e-8 of the envelope), sampled on the run-up's grid,
per-revolution maxima taken the same way.  Measured over its first 0.3 s (500..1550 rpm,
the steep part of the tables, where the old run-up diverged): the envelope within 2.3e-6 of
its peak, the orbit's major semi-axis within 4.2e-6 (asserted: 1e-4).
"""
import warnings

import numpy as np
from scipy.integrate import solve_ivp

import rotorsim
from rotorsim.fe.assembly import RPM
from rotorsim.fe.banded import band_to_sparse
from rotorsim.plant import build as prepare
from rotorsim.rig import rig_from_dict

X_DISK = 0.2
# the shipped rig's run-up: its bands and step as there
START, TOP, DURATION = 500.0, 7500.0, 2.0     # whirl sets in at 7876 rpm
T_COMPARE = 0.3     # s: the reference covers 500..1550 rpm, the steep part of the tables
# short (Ocvirk) plain-journal coefficients of rigs/jeffcott_plain_journal.yaml's bearings at
# these speeds (rotorsim bearing; 1e6 N/m, 1e6 N s/m): stiff (1e7 N/m) and steep at low speed
TABLE_RPM = [500.0, 600.0, 750.0, 1000.0, 1250.0, 2000.0, 4000.0, 8000.0]
FILM = {"kxx": [2.319, 2.342, 2.377, 2.425, 2.467, 2.570, 2.755, 2.957],
        "kxy": [-1.028, -0.918, -0.754, -0.550, -0.382, 0.014, 0.788, 2.029],
        "kyx": [-7.147, -6.921, -6.583, -6.229, -5.981, -5.537, -5.117, -5.164],
        "kyy": [13.174, 12.152, 10.620, 9.096, 8.055, 6.209, 4.190, 2.848],
        "cxx": [0.025, 0.023, 0.019, 0.016, 0.014, 0.011, 0.008, 0.006],
        "cxy": [-0.046, -0.040, -0.031, -0.024, -0.019, -0.013, -0.007, -0.004],
        "cyx": [-0.046, -0.040, -0.031, -0.024, -0.019, -0.013, -0.007, -0.004],
        "cyy": [0.209, 0.177, 0.129, 0.092, 0.071, 0.042, 0.020, 0.011]}


def steep_rig():
    film = {key: {"speed_rpm": TABLE_RPM, "value": [1e6 * v for v in values]} for key, values in FILM.items()}
    return rig_from_dict({
        "name": "steep film tables", "materials": {"rigid": {"E": 2.1e13, "nu": 0.3, "rho": 1000.0}},
        "shaft": [{"length": 0.4, "od": 0.05, "material": "rigid", "elements": 4}],
        "disks": [{"name": "d", "x": X_DISK, "mass": 20.0, "Ip": 0.1, "Id": 0.06}],
        "bearings": [{"name": "b1", "x": 0.0, **film}, {"name": "b2", "x": 0.4, **film}],
        "imbalance": [{"x": X_DISK, "amount": 1e-5}]}, source="<steep tables>")


def reference_history(rig, t):
    """Full-model x and y at the disk on the grid ``t`` (Radau), coefficients at W(t)."""
    system = prepare(rig)
    m = system.mats
    M, K0, C0, G = (band_to_sparse(a, m.bw).toarray() for a in (m.M, m.K, m.C, m.G))
    n = M.shape[0]
    free, layout = system.structure.free_index, system.layout

    def dofs(x):
        d = int(layout.node_dof[layout.mesh.node_at(x)])
        return free[d], free[d + 1]

    bearings = [dofs(0.0), dofs(0.4)]

    def KC(rpm):
        v = {key: 1e6 * np.interp(rpm, TABLE_RPM, values) for key, values in FILM.items()}
        K, C = K0.copy(), C0.copy()
        for ix, iy in bearings:
            for X, kind in ((K, "k"), (C, "c")):
                X[np.ix_([ix, iy], [ix, iy])] += [[v[kind + "xx"], v[kind + "xy"]], [v[kind + "yx"], v[kind + "yy"]]]
        return K, C

    # the reference's own assembly of the coefficients is the model's (checked off the table points)
    for rpm in (550.0, 1100.0, 2300.0):
        K, C = (band_to_sparse(a, m.bw).toarray() for a in m.stiffness_damping_at(rpm))
        assert np.allclose(KC(rpm)[0], K, rtol=1e-12, atol=0) and np.allclose(KC(rpm)[1], C, rtol=1e-12, atol=0)
    Minv = np.linalg.inv(M)
    F = system.imbalance
    alpha = (TOP - START) * RPM / DURATION
    w0 = START * RPM

    def parts(tt):
        w = w0 + alpha * tt
        K, C = KC(w / RPM)
        return w, w0 * tt + 0.5 * alpha * tt * tt, K + alpha * G, C + w * G

    def rhs(tt, s):
        w, th, Kt, Ct = parts(tt)
        f = (F * (w * w - 1j * alpha) * np.exp(1j * th)).real
        return np.r_[s[n:], Minv @ (f - Ct @ s[n:] - Kt @ s[:n])]

    def jac(tt, s):
        _, _, Kt, Ct = parts(tt)
        return np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ Kt, -Minv @ Ct]])

    sol = solve_ivp(rhs, (t[0], t[-1]), np.zeros(2 * n), method="Radau", t_eval=t, jac=jac,
                    rtol=1e-6, atol=1e-15)
    assert sol.success
    d = dofs(X_DISK)[0]
    return sol.y[d], sol.y[d + 1], w0 * t + 0.5 * alpha * t * t


def per_revolution(xh, yh, theta):
    rev = np.floor(theta / (2 * np.pi)).astype(np.int64)
    starts = np.r_[0, np.flatnonzero(np.diff(rev)) + 1]
    return (np.maximum.reduceat(np.abs(xh), starts)[:-1],
            np.maximum.reduceat(np.sqrt(xh ** 2 + yh ** 2), starts)[:-1])


def test_steep_tables_runup_matches_full_reference():
    rig = steep_rig()
    # a stiff film: the fastest pole is far beyond the step's reach (h |lambda| >> 1)
    with warnings.catch_warnings():
        warnings.simplefilter("error")       # neither diverged nor reported unstable
        run = rotorsim.runup(rig, START, TOP, DURATION, at=[X_DISK])
    assert run.divergence is None
    t = np.linspace(0.0, DURATION, run.n_steps + 1)
    env_x, major = per_revolution(*reference_history(rig, t[t <= T_COMPARE]))
    k = env_x.size      # the reference's complete revolutions: the run-up's first k
    assert k >= 4 and run.time_s[k - 1] < T_COMPARE
    err_env = np.max(np.abs(run.envelope_m[:k, 0] - env_x)) / np.max(env_x)
    err_major = np.max(np.abs(run.major_semi_axis_m[:k, 0] - major)) / np.max(major)
    assert err_env < 1e-4 and err_major < 1e-4, (err_env, err_major)


def test_steep_tables_numpy_kernel_agrees():
    rig = steep_rig()
    a = rotorsim.runup(rig, START, 1000.0, 0.1, at=[X_DISK])
    b = rotorsim.runup(rig, START, 1000.0, 0.1, at=[X_DISK], kernel="numpy")
    assert np.allclose(a.envelope_m, b.envelope_m, rtol=1e-9, atol=1e-15)


def test_shipped_plain_journal_rig_runs_up_from_500_rpm():
    # the run-up that stopped as diverged at 1041 rpm (growing since 668 rpm) before the fix
    rig = rotorsim.load_rig("rigs/jeffcott_plain_journal.yaml")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        run = rotorsim.runup(rig, 500.0, 8000.0, 2.0)
    assert run.divergence is None and run.speed_rpm[-1] > 7900
    steady = rotorsim.sweep(rig, run.speed_rpm, refine=False)
    node = int(np.argmin(np.abs(steady.node_positions - 0.2)))
    ratio = run.major_semi_axis_m[:, 0] / steady.major_semi_axis[:, node]
    # past the start's transient (0.2 s), this slow a ramp's orbit is the steady one
    # (measured: within 1.1 %)
    late = run.time_s > 0.2
    assert np.all(np.abs(ratio[late] - 1) < 0.03), ratio
