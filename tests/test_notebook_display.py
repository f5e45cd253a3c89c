"""Results display themselves in Jupyter: every result class the registry declares has
``_repr_png_`` (its plot, or the plant's drawing) and ``_repr_html_`` (its summary), and
``_repr_mimebundle_`` gives both from one figure.

The reference for each is the result's own ``summary()`` (the HTML shows it, escaped) and
``plot()`` (a PNG whose size is the figure's): what the command line prints and writes.
"""
import html
import io

import numpy as np
import pytest

import rotorsim
from rotorsim import registry

PNG = b"\x89PNG\r\n\x1a\n"
AVC = "rigs/nasa_lewis_avc.yaml"
FRISWELL = "rigs/friswell_5_9_1.yaml"
JOURNAL = "rigs/jeffcott_plain_journal.yaml"


def _rig(path):
    return rotorsim.load_rig(path)


# a small computed result of every declared analysis (seconds in all)
SMALL = {
    "sweep": lambda: rotorsim.sweep(_rig(AVC), np.linspace(0, 3000, 3), refine=False),
    "stability": lambda: rotorsim.stability(_rig(AVC), np.linspace(0, 3000, 3)),
    "runup": lambda: rotorsim.runup(_rig(AVC), 0.0, 600.0, 0.05, n_modes=6, steps_per_cycle=16),
    "modes": lambda: rotorsim.modes(_rig(FRISWELL), 1000.0, count=4),
    "margins": lambda: rotorsim.margins(_rig(AVC), [0.0, 3000.0], freq_hz=np.logspace(0, 3, 60)),
    "build": lambda: rotorsim.build(_rig(AVC)),
    "campbell": lambda: rotorsim.campbell(_rig(FRISWELL), np.linspace(0, 4000, 5), count=4),
    "critical_speed_map": lambda: rotorsim.critical_speed_map(_rig(FRISWELL), np.logspace(5, 8, 5), count=2),
    "frequency_response": lambda: rotorsim.frequency_response(_rig(AVC), 0.0, "ax1", "px", np.logspace(0, 3, 20),
                                                              loop="open"),
    "linearize": lambda: rotorsim.linearize(_rig(AVC), 1000.0),
    "closed_loop_campbell": lambda: rotorsim.closed_loop_campbell(_rig(AVC), [0.0, 3000.0]),
    "reduce_rotor": lambda: rotorsim.reduce_rotor(_rig(FRISWELL), n_modes=4),
    "bearing_table": lambda: rotorsim.bearing_table(rotorsim.build(_rig(JOURNAL)), "b1"),
    "draw": lambda: rotorsim.draw(_rig(AVC)),
}


def test_every_declared_analysis_has_a_small_case_here():
    assert set(SMALL) == set(registry.NAMES)


@pytest.mark.parametrize("name", registry.NAMES)
def test_a_result_displays_its_summary_and_plot(name):
    import matplotlib.pyplot as plt
    cls = registry.analysis(name).result_type()
    for method in ("_repr_png_", "_repr_html_", "_repr_mimebundle_"):
        assert callable(getattr(cls, method, None)), (cls.__name__, method)
    result = SMALL[name]()
    assert isinstance(result, cls)
    open_before = plt.get_fignums()
    page = result._repr_html_()
    assert isinstance(page, str) and page.startswith("<div") and page.endswith("</div>")
    text = result.summary() if hasattr(result, "summary") else repr(result)
    assert html.escape(text.splitlines()[0]) in page
    png = result._repr_png_()
    has_figure = hasattr(result, "plot") or name == "build"     # a plant shows its drawing
    if has_figure:
        assert png[:8] == PNG and f'src="data:image/png;base64,' in page
        import matplotlib.image as mpimg
        h, w = mpimg.imread(io.BytesIO(png)).shape[:2]
        assert w > 300 and h > 150
    else:
        assert png is None and "<img" not in page
    bundle = result._repr_mimebundle_()
    assert bundle["text/plain"] == repr(result) and bundle["text/html"].startswith("<div")
    assert (bundle.get("image/png", b"")[:8] == PNG) == has_figure
    assert plt.get_fignums() == open_before       # every figure rendered was closed


def test_a_rig_name_is_shown_as_text_not_markup():
    from rotorsim.rig import rig_from_dict
    import yaml
    raw = yaml.safe_load(open(FRISWELL))
    raw["name"] = "<script>x</script> & co"
    d = rotorsim.draw(rig_from_dict(raw, source="<test>"))
    page = d._repr_html_()
    assert "<script>" not in page and "&lt;script&gt;x&lt;/script&gt; &amp; co" in page


def test_ipython_shows_html_and_png_from_one_rendering(monkeypatch):
    shell = pytest.importorskip("IPython.core.interactiveshell").InteractiveShell.instance()
    result = SMALL["modes"]()
    calls = []
    real = type(result).plot
    monkeypatch.setattr(type(result), "plot", lambda self: calls.append(1) or real(self))
    data, _ = shell.display_formatter.format(result)
    assert data["image/png"][:8] == PNG and "<pre>" in data["text/html"] and len(calls) == 1
