"""``rotorsim draw`` and ``rotorsim.draw``: the drawing's geometry against the rig files.

The references are the rig files' own numbers (read here with yaml, not through rotorsim) and,
for the node numbering, Nelson and McVaugh (1976) as the rig's comments quote it: the disk at
node 5, the bearings at nodes 11 and 15.
"""
import json
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pytest
import yaml

import rotorsim
from rotorsim.cli import main
from tests.test_bearings_layer import bearing_plugins  # noqa: F401  (the plug-in bearing fixture)

RIGS = sorted(Path("rigs").glob("*.yaml"))


def _figure(rig, **kw):
    d = rotorsim.draw(rotorsim.load_rig(rig), **kw)
    fig = d.plot()
    fig.canvas.draw()
    return d, fig


def _gid(fig, prefix):
    """Artists whose gid starts with ``prefix`` (``section:``, ``bearing:``...), by gid."""
    return {a.get_gid(): a for a in fig.findobj(lambda a: (a.get_gid() or "").startswith(prefix))}


def _x(artist):
    return float(np.asarray(artist.get_xdata(), float)[0])


def _rect(patch):
    return patch.get_x(), patch.get_y(), patch.get_width(), patch.get_height()


def test_friswell_sections_and_disks_are_the_rig_files_to_scale():
    raw = yaml.safe_load(open("rigs/friswell_5_9_1.yaml"))
    d, fig = _figure("rigs/friswell_5_9_1.yaml")
    sec = raw["shaft"][0]
    x, y, w, h = _rect(_gid(fig, "section:")["section:0"])
    assert (x, w) == pytest.approx((0.0, sec["length"]), abs=1e-12)
    assert (y, h) == pytest.approx((-sec["od"] / 2, sec["od"]), abs=1e-12)
    disks = _gid(fig, "disk:")
    for k in raw["disks"]:
        x, y, w, h = _rect(disks[f"disk:{k['name']}"])
        # drawn from the built element's m, Ip, Id: the rig's geometry comes back
        assert h == pytest.approx(k["od"], rel=1e-9) and w == pytest.approx(k["width"], rel=1e-9)
        assert x + w / 2 == pytest.approx(k["x"], abs=1e-12)
    assert d.vertical_scale == 1.0 and "drawn to scale" in fig.axes[0].get_title()
    plt.close(fig)


def test_nelson_mcvaugh_stepped_shaft_and_node_numbers():
    raw = yaml.safe_load(open("rigs/nelson_mcvaugh.yaml"))
    runs = []        # consecutive sections of equal diameters are one drawn section
    x = 0.0
    for s in raw["shaft"]:
        key = (s["od"], s.get("id", 0.0))
        if runs and tuple(runs[-1][2:]) == key:
            runs[-1][1] = x + s["length"]
        else:
            runs.append([x, x + s["length"], *key])
        x += s["length"]
    d, fig = _figure("rigs/nelson_mcvaugh.yaml", nodes=True)
    sections = _gid(fig, "section:")
    assert len(sections) == len(runs) == 14
    for i, (x0, x1, od, inner) in enumerate(runs):
        px, py, w, h = _rect(sections[f"section:{i}"])
        assert (px, px + w, h) == pytest.approx((x0, x1, od), abs=1e-12)
        bore = _gid(fig, "bore:").get(f"bore:{i}")
        assert (bore.get_height() if bore else 0.0) == pytest.approx(inner, abs=1e-12)
    nodes = {int(g.split(":")[1]): _x(a) for g, a in _gid(fig, "node:").items()}
    assert len(nodes) == 19
    assert nodes[5] == pytest.approx(raw["disks"][0]["x"])
    assert [nodes[11], nodes[15]] == pytest.approx([b["x"] for b in raw["bearings"]])
    plt.close(fig)


