"""The run-up's spin-acceleration term: its forms from the Lagrangian, and ROSS's, independently.

1. The derivation of docs/runup.md, redone symbolically (sympy): a rigid disk (Id, Ip) tilted by
   small Cardan angles, its kinetic energy from the angular velocity of the rotation matrices,
   and Lagrange's equations with the drive prescribing one rotation (a constraint with a
   multiplier: the drive torque).  Each prescription's Omega' stiffness is compared with the
   disk's block of rotorsim's form.
2. ROSS 2.3's Ksdt, typed here from ROSS's element matrices (ross/shaft_element.py
   ShaftElement.Kst: rho Ie / (15 L) times the pattern below, rows x and beta; ross/disk_element.py
   DiskElement.Kdt: Ip at (beta, alpha)), mapped to rotorsim's node DOFs (ROSS x, y, alpha, beta
   = u, v, rot_x, rot_y: ROSS's G and rotorsim's agree under it) and assembled by this test.
3. The run-up with ``spin_acceleration="ross"`` against this test's own integration (scipy LSODA)
   of the full dense model M q'' + (C + Omega G) q' + (K + Omega' Ksdt) q = F with that Ksdt:
   no rotorsim run-up code and no rotorsim spin-acceleration matrix in the reference.
"""
import numpy as np
import pytest

import rotorsim
from rotorsim.analysis.runup import spin_acceleration_stiffness
from rotorsim.fe.assembly import RPM
from rotorsim.fe.banded import band_to_sparse
from rotorsim.plant import build
from rotorsim.rig import rig_from_dict

from test_runup_reference import SLOW, X_DISK, overhung_rig, per_revolution


def _lagrange_disk(order: str, rate: str):
    """(K, G) coefficients of the linearized rot_x, rot_y equations for one drive prescription.

    ``order``: "xy" (rotations about x, then y, then the spin) or "yx"; ``rate``: what the drive
    holds at Omega(t): "phi" (the spin Cardan angle's rate), "z" (the rate about the fixed bearing
    axis) or "body" (the rate about the disk's own axis).  K multiplies Omega', G Omega."""
    s = pytest.importorskip("sympy")
    eps, Id, Ip, W, Wd, lam = s.symbols("epsilon I_d I_p Omega Omegadot lam")
    a, b, ad, bd, add, bdd, ph, phd, phdd = s.symbols("a b ad bd add bdd ph phd phdd")

    def trunc(e, n):
        e = s.expand(e)
        return sum(e.coeff(eps, k) * eps ** k for k in range(n + 1))

    def rot(axis, x):            # small rotation, to second order
        c, sn = 1 - x ** 2 / 2, x
        return {"x": s.Matrix([[1, 0, 0], [0, c, -sn], [0, sn, c]]),
                "y": s.Matrix([[c, 0, sn], [0, 1, 0], [-sn, 0, c]])}[axis]

    unit = {"x": s.Matrix([1, 0, 0]), "y": s.Matrix([0, 1, 0]), "z": s.Matrix([0, 0, 1])}
    tilt = {"x": (eps * a, eps * ad), "y": (eps * b, eps * bd)}
    first, second = order[0], order[1]
    R1, R2 = rot(first, tilt[first][0]), rot(second, tilt[second][0])
    # space-frame angular velocity: each rotation's rate about its axis as carried by the previous ones
    w_space = tilt[first][1] * unit[first] + R1 * (tilt[second][1] * unit[second]) + R1 * R2 * (phd * unit["z"])
    w_body = ((R1 * R2).T * w_space).applyfunc(lambda x: trunc(x, 2))     # the spin leaves T unchanged
    w_space = w_space.applyfunc(lambda x: trunc(x, 2))
    T = trunc(Id / 2 * (w_body[0] ** 2 + w_body[1] ** 2) + Ip / 2 * w_body[2] ** 2, 2)
    held = {"phi": phd, "z": w_space[2], "body": w_body[2]}[rate]
    q, qd, qdd = (a, b, ph), (ad, bd, phd), (add, bdd, phdd)

    def ddt(f):
        return sum(f.diff(x) * xd for x, xd in zip(q, qd)) + sum(f.diff(xd) * xdd for xd, xdd in zip(qd, qdd))
    # the drive's constraint held(q, q') = Omega: generalized force lam * d(held)/dq'
    lam_v = s.solve(ddt(T.diff(phd)) - lam * held.diff(phd), lam)[0]
    phd_v = s.solve(s.Eq(held, W), phd)[0]
    phdd_v = ddt(phd_v).subs(phdd, 0) + phd_v.diff(W) * Wd
    rows = []
    for x, xd in zip(q[:2], qd[:2]):
        E = ddt(T.diff(xd)) - T.diff(x) - lam_v * held.diff(xd)
        E = E.subs(phdd, phdd_v).subs(phd, phd_v)
        rows.append(s.expand(s.expand(E / eps ** 2).subs(eps, 0)))         # the linear equations
    K = np.array([[float(r.coeff(Wd).coeff(x).subs(Ip, 1)) for x in (a, b)] for r in rows])
    G = np.array([[float(r.coeff(W).coeff(x).subs(Ip, 1)) for x in (ad, bd)] for r in rows])
    return K, G


