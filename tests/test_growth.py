"""One instability rule (rotorsim.analysis.growth) for check, stability, sweeps and run-ups."""
import warnings

import numpy as np
import pytest

import rotorsim
from rotorsim.analysis.growth import ERROR_FACTOR, FLOOR, RELATIVE, growing, judge
from rotorsim.analysis.passivity import passive_rotor
from rotorsim.analysis.stability import plant_poles
from rotorsim.rig import rig_from_dict


def _free_free(**bearings):
    d = {"name": "free-free", "materials": {"s": {"E": 2.1e11, "nu": 0.3, "rho": 7800.0}},
         "shaft": [{"length": 1.0, "od": 0.05, "material": "s", "elements": 10}],
         "disks": [{"name": "d", "x": 0.5, "mass": 10.0, "Ip": 0.1, "Id": 0.05}],
         "imbalance": [{"x": 0.5, "amount": 1e-4}]}
    if bearings:
        d["bearings"] = [{"name": "b1", "x": 0.0, **bearings}, {"name": "b2", "x": 1.0, **bearings}]
    return rig_from_dict(d, source="<ff>")


def test_rigid_body_modes_are_not_called_unstable():
    rig = _free_free()
    lam = plant_poles(rotorsim.build(rig), 0.0)
    rigid = lam[np.abs(lam) < 1e-2]
    assert rigid.size == 8 and np.max(rigid.real) > 0       # round-off puts some right of the axis
    assert np.max(rigid.real) < FLOOR * np.max(np.abs(lam))   # ... well inside the floor
    assert passive_rotor(rig, [0.0, 6000.0])                  # check: cannot become unstable
    res = rotorsim.stability(rig, [0.0, 3000.0, 6000.0])       # stability agrees
    assert res.stable


def test_very_stiff_bearings_are_not_called_unstable():
    rig = _free_free(kxx=1e15, kyy=1e15)
    assert passive_rotor(rig, [0.0, 6000.0])
    assert rotorsim.stability(rig, [0.0, 6000.0]).stable


def test_a_real_instability_is_still_found():
    lam = np.array([-1.0 + 100j, 0.5 + 200j, -1e3 + 1e5j])
    assert growing(lam).tolist() == [False, True, False]
    rig = rotorsim.load_rig("rigs/internal_damping.yaml")       # unstable above ~4750 rpm
    res = rotorsim.stability(rig, [3000.0, 6000.0])
    assert not res.stable and res.unstable_ranges[0][0] > 3000.0


# --- issue 13 item 5: the error bound of each pole (growth.pole_errors) --------------------

def _shaft_rig(length=1.0, elements=10, disk=True, **bearings):
    d = {"name": "ff", "materials": {"s": {"E": 2.1e11, "nu": 0.3, "rho": 7800.0}},
         "shaft": [{"length": length, "od": 0.05, "material": "s", "elements": elements}],
         "imbalance": [{"x": 0.5 * length, "amount": 1e-4}]}
    if disk:
        d["disks"] = [{"name": "d", "x": 0.5 * length, "mass": 10.0, "Ip": 0.1, "Id": 0.05}]
    if bearings:
        d["bearings"] = [{"name": "b1", "x": 0.0, **bearings}, {"name": "b2", "x": length, **bearings}]
    return rig_from_dict(d, source="<ff>")


def _first_order(plant, speed, reduced=None):
    from rotorsim.analysis.eigen import system_at
    from rotorsim.fe.banded import band_to_sparse
    from rotorsim.plant.state_space import first_order
    if reduced is None:
        M, D, K = (band_to_sparse(a, plant.mats.bw).toarray() for a in system_at(plant.mats, speed))
        return first_order(plant, M, D, K).A
    return first_order(plant, *reduced.matrices_at(speed), reduced.T).A


def test_nutation_whirl_round_off_is_inside_its_error_bound():
    """A free-free rotor at 250 rpm whirls rigidly at Omega Ip/Id of the whole rotor (a free
    body's nutation; Ip, Id of shaft and disk about the centre, computed here by hand):
    2.065 rad/s.  Its computed real part is +6e-8 1/s, 3e-8 of |lambda| (the damping-ratio
    tolerance alone calls it growing); its error bound is above that, so it does not grow."""
    from rotorsim.analysis.growth import pole_errors
    plant = rotorsim.build(_shaft_rig())
    A = _first_order(plant, 250.0)
    lam, err = pole_errors(A)
    m = 7800.0 * np.pi * 0.025 ** 2 * 1.0
    ip, i_d = 0.1 + m * 0.05 ** 2 / 8, 0.05 + m * 1.0 / 12 + m * 0.05 ** 2 / 16
    k = int(np.argmin(np.abs(lam - 1j * 250.0 * np.pi / 30 * ip / i_d)))
    assert lam[k].imag == pytest.approx(250.0 * np.pi / 30 * ip / i_d, rel=2e-3)
    assert lam[k].real > RELATIVE * abs(lam[k])                 # the old rule's false alarm
    assert lam[k].real < ERROR_FACTOR * err[k]
    assert not np.any(judge(A)[1])


