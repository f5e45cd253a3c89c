"""Outputs as a new user reads them: AVC stated, phase without wrap lines, Campbell's backward
crossings, one column-name scheme, short reprs, discoverable analyses."""
import re

import matplotlib
import numpy as np
import pytest
import yaml

matplotlib.use("Agg")

import rotorsim  # noqa: E402
from rotorsim.rig import rig_from_dict  # noqa: E402

AVC = rotorsim.load_rig("rigs/nasa_lewis_avc.yaml")
SPEEDS = np.linspace(0.0, 12000.0, 121)
COLUMN = re.compile(r"^[a-z0-9._-]+$")   # the scheme of rotorsim/columns.py (lower-case stations here)


def friswell_with_imbalance():
    with open("rigs/friswell_5_9_1.yaml") as fh:
        data = yaml.safe_load(fh)
    data["imbalance"] = [{"x": 0.5, "amount": 1e-4}]
    return rig_from_dict(data, source="friswell+imbalance")


@pytest.mark.parametrize("avc, words", [(True, "AVC on"), (False, "AVC off")])
def test_sweep_summary_and_plot_say_whether_avc_is_on(avc, words):
    import matplotlib.pyplot as plt

    res = rotorsim.sweep(AVC, SPEEDS, avc=avc, refine=False)
    assert words in res.summary().splitlines()[0]
    fig = res.plot()
    assert words in fig.axes[0].get_title()
    plt.close(fig)
    plain = rotorsim.sweep(friswell_with_imbalance(), np.linspace(0, 3000, 31), refine=False)
    assert "AVC" not in plain.summary() and plain.avc_label == ""


def test_phase_plot_is_unwrapped():
    """Issue 11 item 7 (was: broken at each wrap, issue 14): one continuous curve per probe."""
    import matplotlib.pyplot as plt

    res = rotorsim.sweep(AVC, SPEEDS, avc=False, refine=False)
    fig = res.plot()
    ax_p = fig.axes[1]
    for line, r in zip(ax_p.get_lines(), res.readings.T):
        y = np.asarray(line.get_ydata(), float)
        # issue 23 item 10: no phase where the amplitude is zero (0 rpm), where it is undefined
        defined = np.abs(r) > 1e-9 * np.abs(r).max()
        assert not defined.all() and np.all(np.isnan(y[~defined]))
        y, r = y[defined], r[defined]
        assert np.all(np.isfinite(y)) and np.all(np.abs(np.diff(y)) < 180.0)   # no jump anywhere
        raw = np.rad2deg(np.angle(r))
        # the same angle everywhere (mod 360), counted independently of the plot code
        assert np.allclose(np.mod(y - raw + 180.0, 360.0) - 180.0, 0.0, atol=1e-9)
    plt.close(fig)


def test_campbell_numbers_modes_from_one_and_marks_backward_crossings():
    rig = friswell_with_imbalance()
    c = rotorsim.campbell(rig, np.linspace(0.0, 8000.0, 41))
    crit = c.to_dict()["critical_speeds"]
    text = c.summary()
    for item in (x for x in crit if x["harmonic"] == 1):
        line = next(ln for ln in text.splitlines() if f"{item['speed_rpm']:12.1f} rpm" in ln)
        assert f"mode {item['mode']} " in line + " "          # same number in JSON and print
        assert item["excited_by_imbalance"] is (item["whirl"] != "backward")
        assert ("imbalance does not excite" in line) is (item["whirl"] == "backward")
    assert min(x["mode"] for x in crit) == 1
    # the physics behind the mark: an imbalance sweep peaks at the forward crossing only
    back = next(x["speed_rpm"] for x in crit if x["whirl"] == "backward" and x["speed_rpm"] > 2000)
    fwd = next(x["speed_rpm"] for x in crit if x["whirl"] == "forward" and x["speed_rpm"] > 2000)
    s = np.linspace(0.9 * back, 1.1 * back, 201)
    amp = np.abs(rotorsim.sweep(rig, s, at=[0.5], refine=False).station("x=0.5 x"))
    assert np.all(np.diff(amp) > 0)                 # no peak at the backward crossing
    s = np.linspace(0.97 * fwd, 1.03 * fwd, 200)
    amp = np.abs(rotorsim.sweep(rig, s, at=[0.5], refine=False).station("x=0.5 x"))
    assert abs(s[np.argmax(amp)] - fwd) < 0.005 * fwd and amp.max() > 20 * amp[0]


def _headers():
    rig = friswell_with_imbalance()
    yield "sweep", rotorsim.sweep(rig, np.linspace(0, 3000, 11), at=[0.5, 1.25], refine=False).csv_table()[0]
    yield "avc sweep", rotorsim.sweep(AVC, SPEEDS[:5], avc=True, refine=False).csv_table()[0]
    yield "modes", rotorsim.modes(rig, 1000.0, count=4).csv_table()[0]
    yield "campbell", rotorsim.campbell(rig, np.linspace(0, 3000, 5), count=4).csv_table()[0]
    yield "stability", rotorsim.stability(rig, [0.0, 1000.0]).csv_table()[0]
    yield "critical map", rotorsim.critical_speed_map(rig, np.logspace(6, 8, 3)).csv_table()[0]
    from rotorsim.cli.cmd_actuator import ActuatorReport
    a = AVC.actuators[0]
    yield "actuator", ActuatorReport(a.name, a.type, a.model, np.array([1.0, 10.0])).csv_table()[0]


def test_csv_columns_follow_one_scheme():
    for what, header in _headers():
        bad = [h for h in header if not COLUMN.match(h)]
        assert not bad, f"{what}: {bad}"
    sweep_header = dict(_headers())["sweep"]
    assert "x_0.5_y_amplitude_m" in sweep_header and "x_1.25_x_phase_deg" in sweep_header
    assert "command_magnitude_n_per_v" in dict(_headers())["actuator"]


def test_print_result_is_short():
    res = rotorsim.sweep(AVC, np.linspace(0, 12000, 601), avc=True, refine=False)
    text = repr(res)
    assert len(text) < 700 and "\n" not in text
    assert "speed_rpm=<float64 array 601>" in text and "node_x=<complex128 array 601x22>" in text
    modes = rotorsim.modes(AVC, 1000.0)
    assert "frequency_hz=<float64 array 12>" in repr(modes) and len(repr(modes)) < 500
    assert len(str(rotorsim.stability(AVC, [0.0, 6000.0]))) < 500


def test_dir_lists_the_analyses():
    names = set(dir(rotorsim))
    assert {"modes", "campbell", "sweep", "stability", "runup", "critical_speed_map",
            "build", "frequency_response", "load_rig"} <= names
