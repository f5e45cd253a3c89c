"""What the figures a user reads show (issue 23 item 10): their content, not pixels."""
import numpy as np
import pytest

from rotorsim.analysis.campbell import CampbellResult
from rotorsim.plots.campbell import plot_campbell


def _campbell(whirls, top_hz=150.0):
    s = np.linspace(0.0, 12000.0, 7)
    f = np.column_stack([np.full_like(s, 40.0), np.linspace(100.0, top_hz, 7)])
    z = np.full_like(f, 0.02)
    return CampbellResult(speed_rpm=s, frequency_hz=f, damping_ratio=z,
                          whirl=[[w] * len(s) for w in whirls], rig_name="t")


def _legend_labels(ax):
    return [t.get_text() for t in ax.get_legend().get_texts()]


@pytest.mark.parametrize("whirls, expected", [
    (("forward", "backward"), ["forward", "backward"]),
    (("forward", "forward"), ["forward"]),
    (("mixed", "backward"), ["backward", "mixed"]),
])
def test_campbell_legend_lists_only_the_whirl_kinds_drawn(whirls, expected):
    fig = plot_campbell(_campbell(whirls))
    assert _legend_labels(fig.axes[0]) == expected
    import matplotlib.pyplot as plt
    plt.close(fig)


@pytest.mark.parametrize("top_hz", [150.0, 500.0])
def test_campbell_harmonic_label_is_inside_the_axes(top_hz):
    # 1X at 12000 rpm is 200 Hz: off the top of a 157.5 Hz axis, inside a 525 Hz one
    fig = plot_campbell(_campbell(("forward", "backward"), top_hz))
    ax = fig.axes[0]
    fig.canvas.draw()
    (label,) = [t for t in ax.texts if t.get_text() == "1X"]
    box = label.get_window_extent()
    axbox = ax.get_window_extent()
    assert axbox.x0 <= box.x0 and box.x1 <= axbox.x1 + 0.5
    assert axbox.y0 <= box.y0 and box.y1 <= axbox.y1 + 0.5
    import matplotlib.pyplot as plt
    plt.close(fig)


def _closed_loop(n_rotor=22):
    from rotorsim.analysis.closed_loop_campbell import ClosedLoopCampbellResult, Track
    s = [0.0, 6000.0, 12000.0]
    tracks = []
    for m in range(n_rotor):
        z = [0.01 * (m + 1)] * 3
        if m == 8:
            z = [0.006, 0.00066, 0.002]     # the NASA Lewis rig's least-damped mode 9
        tracks.append(Track(label=f"rotor mode {m + 1}", part="rotor", speed_rpm=s,
                            frequency_hz=[50.0 * (m + 1), 50.0 * (m + 1) + 5, 50.0 * (m + 1) + 9],
                            damping_ratio=z, share=[1.0] * 3, observability=[0.5] * 3,
                            controllability=[0.5] * 3, best_sensor=["p"] * 3, best_actuator=["a"] * 3))
    tracks.append(Track(label="controller", part="controller", speed_rpm=s, frequency_hz=[0.0] * 3,
                        damping_ratio=[1.0] * 3, share=[1.0] * 3, observability=[0.0] * 3,
                        controllability=[0.0] * 3, best_sensor=[""] * 3, best_actuator=[""] * 3))
    return ClosedLoopCampbellResult(speed_rpm=np.array(s), tracks=tracks, rig_name="t")


def test_closed_loop_campbell_rotor_tracks_all_look_different_and_legend_says_frequencies():
    import matplotlib.pyplot as plt
    from matplotlib.colors import to_rgb
    fig = _closed_loop().plot()
    ax_f = fig.axes[0]
    rotor = [ln for ln in ax_f.get_lines() if ln.get_label().startswith("rotor mode")]
    assert len(rotor) == 22
    looks = {(to_rgb(ln.get_color()), str(ln.get_linestyle())) for ln in rotor}
    assert len(looks) == 22            # tab20 alone would repeat modes 1 and 21
    labels = _legend_labels(ax_f)
    assert labels[0] == "rotor mode 1: 50->59 Hz" and labels[8] == "rotor mode 9: 450->459 Hz"
    assert labels[-1] == "controller"
    plt.close(fig)


