"""The rig of issue 18 item 2 and the independent level I onset, for tests/test_level1.py
and tests/test_report.py: the cross-coupling written as bearings, bisected on
:func:`rotorsim.stability`."""
import copy

import rotorsim
from rotorsim.analysis.level1 import anticipated_qa
from rotorsim.rig import rig_from_dict

N = 3000.0
STAGES = [{"x": 0.5, "power_w": 2e3, "diameter_m": 0.28, "width_m": 0.02, "density_ratio": 1.5},
          {"x": 1.0, "power_w": 3e3, "diameter_m": 0.35, "width_m": 0.02, "density_ratio": 1.5}]


def two_disk(actuator=True, x_act=0.25, k_act=2e5, extra_q=None, analysis=None):
    """The issue's kind of rig: a 1.5 m shaft with two disks, speed-tabulated anisotropic
    bearings, one pusher actuator under PD (sensor collocated)."""
    d = {
        "name": "two-disk pusher rig",
        "materials": {"steel": {"E": 211e9, "G": 81.2e9, "rho": 7810.0}},
        "shaft": [{"length": 1.5, "od": 0.05, "material": "steel", "elements": 6}],
        "disks": [{"name": "d1", "x": 0.5, "od": 0.28, "id": 0.05, "width": 0.07, "material": "steel"},
                  {"name": "d2", "x": 1.0, "od": 0.35, "id": 0.05, "width": 0.07, "material": "steel"}],
        "bearings": [{"name": f"b{i}", "x": x,
                      "kxx": {"speed_rpm": [0, 5000], "value": [1e6, 1.4e6]},
                      "kyy": {"speed_rpm": [0, 5000], "value": [1.2e6, 1.6e6]},
                      "cxx": {"speed_rpm": [0, 5000], "value": [120.0, 90.0]},
                      "cyy": {"speed_rpm": [0, 5000], "value": [140.0, 100.0]}} for i, x in ((1, 0.0), (2, 1.5))],
    }
    if actuator:
        d["sensors"] = [{"name": "px", "x": x_act, "direction": "x", "gain": 1.0}]
        d["actuators"] = [{"name": "ax", "type": "pusher", "x": x_act, "direction": "x",
                           "params": {"k": k_act, "gain": 1.0}}]
        d["controller"] = {"type": "pd", "kp": 0.3, "kd": 0.002, "derivative_filter_hz": 2000.0,
                           "loops": [{"sensor": "px", "actuator": "ax"}]}
    if analysis is not None:
        d["analysis"] = analysis
    if extra_q is not None:
        qa = anticipated_qa(STAGES, N)
        for i, (s, w) in enumerate(zip(STAGES, qa / qa.sum())):
            d["bearings"].append({"name": f"q{i}", "x": s["x"], "kxx": 0.0, "kyy": 0.0,
                                  "kxy": extra_q * w, "kyx": -extra_q * w})
    return rig_from_dict(copy.deepcopy(d), source="<two-disk>")


def onset_by_bearings(avc, top, **kw):
    """Smallest Q at which `stability` of the rig with the cross-coupling as bearings finds
    a growing pole at N, bisected to 1e-9 of ``top``; None when stable at ``top``."""
    def unstable(q):
        return not rotorsim.stability(two_disk(extra_q=q, **kw), [N], avc=avc).stable
    if not unstable(top):
        return None
    lo, hi = 0.0, top
    while hi - lo > 1e-9 * top:
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if unstable(mid) else (mid, hi)
    return hi