def _disk_only_rig():
    """An Euler-Bernoulli shaft (no rotary inertia, no shaft gyroscopics): the disk's terms alone."""
    data = {"name": "disk", "beam": "euler", "materials": {"s": {"E": 2.1e11, "nu": 0.3, "rho": 7800.0}},
            "shaft": [{"length": 0.6, "od": 0.03, "material": "s", "elements": 3}],
            "disks": [{"name": "d", "x": 0.6, "mass": 5.0, "Id": 0.5, "Ip": 1.0}],
            "bearings": [{"name": "b1", "x": 0.0, "kxx": 1e6, "kyy": 1e6},
                         {"name": "b2", "x": 0.4, "kxx": 1e6, "kyy": 1e6}],
            "imbalance": [{"x": 0.6, "amount": 1e-4}]}
    return rig_from_dict(data, source="<disk>")


def _disk_block(plant, matrix):
    d = plant.structure.free_index[plant.layout.node_dof_at(0.6)]
    return matrix[d + 2:d + 4, d + 2:d + 4]      # rows and columns rot_x, rot_y (Ip = 1)


def test_each_form_is_what_the_lagrangian_gives_for_the_angle_the_drive_prescribes():
    plant = build(_disk_only_rig())
    G = band_to_sparse(plant.mats.G, plant.mats.bw).toarray()
    forms = {k: _disk_block(plant, spin_acceleration_stiffness(plant, k).toarray())
             for k in ("gyroscopic", "cardan", "ross", "off")}
    derived = {p: _lagrange_disk(*p) for p in (("xy", "phi"), ("yx", "phi"), ("xy", "z"), ("xy", "body"))}
    for K_d, G_d in derived.values():         # every prescription has the assembled gyroscopic matrix
        np.testing.assert_array_equal(G_d, _disk_block(plant, G))
    np.testing.assert_array_equal(derived["xy", "z"][0], forms["gyroscopic"])     # rate about z: K_a = G
    np.testing.assert_array_equal(derived["xy", "phi"][0], forms["cardan"])       # x-first Cardan angle
    np.testing.assert_array_equal(derived["xy", "body"][0], forms["off"])         # rate about the disk's axis
    # the y-first Cardan angle gives the x-plane row with G's sign; ROSS's has the opposite sign,
    # so no prescription here gives it (docs/runup.md)
    np.testing.assert_array_equal(derived["yx", "phi"][0], [[0, 0], [-1, 0]])
    # (ROSS's ShaftElement.Kst keeps the shaft's rotary inertia even where its G has none: 1.7e-5 here)
    np.testing.assert_allclose(forms["ross"], [[0, 0], [1, 0]], rtol=0, atol=1e-4)