def test_closed_loop_campbell_writes_the_least_damped_value():
    import matplotlib.pyplot as plt
    fig = _closed_loop().plot()
    ax_z = fig.axes[1]
    (note,) = [t.get_text() for t in ax_z.texts if "least damped" in t.get_text()]
    assert "rotor mode 9" in note and "0.00066" in note and "6000 rpm" in note
    plt.close(fig)


def _sweep():
    from rotorsim.analysis.sweep import SweepResult
    from rotorsim.plant.stations import Probe
    s = np.linspace(0.0, 6000.0, 13)
    w = s * np.pi / 30.0
    # a single-mode response ~ w^2 / (wn^2 - w^2 + 2i zeta wn w): zero at 0 rpm exactly
    wn, zeta = 300.0, 0.05
    x = 1e-6 * w**2 / (wn**2 - w**2 + 2j * zeta * wn * w)
    probes = [Probe("px", None, "x", np.array([0]), np.array([1.0])),
              Probe("py", None, "y", np.array([1]), np.array([1.0]))]
    return SweepResult(speed_rpm=s, node_positions=np.zeros(0), node_x=np.zeros((13, 0)),
                       node_y=np.zeros((13, 0)), probes=probes,
                       readings=np.column_stack([x, -1j * x]), rig_name="t")


def test_sweep_phase_is_not_drawn_where_the_amplitude_is_zero():
    import matplotlib.pyplot as plt
    from rotorsim.plots.sweep import masked_phase_deg
    r = _sweep().readings
    ph = masked_phase_deg(r[:, 1])
    assert np.isnan(ph[0]) and np.all(np.isfinite(ph[1:]))
    # independent: the y reading lags x by exactly 90 deg wherever it is defined
    np.testing.assert_allclose(masked_phase_deg(r[:, 0])[1:] - ph[1:], 90.0, atol=1e-9)
    fig = _sweep().plot()
    for line in fig.axes[1].get_lines():
        y = np.asarray(line.get_ydata(), float)
        assert np.isnan(y[0]) and np.all(np.isfinite(y[1:]))
    plt.close(fig)


def test_sweep_x_and_y_of_one_station_look_different():
    import matplotlib.pyplot as plt
    fig = _sweep().plot()
    px, py = [ln for ln in fig.axes[0].get_lines() if ln.get_label() in ("px", "py")]
    assert px.get_color() == py.get_color()                 # one station, one colour
    assert px.get_linestyle() == "-" and py.get_linestyle() == "--"
    assert px.get_linewidth() > py.get_linewidth()          # the dashed y is seen over the x
    plt.close(fig)


def _single_mode(r, zeta):
    # imbalance response of a single mode: r^2 / |1 - r^2 + 2i zeta r|, r = speed / critical
    return r**2 / np.abs(1 - r**2 + 2j * zeta * r)


def test_fig16_largest_is_a_peak_only_when_resolved():
    from rotorsim.reproduce.fig16 import largest, largest_sentence
    zeta = 0.05
    r = np.linspace(0.0, 2.0, 4001)
    m = largest(r * 6000.0, _single_mode(r, zeta))
    assert m["resolved_peak"] and not m["at_range_end"]
    # the maximum of r^2/|1 - r^2 + 2i zeta r| is at r = 1/sqrt(1 - 2 zeta^2), 1/(2 zeta sqrt(1 - zeta^2)) high
    assert m["at_rpm"] == pytest.approx(6000.0 / np.sqrt(1 - 2 * zeta**2), abs=1.5)
    assert m["amplitude_m"] == pytest.approx(1 / (2 * zeta * np.sqrt(1 - zeta**2)), rel=1e-6)
    assert "peak" in largest_sentence("without AVC", m) and "no peak" not in largest_sentence("x", m)


