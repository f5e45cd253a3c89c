"""The controller as a block diagram (controller: {type: diagram}): ports, connections, one
reduction.

References: the blocks' transfer functions evaluated directly from their parameters
(polynomials in s written here, not the library's realizations), and for a whole loop the
closed-loop response solved here from the structure's dynamic stiffness and those
polynomials.
"""
import copy
import subprocess
import sys

import numpy as np
import pytest

import rotorsim
from rotorsim.errors import InputError
from rotorsim.rig import rig_from_dict
from tests.avc_helpers import avc_rig_dict

W = 2j * np.pi * np.array([0.0, 3.0, 47.0, 310.0, 1234.0, 4321.0])


def pd_filtered(s, kp, kd, fd):
    return kp + kd * s / (1 + s / (2 * np.pi * fd))


def first_order(s, gain, fb):
    return gain / (1 + s / (2 * np.pi * fb))


def lead_lag(s, fz, fp):
    return (1 + s / (2 * np.pi * fz)) / (1 + s / (2 * np.pi * fp))


def diagram_rig(controller, base=None):
    d = copy.deepcopy(base or avc_rig_dict())
    d["controller"] = controller
    return rig_from_dict(d, source="<diagram test>")


def per_axis_diagram():
    """Sensor px -> lead_lag -> pd_x -> amplifier -> ax; py -> pd_y (other gains) -> ay."""
    return {"type": "diagram",
            "blocks": [{"name": "ll", "type": "lead_lag", "zero_hz": 200.0, "pole_hz": 800.0},
                       {"name": "cx", "type": "pd", "kp": 1.0, "kd": 0.002, "derivative_filter_hz": 2000.0},
                       {"name": "amp", "type": "amplifier", "gain": 2.5, "bandwidth_hz": 1500.0},
                       {"name": "cy", "type": "pd", "kp": 0.7, "kd": 0.001, "derivative_filter_hz": 3000.0}],
            "connections": [{"from": "px", "to": "ll"}, {"from": "ll", "to": "cx"}, {"from": "cx", "to": "amp"},
                            {"from": "amp", "to": "ax"},
                            {"from": "py", "to": "cy"}, {"from": "cy", "to": "ay", "gain": -1.0}]}


def expected_k(s):
    """u = -K y: K(s) of per_axis_diagram from the parameters, (len(s), 2 actuators, 2 sensors)."""
    k = np.zeros((s.size, 2, 2), complex)
    k[:, 0, 0] = first_order(s, 2.5, 1500.0) * pd_filtered(s, 1.0, 0.002, 2000.0) * lead_lag(s, 200.0, 800.0)
    k[:, 1, 1] = -pd_filtered(s, 0.7, 0.001, 3000.0)
    return k


def test_a_diagram_of_filters_controllers_and_an_amplifier_is_the_product_of_its_blocks():
    plant = rotorsim.build(diagram_rig(per_axis_diagram()))
    k = plant.controller.response(W)
    np.testing.assert_allclose(k, expected_k(W), rtol=1e-12, atol=1e-14)
    # the states are the blocks' own: lead_lag 1, two filtered pd 1 each, amplifier 1
    assert plant.controller.n_states == 4


def test_an_ideal_derivative_fed_by_a_sensor_then_filtered_is_exact():
    ctrl = {"type": "diagram",
            "blocks": [{"name": "c", "type": "pd", "kp": 1.0, "kd": 0.002},
                       {"name": "lp", "type": "low_pass", "freq_hz": 900.0, "order": 2, "damping": 0.4},
                       {"name": "g", "type": "gain", "gain": 3.0}],
            "connections": [{"from": "px", "to": "c"}, {"from": "c", "to": "lp"}, {"from": "lp", "to": "ax"},
                            {"from": "py", "to": "g"}, {"from": "g", "to": "ay"}]}
    k = rotorsim.build(diagram_rig(ctrl)).controller.response(W)
    wc = 2 * np.pi * 900.0
    lp = wc**2 / (W**2 + 2 * 0.4 * wc * W + wc**2)
    np.testing.assert_allclose(k[:, 0, 0], (1.0 + 0.002 * W) * lp, rtol=1e-12)
    np.testing.assert_allclose(k[:, 1, 1], -3.0, rtol=1e-15)   # a positive gain block: u = +3 y
    assert not np.any(k[:, 0, 1]) and not np.any(k[:, 1, 0])


