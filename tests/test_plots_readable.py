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