def test_fig16_names_a_range_end_maximum_as_such():
    from rotorsim.reproduce.fig16 import largest, largest_sentence
    r = np.linspace(0.0, 0.95, 400)           # the range stops short of the critical speed
    m = largest(r * 6000.0, _single_mode(r, 0.05))
    assert not m["resolved_peak"] and m["at_range_end"] and m["at_rpm"] == pytest.approx(5700.0)
    text = largest_sentence("with AVC", m)
    assert text.startswith("with AVC: largest") and "at the range end" in text and "no peak in the range" in text
    # a broad top just inside the range end (the NASA Lewis rig with AVC: 11940 of 12000 rpm)
    m = largest(np.linspace(0, 1.0, 50), np.r_[np.linspace(0, 1.0, 47), 0.9999, 0.9998, 0.9997])
    assert not m["resolved_peak"] and not m["at_range_end"]
    assert "% above the range end" in largest_sentence("with AVC", m)


def test_fig16_csv_columns_follow_the_scheme():
    import re
    from rotorsim.reproduce.fig16 import Fig16
    f = Fig16.__new__(Fig16)                  # the table only: no sweeps needed
    f.station, f.speeds = "disk_x", np.array([0.0, 1.0])
    f.steady_off = f.steady_on = np.zeros(2)
    f.runups = {True: (np.array([0.0, 1.0]), np.zeros(2), None)}
    header, rows = f.csv_table()
    assert header == ["speed_rpm", "disk_x_steady_without_avc_amplitude_m", "disk_x_steady_with_avc_amplitude_m",
                      "disk_x_runup_with_avc_envelope_m"]
    assert all(re.fullmatch(r"[A-Za-z0-9._-]+_(m|rpm)", h) for h in header)


def _study(constraints):
    from rotorsim.study.result import StudyResult
    rows = [{"case": k, "status": "ok", "controller.kp": float(k), "sweep.disk_x.peak_amplitude_m": 1e-5 * (k + 1),
             "stability.least_damping_ratio": 1e-3 * (k + 1)} for k in range(4)]
    return StudyResult(rows=rows, varied=["controller.kp"], columns=list(rows[0]), best=0,
                       objective="sweep.disk_x.peak_amplitude_m", constraints=constraints, source="command line")


def test_study_figure_title_names_the_objective_and_every_constraint():
    import matplotlib.pyplot as plt
    rules = (("stability.least_damping_ratio", ">=", 0.0006), ("margins.sensitivity_peak", "<=", 3.0),
             ("margins.gain_margin_db", ">=", 6.0))
    fig = _study(rules).plot()
    title = fig._suptitle.get_text()
    assert title.startswith("command line: 4 cases; least sweep.disk_x.peak_amplitude_m")
    for rule in ("stability.least_damping_ratio >= 0.0006", "margins.sensitivity_peak <= 3",
                 "margins.gain_margin_db >= 6"):
        assert rule in title
    from rotorsim.plots.base import MAX_LINE_CHARS
    assert max(map(len, title.split("\n"))) <= MAX_LINE_CHARS     # not cut by the figure's shortening
    plt.close(fig)
    fig = _study(()).plot()
    assert "subject to" not in fig._suptitle.get_text()
    plt.close(fig)


def test_study_scatter_draws_the_bound_of_a_constrained_result():
    import matplotlib.pyplot as plt
    fig = _study((("stability.least_damping_ratio", ">=", 0.0006),)).plot()
    damping_ax = fig.axes[1]                  # second headline: the least damping
    bounds = [ln for ln in damping_ax.get_lines() if ln.get_label() == ">= 0.0006"]
    assert len(bounds) == 1 and list(bounds[0].get_ydata()) == [0.0006, 0.0006]
    assert not [ln for ln in fig.axes[0].get_lines() if ln.get_label().startswith(">=")]
    plt.close(fig)