def test_a_pid_integral_and_summed_connections():
    ctrl = {"type": "diagram",
            "blocks": [{"name": "c", "type": "pid", "kp": 2.0, "ki": 50.0, "kd": 0.001,
                        "derivative_filter_hz": 1000.0}],
            "connections": [{"from": "px", "to": "c", "gain": 0.5}, {"from": "py", "to": "c", "gain": 0.25},
                            {"from": "c", "to": "ax"}, {"from": "c", "to": "ay", "gain": -2.0}]}
    k = rotorsim.build(diagram_rig(ctrl)).controller.response(W[1:])
    s = W[1:]
    c = 2.0 + 50.0 / s + pd_filtered(s, 0.0, 0.001, 1000.0)
    np.testing.assert_allclose(k[:, 0, 0], 0.5 * c, rtol=1e-11)
    np.testing.assert_allclose(k[:, 0, 1], 0.25 * c, rtol=1e-11)
    np.testing.assert_allclose(k[:, 1, 0], -1.0 * c, rtol=1e-11)
    np.testing.assert_allclose(k[:, 1, 1], -0.5 * c, rtol=1e-11)


def test_the_closed_loop_response_of_a_diagram_equals_the_loop_solved_here():
    """The imbalance response at 3000 rpm with the diagram's controller, against the structure's
    dynamic stiffness closed by the K(s) of the parameters (the actuators' and sensors' own
    frequency responses, the plant's structure matrices)."""
    from rotorsim.analysis.eigen import system_at
    from rotorsim.fe.banded import band_to_sparse
    plant = rotorsim.build(diagram_rig(per_axis_diagram()))
    rpm = 3000.0
    w = rpm * np.pi / 30
    s = 1j * w
    M, D, Kr = (band_to_sparse(a, plant.mats.bw).toarray() for a in system_at(plant.mats, rpm))
    Z = Kr + s * D + s**2 * M
    hc = np.array([a.response(s)[0][0] for a in plant.actuators])
    hm = np.array([a.response(s)[1][0] for a in plant.actuators])
    Bm = np.array([a.motion for a in plant.actuators])          # actuators' lines of action
    S = np.array([sb.reading * sb.response(s)[0] for sb in plant.sensors])
    # F_a = hc u + hm m,  u = -K y,  y = S q:  Z q = f + Bm^T (hc (-K S q) + hm Bm q)
    K = expected_k(np.array([s]))[0]
    A = Z - Bm.T @ np.diag(hm) @ Bm + Bm.T @ np.diag(hc) @ K @ S
    q = np.linalg.solve(A, plant.imbalance * w**2)
    res = rotorsim.sweep(plant, [rpm], at=[0.4], avc=True, refine=False)
    got = res.station("x=0.4 x")[0]
    want = q @ plant.station_vector(plant.input("x=0.4:x"))
    assert abs(got - want) <= 1e-9 * abs(want)


@pytest.mark.parametrize("change, where, fragment", [
    (lambda c: c["connections"].pop(0), "controller.connections", "every input of block 'll'"),
    (lambda c: c["connections"].append({"from": "nowhere", "to": "ax"}), "controller.connections[6].from",
     "a sensor or a block's output"),
    (lambda c: c["connections"].append({"from": "px", "to": "cx.in"}), "controller.connections[6].to",
     "a block's input or an actuator"),
    (lambda c: c["blocks"].append({"name": "px", "type": "gain", "gain": 1.0}), "controller.blocks[4].name",
     "not used by another block, sensor or actuator"),
    (lambda c: c["blocks"][0].update(type="integrator"), "controller.blocks[0].type", "pd"),
    (lambda c: c["blocks"][2].update(gain=-1.0), "controller.blocks[2].gain", "> 0"),
])
def test_a_bad_diagram_is_refused_with_its_key_path(change, where, fragment):
    ctrl = per_axis_diagram()
    change(ctrl)
    with pytest.raises(InputError) as err:
        rotorsim.build(diagram_rig(ctrl))
    text = "\n".join(p.message() for p in err.value.problems)
    assert where in text and fragment in text, text


