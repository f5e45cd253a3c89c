"""Cases that change only the controller or an actuator are the same rotor (issue 12 item 5):
the builder takes the structure and the reduced rotors of an earlier plant of an equal rotor,
and the answers are those of a plant built from nothing."""
import importlib
from pathlib import Path

import numpy as np

import rotorsim
from rotorsim.study import study_from_dict
from rotorsim.study import case as case_module

build_module = importlib.import_module("rotorsim.plant.build")

AVC = Path(__file__).resolve().parents[1] / "rigs" / "nasa_lewis_avc.yaml"
SPEEDS = np.linspace(0.0, 12000.0, 61)


def test_a_controller_change_reuses_the_rotor_and_answers_as_a_fresh_build():
    first = rotorsim.build(rotorsim.load_rig(AVC))
    rotorsim.stability(first, [6000.0], n_modes=30)           # makes a reduced rotor to share
    rig = rotorsim.load_rig(AVC, overrides={"controller.kp": 9.0, "controller.kd": 0.01})
    reused = rotorsim.build(rig, reuse=first)
    fresh = rotorsim.build(rig)
    assert reused.structure is first.structure and reused.derived is first.derived
    assert fresh.structure is not first.structure
    np.testing.assert_array_equal(rotorsim.sweep(reused, SPEEDS, refine=False).readings,
                                  rotorsim.sweep(fresh, SPEEDS, refine=False).readings)
    a = rotorsim.stability(reused, [0.0, 6000.0, 12000.0], n_modes=30)
    b = rotorsim.stability(fresh, [0.0, 6000.0, 12000.0], n_modes=30)
    np.testing.assert_allclose(a.damping_ratio, b.damping_ratio, rtol=1e-12)


def test_a_rotor_change_is_built_anew():
    first = rotorsim.build(rotorsim.load_rig(AVC))
    rig = rotorsim.load_rig(AVC, overrides={"bearings[1].kyy": 1.5e7})
    other = rotorsim.build(rig, reuse=first)
    assert other.structure is not first.structure and other.derived is not first.derived
    np.testing.assert_array_equal(rotorsim.sweep(other, SPEEDS, refine=False).readings,
                                  rotorsim.sweep(rotorsim.build(rig), SPEEDS, refine=False).readings)
    assert not np.array_equal(rotorsim.sweep(other, SPEEDS, refine=False).readings,
                              rotorsim.sweep(first, SPEEDS, refine=False).readings)


def test_a_gain_study_assembles_its_rotor_once(monkeypatch):
    made = []
    real = build_module.build_structure
    monkeypatch.setattr(build_module, "build_structure", lambda rig: made.append(1) or real(rig))
    monkeypatch.setattr(case_module, "_LAST_PLANT", {})
    spec = study_from_dict({"rig": AVC.name,
                            "vary": [{"key": "controller.kp", "values": [1.0, 4.0, 8.0]},
                                     {"key": "controller.kd", "values": [0.0, 0.02]}],
                            "compute": [{"analysis": "sweep", "from_rpm": 0, "to_rpm": 12000, "points": 41}]},
                           "gains.yaml", base=AVC.parent)
    result = rotorsim.study(spec)
    # one for the study's budget check of the base rig, one shared by the six cases
    assert result.n_ok == 6 and len(made) == 2


def test_a_sweep_judged_by_the_cases_stability_compute_skips_its_own_check():
    """An unstable case (negative derivative gain): with a stability compute over the sweep's
    range the row says so in its stability columns and the sweep's advisory check is not
    repeated; a sweep alone still warns."""
    def one(compute):
        spec = study_from_dict({"rig": AVC.name, "vary": [{"key": "controller.kd", "values": [-0.01]}],
                                "compute": compute}, "unstable.yaml", base=AVC.parent)
        (row,) = rotorsim.study(spec).rows
        return row
    sweep = {"analysis": "sweep", "from_rpm": 0, "to_rpm": 12000, "points": 41}
    alone = one([sweep])
    judged = one([sweep, {"analysis": "stability", "from_rpm": 0, "to_rpm": 12000, "points": 5}])
    assert "unstable" in alone["warnings"] and "unstable" not in judged["warnings"]
    assert judged["stability.stable"] is False and judged["stability.unstable_ranges_rpm"] == [[0.0, 12000.0]]
    assert judged["sweep.disk_x.peak_amplitude_m"] == alone["sweep.disk_x.peak_amplitude_m"]