@pytest.mark.parametrize("kind", ["no bearings", "zero bearings", "1e15 bearings", "1 mm shaft", "no disk"])
def test_free_free_and_stiff_rotors_are_stable_everywhere(kind, monkeypatch):
    """Every verdict agrees with check (passive) on a dense speed grid: stability on the full
    and on the reduced model, the reduced model the run-up builds (its projection round-off
    counted), and the run-up itself, with its passivity shortcut disabled."""
    import importlib
    runup_module = importlib.import_module("rotorsim.analysis.runup")
    from rotorsim.analysis.reduction import reduce_rotor
    rig = {"no bearings": lambda: _shaft_rig(elements=40),
           "zero bearings": lambda: _shaft_rig(kxx=0.0, kyy=0.0),
           "1e15 bearings": lambda: _shaft_rig(elements=40, kxx=1e15, kyy=1e15),
           "1 mm shaft": lambda: _shaft_rig(length=1e-3, kxx=1e7, kyy=1e7),
           "no disk": lambda: _shaft_rig(disk=False)}[kind]()
    plant = rotorsim.build(rig)
    assert passive_rotor(rig, [0.0, 6000.0])
    speeds = np.linspace(0.0, 3000.0, 25)        # 125 rpm steps: the false alarms were at 230..920
    assert rotorsim.stability(rig, speeds).stable
    res = rotorsim.stability(rig, speeds, n_modes=20)
    assert res.stable and np.min(res.damping_ratio) == 0.0
    red = reduce_rotor(plant, n_modes=20, ref_speed_rpm=1500.0)
    for s in speeds:
        A = _first_order(plant, s, red)
        assert not np.any(judge(A, red.data_error(s, A.shape[0]))[1]), s
    monkeypatch.setattr(runup_module, "passive_rotor", lambda *a: False)
    with warnings.catch_warnings():
        warnings.simplefilter("error")             # any instability warning fails
        rotorsim.runup(rig, 0.0, 3000.0, 0.5)


def test_reduced_round_off_is_what_the_projection_carries():
    """The rigid-body block of a free-free rotor's reduced stiffness T^T K T is round-off: it
    is inside the bound data_error states (and the bound is not vacuous: below 1e-3 of the
    elastic block)."""
    from rotorsim.analysis.reduction import reduce_rotor
    plant = rotorsim.build(_shaft_rig(elements=40))
    red = reduce_rotor(plant, n_modes=20)
    K = red.matrices_at(0.0)[2]
    E = red.data_error(0.0, 2 * red.size)[red.size:, :red.size]
    rigid = np.abs(np.diag(K)) < 1e-2                   # lambda^2 of the rigid-body columns
    assert rigid.sum() == 4
    assert np.all(np.abs(K[np.ix_(rigid, rigid)]) <= E[np.ix_(rigid, rigid)])
    assert np.max(E) < 1e-3 * np.min(np.diag(K)[~rigid])


def _warnings_of(fn):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        fn()
    return [str(w.message) for w in caught]


def test_a_real_instability_warns_in_the_runup_at_the_stability_onset():
    """Internal damping above its onset: the run-up warns with the range stability names,
    and the onset is the one the rule finds without error bounds (moved by under 0.1 rpm)."""
    from rotorsim.analysis.stability import describe_ranges, plant_poles, refine_ranges
    rig = rotorsim.load_rig("rigs/internal_damping.yaml")
    st = rotorsim.stability(rig, np.linspace(4000.0, 5500.0, 16))
    onset = st.unstable_ranges[0][0]
    assert 4700.0 < onset < 4800.0
    plant = rotorsim.build(rig)
    # the onset by the damping-ratio tolerance alone, bisected on the same grid
    lo, hi = 4700.0, 4800.0
    while hi - lo > 0.01:
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if np.any(growing(plant_poles(plant, mid))) else (mid, hi)
    assert abs(onset - hi) < 0.1
    msgs = _warnings_of(lambda: rotorsim.runup(rig, 4000.0, 5500.0, 0.2))
    ranges = [m for m in msgs if "is unstable at" in m]
    assert len(ranges) == 1 and f"{onset:.1f}.." in ranges[0], msgs


def test_negative_bearing_damping_warns_in_the_runup():
    from pathlib import Path
    rig = rotorsim.load_rig(str(Path(__file__).parent / "data" / "negative_damping.yaml"))
    st = rotorsim.stability(rig, [0.0, 1500.0, 3000.0])
    assert not st.stable and st.unstable_ranges[0][0] == 0.0
    msgs = _warnings_of(lambda: rotorsim.runup(rig, 0.0, 3000.0, 2.0))
    assert any("run-up stopped" in m for m in msgs)
    assert rotorsim.runup(rig, 0.0, 3000.0, 2.0).divergence.unstable_from_rpm is not None