def test_an_algebraic_loop_and_a_derivative_of_a_block_are_refused_by_the_builder():
    loop = {"type": "diagram",
            "blocks": [{"name": "g1", "type": "gain", "gain": 1.0}, {"name": "g2", "type": "gain", "gain": 1.0}],
            "connections": [{"from": "px", "to": "g1"}, {"from": "g1", "to": "g2"}, {"from": "g2", "to": "g1"},
                            {"from": "g2", "to": "ax"}]}
    with pytest.raises(InputError, match="algebraic loop"):
        rotorsim.build(diagram_rig(loop))
    deriv = {"type": "diagram",
             "blocks": [{"name": "lp", "type": "low_pass", "freq_hz": 100.0},
                        {"name": "c", "type": "pd", "kp": 1.0, "kd": 0.01}],
             "connections": [{"from": "px", "to": "lp"}, {"from": "lp", "to": "c"}, {"from": "c", "to": "ax"}]}
    with pytest.raises(InputError, match="ideal derivative"):
        rotorsim.build(diagram_rig(deriv))


def test_the_command_line_refuses_a_bad_diagram_with_exit_2(tmp_path):
    import yaml
    d = avc_rig_dict()
    d["controller"] = per_axis_diagram()
    d["controller"]["connections"][0]["to"] = "cx.nothing"
    path = tmp_path / "rig.yaml"
    path.write_text(yaml.safe_dump(d))
    run = subprocess.run([sys.executable, "-m", "rotorsim", "check", str(path)], capture_output=True, text=True)
    assert run.returncode == 2, run.stderr
    assert "controller.connections[0].to" in run.stderr and "Traceback" not in run.stderr


def amb_pid_rig(ki):
    import yaml
    d = yaml.safe_load(open("rigs/amb_jeffcott.yaml"))
    blocks, links = [], []
    for s, a in (("p1x", "m1x"), ("p1y", "m1y"), ("p2x", "m2x"), ("p2y", "m2y")):
        blocks.append({"name": f"c_{a}", "type": "pid", "kp": 2.0, "ki": ki, "kd": 0.003,
                       "derivative_filter_hz": 2000.0})
        links += [{"from": s, "to": f"c_{a}"}, {"from": f"c_{a}", "to": a}]
    d["controller"] = {"type": "diagram", "blocks": blocks, "connections": links}
    return rig_from_dict(d, source="<amb pid>")


def test_an_integrator_holds_its_probe_at_zero_under_a_static_force_and_sweeps_start_at_rest():
    """A PID's integral: the static response at its own probe is zero (the limit s -> 0 of a
    loop through 1/s); the PD of the same rig leaves the offset F / k_eq of a spring."""
    f = np.array([0.0, 1e-3, 1.0])
    pid = rotorsim.frequency_response(rotorsim.build(amb_pid_rig(20.0)), 0.0, "x=0.0:y", "p1y", f)
    pd = rotorsim.frequency_response(rotorsim.build(amb_pid_rig(0.0)), 0.0, "x=0.0:y", "p1y", f)
    assert abs(pid.value[0]) < 1e-6 * abs(pd.value[0])
    # approaching DC the PID's static response falls like s (the integral's zero), the PD's stays
    assert abs(pid.value[1]) < 1e-2 * abs(pd.value[1])
    sw = rotorsim.sweep(rotorsim.build(amb_pid_rig(20.0)), np.linspace(0.0, 6000.0, 7), refine=False)
    assert np.all(np.isfinite(sw.readings)) and np.all(sw.readings[0] == 0.0)
