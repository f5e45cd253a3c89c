"""Imbalance sweep: against an independent dense solve, and against the Campbell critical."""
from pathlib import Path

import numpy as np
import pytest

import rotorsim
from rotorsim.fe.shaft_numpy import shaft_element_matrices_numpy
from rotorsim.plant.build import build_structure
from rotorsim.rig import rig_from_dict

ROOT = Path(__file__).resolve().parents[1]


def _dense_reference(rig, speeds):
    """Assemble M, C, G, K densely by hand from the rig and solve at each speed."""
    model = build_structure(rig).layout
    mesh, n = model.mesh, model.n_dof
    shear, rotary = {"timoshenko": (True, True), "rayleigh": (False, True), "euler": (False, False)}[rig.beam]
    Ke, Me, Ge = shaft_element_matrices_numpy(mesh.length, mesh.od, mesh.id, mesh.E, mesh.G, mesh.rho,
                                              mesh.kappa, shear, rotary)
    M, K0, G = np.zeros((n, n)), np.zeros((n, n)), np.zeros((n, n))
    for e in range(mesh.n_elements):
        d = np.r_[model.node_dof[e] + np.arange(4), model.node_dof[e + 1] + np.arange(4)]
        M[np.ix_(d, d)] += Me[e]
        K0[np.ix_(d, d)] += Ke[e]
        G[np.ix_(d, d)] += Ge[e]
    for disk in rig.disks:
        d = model.node_dof[mesh.node_at(disk.x)]
        M[d, d] += disk.mass
        M[d + 1, d + 1] += disk.mass
        M[d + 2, d + 2] += disk.Id
        M[d + 3, d + 3] += disk.Id
        G[d + 2, d + 3] += disk.Ip
        G[d + 3, d + 2] -= disk.Ip
    F = np.zeros(n, complex)
    for u in rig.imbalance:
        d = model.node_dof[mesh.node_at(u.x)]
        F[d] += u.amount * np.exp(1j * np.radians(u.phase_deg))
        F[d + 1] += -1j * u.amount * np.exp(1j * np.radians(u.phase_deg))
    out = []
    for s in speeds:
        K, C = K0.copy(), np.zeros((n, n))
        for b in rig.bearings:
            d = model.node_dof[mesh.node_at(b.x)]
            kb = np.array([[b.coefficient(k).at(s) for k in row] for row in (("kxx", "kxy"), ("kyx", "kyy"))])
            cb = np.array([[b.coefficient(k).at(s) for k in row] for row in (("cxx", "cxy"), ("cyx", "cyy"))])
            sd = [d, d + 1]
            if b.housing is None:
                K[np.ix_(sd, sd)] += kb
                C[np.ix_(sd, sd)] += cb
            else:
                h = model.housing_dof[b.name]
                hd = [h, h + 1]
                for A, blk in ((K, kb), (C, cb)):
                    A[np.ix_(sd, sd)] += blk
                    A[np.ix_(hd, hd)] += blk
                    A[np.ix_(sd, hd)] -= blk
                    A[np.ix_(hd, sd)] -= blk
                hk = np.array([[b.housing.coefficient(k).at(s) for k in row] for row in (("kxx", "kxy"), ("kyx", "kyy"))])
                hc = np.array([[b.housing.coefficient(k).at(s) for k in row] for row in (("cxx", "cxy"), ("cyx", "cyy"))])
                K[np.ix_(hd, hd)] += hk
                C[np.ix_(hd, hd)] += hc
                M[h, h] += b.housing.mass if s == speeds[0] else 0.0
                M[h + 1, h + 1] += b.housing.mass if s == speeds[0] else 0.0
        w = s * np.pi / 30
        Z = K - w * w * M + 1j * w * (C + w * G)
        out.append(np.linalg.solve(Z, w * w * F))
    return model, np.array(out)


def test_sweep_equals_dense_solve_with_housing_and_speed_dependent_bearings():
    rig = rotorsim.load_rig(ROOT / "rigs" / "housing_example.yaml")
    speeds = np.array([500.0, 2100.0, 4444.0, 7000.0, 9500.0])  # 9500: beyond the table (held flat)
    model, ref = _dense_reference(rig, speeds)
    with pytest.warns(RuntimeWarning, match="the rotor is unstable"):   # above ~4000 rpm, by design
        res = rotorsim.sweep(rig, speeds, refine=False)
    xd, yd = model.translational_dofs()
    scale = np.max(np.abs(ref[:, xd]), axis=1, keepdims=True)
    assert np.max(np.abs(res.node_x - ref[:, xd]) / scale) < 1e-9
    assert np.max(np.abs(res.node_y - ref[:, yd]) / scale) < 1e-9
    hx = res.station("hx")
    assert np.allclose(hx, ref[:, model.housing_dof["b1"]], rtol=1e-9, atol=1e-9 * scale.min())


