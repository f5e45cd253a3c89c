"""Loads of plain journal bearings on a statically indeterminate rotor: the statics and
the bearings' operating points iterated to consistency, checked by an independent
solve of the shaft alone with each journal held where its film puts it."""
import numpy as np
import pytest

from rotorsim.elements.bearing import Bearing
from rotorsim.fe.assembly import assemble
from rotorsim.fe.statics import GRAVITY, gravity_force, static_solution
from rotorsim.plant.build import build_structure
from rotorsim.rig.loader import rig_from_dict


def _rig(model="short", points=4):
    film = {"type": "plain_journal", "diameter": 0.05, "length": 0.02, "radial_clearance": 6.0e-5,
            "viscosity": 0.03, "model": model, "load": "static",
            "speeds_rpm": {"from": 1000, "to": 6000, "points": points}}
    return rig_from_dict({
        "name": "three bearings", "beam": "euler",
        "materials": {"steel": {"E": 2.0e11, "nu": 0.3, "rho": 7800.0}},
        "shaft": [{"length": 1.6, "od": 0.05, "material": "steel", "elements": 16}],
        "disks": [{"name": "d1", "x": 0.4, "mass": 25.0, "Ip": 0.1, "Id": 0.05},
                  {"name": "d2", "x": 1.2, "mass": 10.0, "Ip": 0.04, "Id": 0.02}],
        "bearings": [dict(film, name=n, x=x) for n, x in (("a", 0.0), ("b", 0.8), ("c", 1.6))]})


@pytest.mark.parametrize("model", ["short", "finite"])
def test_three_bearing_loads_are_consistent(model):
    st = build_structure(_rig(model, 4 if model == "short" else 2))
    layout = st.layout
    bearings = [e for e in st.elements if isinstance(e, Bearing)]
    others = [e for e in st.elements if not isinstance(e, Bearing)]
    Ks = assemble(layout, others).to_dense(assemble(layout, others).K)
    F = gravity_force(layout, st.elements)
    weight = -F[layout.translational_dofs()[1]].sum()
    assert weight == pytest.approx((7800 * np.pi * 0.025 ** 2 * 1.6 + 35.0) * GRAVITY, rel=1e-12)
    held = np.concatenate([[layout.node_dof_at(b.x), layout.node_dof_at(b.x) + 1] for b in bearings])
    free = np.setdiff1d(np.arange(layout.n_dof), held)
    for k in range(len(bearings[0].model.states)):
        loads = np.array([b.model.states[k].load for b in bearings])
        assert loads[:, 1].sum() == pytest.approx(-weight, rel=1e-9)
        # the shaft alone, each journal held at its film's equilibrium position
        q = np.zeros(layout.n_dof)
        q[held] = np.concatenate([b.model.states[k].position for b in bearings])
        q[free] = np.linalg.solve(Ks[np.ix_(free, free)], F[free] - Ks[np.ix_(free, held)] @ q[held])
        # what the shaft then needs from the bearings is minus the load each carries
        reaction = (Ks @ q - F)[held].reshape(-1, 2)
        np.testing.assert_allclose(-reaction, loads, atol=1e-5 * weight)
    # the shares are not those of rigid supports: the films' compliance moves load
    stiff = build_structure(rig_from_dict({
        "name": "rigid", "beam": "euler", "materials": {"steel": {"E": 2.0e11, "nu": 0.3, "rho": 7800.0}},
        "shaft": [{"length": 1.6, "od": 0.05, "material": "steel", "elements": 16}],
        "disks": [{"name": "d1", "x": 0.4, "mass": 25.0, "Ip": 0.1, "Id": 0.05},
                  {"name": "d2", "x": 1.2, "mass": 10.0, "Ip": 0.04, "Id": 0.02}],
        "bearings": [{"name": n, "x": x, "kxx": 1e12, "kyy": 1e12} for n, x in (("a", 0.0), ("b", 0.8), ("c", 1.6))]}))
    rigid_loads = static_solution(stiff.layout, stiff.elements).bearing_loads
    assert abs(loads[1, 1] - rigid_loads["b"][1]) > 0.01 * abs(rigid_loads["b"][1])


def test_a_bearing_the_statics_leave_unloaded_is_refused():
    """Bearings at 0 and 0.5 m of a uniform 1 m shaft: the weight acts at 0.5 m, on b alone."""
    from rotorsim.errors import InputError

    film = {"type": "plain_journal", "diameter": 0.05, "length": 0.02, "radial_clearance": 6.0e-5,
            "viscosity": 0.03, "model": "short", "load": "static", "speeds_rpm": {"from": 1000, "to": 6000, "points": 3}}
    rig = rig_from_dict({
        "name": "overhung", "materials": {"steel": {"E": 2.0e11, "nu": 0.3, "rho": 7800.0}},
        "shaft": [{"length": 1.0, "od": 0.05, "material": "steel", "elements": 4}],
        "bearings": [dict(film, name="a", x=0.0), dict(film, name="b", x=0.5)]})
    with pytest.raises(InputError, match=r"bearings\[0\]\.load.*unstable at every speed"):
        build_structure(rig)
