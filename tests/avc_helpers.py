"""A small rig with transfer-function actuators and PD loops, for the AVC tests."""
from rotorsim.rig import rig_from_dict

TF_ACTUATOR_X = {"command": {"num": [2.0], "den": [1.0, 1e-4]},
                 "motion": {"num": [-1e5, -10.0], "den": [1.0, 2e-4]}}
TF_ACTUATOR_Y = {"command": {"num": [2.0], "den": [1.0, 1e-4]}, "motion": {"num": [-1e5], "den": [1.0]}}
PD = {"kp": 1.0, "kd": 0.002, "derivative_filter_hz": 2000.0}


def avc_rig_dict(kp=1.0, kd=0.002, disk_sensor=False):
    return {
        "name": "AVC test rig",
        "materials": {"s": {"E": 2.1e11, "nu": 0.3, "rho": 7800.0}},
        "shaft": [{"length": 0.8, "od": 0.04, "material": "s", "elements": 8}],
        "disks": [{"name": "d", "x": 0.4, "od": 0.2, "width": 0.03, "material": "s"}],
        "bearings": [
            {"name": "b1", "x": 0.0, "kxx": 5e7, "kyy": 5e7,
             "housing": {"mass": 2.0, "kxx": 2e6, "kyy": 2e6, "cxx": 100.0, "cyy": 100.0}},
            {"name": "b2", "x": 0.8, "kxx": 2e7, "kyy": 2e7, "cxx": 300.0, "cyy": 300.0},
        ],
        "imbalance": [{"x": 0.4, "amount": 2e-5}],
        "sensors": [
            {"name": "px", "on": "housing:b1", "direction": "x", "gain": 7874.0, "bandwidth_hz": 5000.0},
            {"name": "py", "x": 0.4 if disk_sensor else 0.0, "direction": "y", "gain": 7874.0},
        ],
        "actuators": [
            {"name": "ax", "type": "transfer_function", "on": "housing:b1", "direction": "x",
             "params": TF_ACTUATOR_X},
            {"name": "ay", "type": "transfer_function", "on": "housing:b1", "direction": "-y",
             "params": TF_ACTUATOR_Y},
        ],
        "controller": {"type": "pd", "kp": kp, "kd": kd, "derivative_filter_hz": 2000.0,
                       "loops": [{"sensor": "px", "actuator": "ax"},
                                 {"sensor": "py", "actuator": "ay", "gain": -1.0}]},
    }


def avc_rig(**kw):
    return rig_from_dict(avc_rig_dict(**kw), source="<avc test>")