def ross_ksdt(plant, rig):
    """ROSS 2.3's Ksdt on rotorsim's free DOFs, assembled here from ROSS's element matrices."""
    layout = plant.layout
    n = layout.n_dof
    K = np.zeros((n, n))
    mesh = layout.mesh
    for e, dofs in enumerate(layout.element_dofs()):
        L, od, id_ = mesh.length[e], mesh.od[e], mesh.id[e]
        Ie = np.pi * (od ** 4 - id_ ** 4) / 64
        # rows u1, rot_y1, u2, rot_y2 (ROSS x, beta); columns v1, rot_x1, v2, rot_x2 (ROSS y, alpha)
        pattern = np.array([[-36, 3 * L, 36, 3 * L], [-3 * L, 4 * L ** 2, 3 * L, -L ** 2],
                            [36, -3 * L, -36, -3 * L], [-3 * L, -L ** 2, 3 * L, 4 * L ** 2]])
        rows, cols = dofs[[0, 3, 4, 7]], dofs[[1, 2, 5, 6]]
        K[np.ix_(rows, cols)] += pattern * mesh.rho[e] * Ie / (15 * L)
    for disk in rig.disks:                    # DiskElement.Kdt: Ip at (beta, alpha)
        d = layout.node_dof_at(disk.x)
        K[d + 3, d + 2] += disk.Ip
    free = plant.structure.free
    return K[np.ix_(free, free)]


def test_the_ross_form_is_ross_23_element_matrices_assembled():
    rig = overhung_rig()
    plant = build(rig)
    mine = spin_acceleration_stiffness(plant, "ross").toarray()
    ref = ross_ksdt(plant, rig)
    assert np.abs(ref).max() > 3.9             # the disk's Ip = 3.97 kg m^2
    np.testing.assert_allclose(mine, ref, rtol=0, atol=1e-12 * np.abs(ref).max())
    # the transpose of the Cardan form on the disk; on the shaft only where shear is off
    cardan = spin_acceleration_stiffness(plant, "cardan").toarray()
    d = plant.structure.free_index[plant.layout.node_dof_at(X_DISK)]
    assert mine[d + 3, d + 2] == pytest.approx(cardan[d + 2, d + 3], rel=1e-3)


def _reference(plant, Ka, t, top, duration):
    """x and y at the disk on the grid ``t``: LSODA on this test's first-order model."""
    from scipy.integrate import solve_ivp
    m = plant.mats
    M, K, C, G = (band_to_sparse(a, m.bw).toarray() for a in (m.M, m.K, m.C, m.G))
    n = M.shape[0]
    Minv = np.linalg.inv(M)
    F = plant.imbalance
    alpha = top * RPM / duration

    def rhs(tt, x):
        w, th = alpha * tt, 0.5 * alpha * tt * tt
        f = (F * (w * w - 1j * alpha) * np.exp(1j * th)).real
        return np.r_[x[n:], Minv @ (f - (C + w * G) @ x[n:] - (K + alpha * Ka) @ x[:n])]

    def jac(tt, x):
        return np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ (K + alpha * Ka), -Minv @ (C + alpha * tt * G)]])

    sol = solve_ivp(rhs, (t[0], t[-1]), np.zeros(2 * n), method="LSODA", t_eval=t, jac=jac, rtol=1e-9, atol=1e-15)
    assert sol.success
    d = plant.structure.free_index[plant.layout.node_dof_at(X_DISK)]
    return sol.y[d], sol.y[d + 1], 0.5 * alpha * t * t


def _err(a, b):
    return float(np.max(np.abs(a - b)) / np.max(b))


@pytest.mark.slow     # one LSODA integration of the full model over 0.5 s (~20 s)
def test_the_ross_runup_matches_an_independent_integration_with_ross_ksdt():
    rig = overhung_rig()
    plant = build(rig)
    top, duration = SLOW                      # 0 -> 6000 rpm in 0.5 s
    runs = {k: rotorsim.runup(rig, 0.0, top, duration, at=[X_DISK], spin_acceleration=k)
            for k in ("ross", "cardan")}
    t = np.linspace(0.0, duration, runs["ross"].n_steps + 1)
    env_x, major = per_revolution(*_reference(plant, ross_ksdt(plant, rig), t, top, duration))
    assert _err(runs["ross"].major_semi_axis_m[:, 0], major) < 1e-3          # measured 4.8e-4
    assert _err(runs["ross"].envelope_m[:, 0], env_x) < 1e-3
    # the Cardan form is another equation: off the ROSS reference by more than the tolerance
    # (the issue measured 1.7 % against ROSS's own Newmark run-up)
    assert _err(runs["cardan"].major_semi_axis_m[:, 0], major) > 0.01