def _damped_two_disk_rig():
    steel = {"E": 211e9, "G": 81.2e9, "rho": 7810.0}
    return rig_from_dict({
        "name": "two disks, light damping",
        "materials": {"steel": steel},
        "shaft": [{"length": 1.5, "od": 0.05, "material": "steel", "elements": 6}],
        "disks": [{"name": "d1", "x": 0.5, "od": 0.28, "id": 0.05, "width": 0.07, "material": "steel"},
                  {"name": "d2", "x": 1.0, "od": 0.35, "id": 0.05, "width": 0.07, "material": "steel"}],
        "bearings": [{"name": "b1", "x": 0.0, "kxx": 1e6, "kyy": 1e6, "cxx": 30.0, "cyy": 30.0},
                     {"name": "b2", "x": 1.5, "kxx": 1e6, "kyy": 1e6, "cxx": 30.0, "cyy": 30.0}],
        "imbalance": [{"x": 0.5, "amount": 1e-4}],
        "sensors": [{"name": "px", "x": 0.5, "direction": "x"}],
    }, source="<test>")


def test_sweep_peak_sits_at_campbell_critical_speed():
    rig = _damped_two_disk_rig()
    crit = rotorsim.campbell(rig, np.linspace(0, 2000, 21), count=4)
    forward = [c["speed_rpm"] for c in crit.critical_speeds if c["whirl"] == "forward"]
    assert forward, crit.critical_speeds
    speeds = np.linspace(400, 1400, 501)
    step = speeds[1] - speeds[0]
    res = rotorsim.sweep(rig, speeds, refine=False)
    peak = speeds[np.argmax(np.abs(res.station("px")))]
    assert abs(peak - forward[0]) <= step
    # isotropic supports: the imbalance drives forward circular whirl, |X| = |Y|
    assert np.allclose(np.abs(res.node_x), np.abs(res.node_y), rtol=1e-8)


def test_response_between_nodes_interpolates_the_element():
    rig = _damped_two_disk_rig()
    speeds = np.array([300.0, 900.0])
    res = rotorsim.sweep(rig, speeds, at=[0.25, 0.5, 0.6], refine=False)
    # at a node the probe is that node's DOF
    k = int(np.argmin(np.abs(res.node_positions - 0.5)))
    assert np.allclose(res.station("x=0.5 x"), res.node_x[:, k])
    # between nodes: the same rig meshed with a node there agrees closely
    fine = rotorsim.sweep(rig_from_dict({**_raw(rig), "sensors": [{"name": "p", "x": 0.6, "direction": "x"}]},
                                        source="<test>"), speeds, refine=False)
    assert np.allclose(res.station("x=0.6 x"), fine.station("p"), rtol=2e-3)


def _raw(rig):
    return {
        "name": rig.name,
        "materials": {"steel": {"E": 211e9, "G": 81.2e9, "rho": 7810.0}},
        "shaft": [{"length": 1.5, "od": 0.05, "material": "steel", "elements": 6}],
        "disks": [{"name": d.name, "x": d.x, "mass": d.mass, "Ip": d.Ip, "Id": d.Id} for d in rig.disks],
        "bearings": [{"name": b.name, "x": b.x, "kxx": 1e6, "kyy": 1e6, "cxx": 30.0, "cyy": 30.0}
                     for b in rig.bearings],
        "imbalance": [{"x": 0.5, "amount": 1e-4}],
    }


def test_orbit_major_axis_of_elliptical_orbit():
    from rotorsim.analysis.sweep import orbit_axes
    t = np.linspace(0, 2 * np.pi, 20001)
    X, Y = 2.0 * np.exp(0.3j), 0.5 * np.exp(1.4j)
    x, y = (X * np.exp(1j * t)).real, (Y * np.exp(1j * t)).real
    major, minor = orbit_axes(np.array([X]), np.array([Y]))
    r = np.hypot(x, y)
    assert major[0] == pytest.approx(r.max(), rel=1e-6)
    assert minor[0] == pytest.approx(r.min(), rel=1e-6)


def test_numba_sweep_kernel_matches_lapack_twin():
    from rotorsim.analysis.sweep import sweep_response
    from rotorsim.plant import build as prepare
    system = prepare(rotorsim.load_rig(ROOT / "rigs" / "housing_example.yaml"))
    speeds = np.linspace(0, 9500, 77)
    a = sweep_response(system, speeds, kernel="numba")
    b = sweep_response(system, speeds, kernel="lapack")
    assert np.max(np.abs(a - b)) <= 1e-10 * np.max(np.abs(b))


def test_the_instability_warning_names_one_speed_as_a_speed():
    # housing_example goes unstable at 3724 rpm (rotorsim stability); of the 13 speeds the
    # warning checks over 0..3750 rpm only the last is unstable: "at 3750 rpm", not "3750..3750"
    rig = rotorsim.load_rig(ROOT / "rigs" / "housing_example.yaml")
    with pytest.warns(RuntimeWarning) as caught:
        rotorsim.sweep(rig, np.linspace(0.0, 3750.0, 13), refine=False)
    (msg,) = [str(w.message) for w in caught if "is unstable at" in str(w.message)]
    assert "is unstable at 3750 rpm of this sweep" in msg, msg