def test_nasa_one_marker_per_bearing_sensor_actuator_at_its_station():
    raw = yaml.safe_load(open("rigs/nasa_lewis_avc.yaml"))
    d, fig = _figure("rigs/nasa_lewis_avc.yaml")
    bearings = {b["name"]: b["x"] for b in raw["bearings"]}
    marks = _gid(fig, "bearing:")
    assert {g: _x(a) for g, a in marks.items()} == {f"bearing:{n}": pytest.approx(x) for n, x in bearings.items()}
    housing = _gid(fig, "housing:")["housing:b2"]
    assert housing.get_x() + housing.get_width() / 2 == pytest.approx(bearings["b2"])

    def station_x(entry):
        on = entry.get("on", entry.get(True))       # plain yaml reads the key `on` as True
        return bearings[on.split(":")[1]] if on else entry["x"]

    for kind, key in (("sensor", "sensors"), ("actuator", "actuators")):
        marks = _gid(fig, f"{kind}:")
        assert len(marks) == len(raw[key])
        for e in raw[key]:
            assert _x(marks[f"{kind}:{e['name']}"]) == pytest.approx(station_x(e)), e["name"]
    assert [a["direction"] for a in d.actuators] == [a["direction"] for a in raw["actuators"]]
    assert [a["housing"] for a in d.actuators] == ["b2"] * 4
    (star,) = _gid(fig, "imbalance:").values()
    assert _x(star) == pytest.approx(raw["imbalance"][0]["x"])
    assert d.imbalances[0]["amount_kg_m"] == pytest.approx(raw["imbalance"][0]["amount"])
    texts = [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    assert "actuator: piezohydraulic" in texts and "bearing housing (mass)" in texts
    plt.close(fig)


def test_the_drawing_is_of_the_built_model_not_the_file():
    # a sensor moved by an override is drawn where the plant has it
    rig = rotorsim.load_rig("rigs/nasa_lewis_avc.yaml", overrides={"sensors[2].x": 0.3})
    d = rotorsim.draw(rig)
    assert [s["x_m"] for s in d.sensors if s["name"] == "disk_x"] == [pytest.approx(0.3)]
    assert 0.3 in [pytest.approx(x) for x in d.node_x_m]
    # a plant drawn is the same drawing
    assert rotorsim.draw(rotorsim.build(rig)).to_dict() == d.to_dict()


def test_bearing_types_magnetic_bearings_supports_and_the_stretch_are_labelled():
    d, fig = _figure("rigs/jeffcott_plain_journal.yaml")
    assert [b["type"] for b in d.bearings] == ["plain_journal"] * 2
    assert "bearing: plain_journal" in [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    plt.close(fig)
    d, fig = _figure("rigs/amb_jeffcott.yaml")
    assert {a["type"] for a in d.actuators} == {"magnetic_bearing"}
    assert {g: _x(a) for g, a in _gid(fig, "actuator:").items()} == \
        {"actuator:m1x": 0.0, "actuator:m1y": 0.0, "actuator:m2x": pytest.approx(0.4), "actuator:m2y": pytest.approx(0.4)}
    assert [a["direction"] for a in d.actuators] == ["x", "y", "x", "y"]
    plt.close(fig)
    # 1 m x 50 mm: stretched 5 times (the aspect of the axes), and the figure says so
    d, fig = _figure("rigs/simply_supported.yaml")
    assert d.vertical_scale == 5.0 and fig.axes[0].get_aspect() == 5.0
    assert "stretched x5" in fig.axes[0].get_title() and "stretched x5" in fig.axes[0].get_ylabel()
    assert sorted(p.get_xy()[0][0] for p in _gid(fig, "support:").values()) == pytest.approx([0.0, 1.0])
    plt.close(fig)


@pytest.mark.parametrize("path", RIGS, ids=[p.stem for p in RIGS])
def test_every_shipped_rig_draws_one_piece_per_component(path, tmp_path):
    rig = rotorsim.load_rig(path)
    assert main(["draw", str(path), "--out", str(tmp_path), "--nodes"]) == 0
    assert (tmp_path / "draw.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    svg = (tmp_path / "draw.svg").read_text()
    assert svg.lstrip().startswith("<?xml") and "</svg>" in svg
    import xml.etree.ElementTree as ET
    ET.fromstring(svg.encode())                      # well-formed, texts kept as text
    assert rig.name.split()[0] in svg
    data = json.loads((tmp_path / "draw.json").read_text())
    for key, n in (("disks", len(rig.disks)), ("bearings", len(rig.bearings)), ("supports", len(rig.supports)),
                   ("sensors", len(rig.sensors)), ("actuators", len(rig.actuators)),
                   ("housings", sum(b.housing is not None for b in rig.bearings))):
        assert len(data[key]) == n, key
        for item in data[key]:       # each piece is in the SVG under its gid
            assert f'id="{key[:-1]}:{item.get("name", item.get("bearing", ""))}' in svg or key == "supports"
    assert data["length_m"] == pytest.approx(rig.length)


def test_a_bad_rig_exits_2_with_its_key_path_and_writes_nothing(tmp_path, capsys):
    raw = yaml.safe_load(open("rigs/friswell_5_9_1.yaml"))
    raw["disks"][0]["x"] = 7.0
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump(raw))
    out = tmp_path / "out"
    assert main(["draw", str(bad), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert "disks[0].x" in err and "Traceback" not in err
    assert not out.exists()


def test_a_render_that_fails_leaves_no_files(tmp_path, monkeypatch):
    import rotorsim.io as rio

    def broken(fig):
        raise RuntimeError("svg backend broke")
    monkeypatch.setattr(rio, "svg_bytes", broken)
    assert main(["draw", "rigs/friswell_5_9_1.yaml", "--out", str(tmp_path)]) == 1
    assert list(tmp_path.iterdir()) == []


def test_check_points_at_draw(capsys):
    assert main(["check", "rigs/friswell_5_9_1.yaml"]) == 0
    lines = [ln for ln in capsys.readouterr().out.splitlines() if "rotorsim draw" in ln]
    assert len(lines) == 1 and "rigs/friswell_5_9_1.yaml" in lines[0]


def test_the_report_shows_the_drawing_after_its_title_page():
    import yaml as _yaml
    from rotorsim.analysis.report import report
    from rotorsim.plots.report_pages import pages
    from rotorsim.rig import rig_from_dict
    data = _yaml.safe_load(open("rigs/friswell_5_9_1.yaml"))
    data["analysis"].update(operating={"min_rpm": 1000, "max_rpm": 2000, "trip_rpm": 2100})
    with pytest.warns(RuntimeWarning):      # the undamped rotor's peaks (the report says so)
        figs = pages(report(rig_from_dict(data, source="<friswell>")))
    drawn = _gid(figs[1], "disk:")
    assert sorted(drawn) == ["disk:d1", "disk:d2"] and "rotorsim draw" in figs[1].axes[0].get_title()
    for f in figs:
        plt.close(f)


def test_a_lumped_mass_and_summed_imbalance_are_drawn_as_the_model_has_them():
    raw = yaml.safe_load(open("rigs/friswell_5_9_1.yaml"))
    raw["disks"][0] = {"name": "m", "x": 0.5, "mass": 5.0, "Ip": 0.0, "Id": 0.0}
    raw["imbalance"] = [{"x": 1.0, "amount": 1e-4}, {"x": 1.0, "amount": 1e-4, "phase_deg": 90.0}]
    from rotorsim.rig import rig_from_dict
    d = rotorsim.draw(rig_from_dict(raw, source="<lumped>"))
    assert d.disks[0]["od_m"] is None and "lumped mass" in " ".join(d.notes)
    # two imbalances at one node are one force: |1e-4 + 1e-4 i| at 45 degrees
    assert d.imbalances == [{"x_m": 1.0, "amount_kg_m": pytest.approx(np.sqrt(2) * 1e-4),
                             "phase_deg": pytest.approx(45.0)}]
    fig = d.plot()
    assert "lumped mass (Ip too small for a disk)" in [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    plt.close(fig)


def test_the_radial_stretch_rule():
    from rotorsim.analysis.drawing import vertical_scale
    # at most 6 lengths per largest diameter on the page, in steps of 1, 2, 5
    assert [vertical_scale(L, D) for L, D in ((1.5, 0.35), (0.6, 0.1), (1.0, 0.05), (1.0, 0.02), (10.0, 0.01))] \
        == [1.0, 1.0, 5.0, 10.0, 200.0]


def test_a_plugin_bearing_is_drawn_with_its_type_and_marked_plugin(bearing_plugins):
    from rotorsim.rig import rig_from_dict
    rig = rig_from_dict({
        "name": "plug-in", "materials": {"steel": {"E": 2.0e11, "nu": 0.3, "rho": 7800.0}},
        "shaft": [{"length": 1.0, "od": 0.05, "material": "steel", "elements": 4}],
        "bearings": [{"name": "a", "x": 0.0, "type": "rst_spring", "params": {"k": 2.0e6}},
                     {"name": "b", "x": 1.0, "kxx": 1e7, "kyy": 1e7}]})
    d = rotorsim.draw(rig)
    assert [(b["name"], b["type"]) for b in d.bearings] == [("a", "rst_spring"), ("b", "coefficients")]
    fig = d.plot()
    texts = [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    assert "bearing: rst_spring (plug-in)" in texts and "bearing: coefficients" in texts
    assert "a\nrst_spring" in [t.get_text() for t in fig.axes[0].texts]
    plt.close(fig)
