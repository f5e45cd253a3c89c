"""``rotorsim report`` (issue 11 item 6): the PDF's sections, its JSON and Markdown twins,
the --json shape, the operating range from the rig or the command line, refusals.

The numbers in the report come from the analyses tested elsewhere (tests/test_api617.py,
tests/test_sweep_peaks.py); here: that the report carries them through, and one
separation margin recomputed by hand from the report's own critical speed and AF.
"""
import json
import re

import numpy as np
import pytest
import yaml

import rotorsim
from rotorsim.analysis import api617
from rotorsim.analysis.report import report
from rotorsim.cli import main
from rotorsim.plots.report_pages import markdown
from rotorsim.rig import rig_from_dict

FRISWELL_SECTIONS = ("Table 1. Rig summary", "Figure 1. Undamped critical speed map", "Figure 2. Campbell",
                     "Table 2. Damped modes", "Figure 3a. Mode shapes", "Figure 4. API unbalance responses",
                     "Table 3. Criticals", "Table 4. Scaled response")


def _page_count(pdf: bytes) -> int:
    return len(re.findall(rb"/Type\s*/Page[^s]", pdf))


def _friswell(tmp_path, extra=None):
    data = yaml.safe_load(open("rigs/friswell_5_9_1.yaml"))
    data["analysis"].update(extra or {})
    path = tmp_path / "friswell.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


OPERATING = {"min_rpm": 1500, "max_rpm": 2200, "trip_rpm": 2400}
STAGE = {"x": 0.75, "power_w": 1e5, "diameter_m": 0.3, "width_m": 0.02, "density_ratio": 1.4}


def test_report_numbers_of_friswell():
    data = yaml.safe_load(open("rigs/friswell_5_9_1.yaml"))
    data["analysis"].update(operating=OPERATING)
    res = report(rig_from_dict(data, source="<friswell>"))
    d = res.to_dict()
    assert d["level1"] is None
    # the two forward criticals of Friswell 5.9.1 (Campbell: 830 and 2756 rpm), undamped
    speeds = [c["speed_rpm"] for c in d["criticals"]]
    assert speeds == pytest.approx([829.9, 2756.1], abs=0.5)
    for c in d["criticals"]:
        assert set(c) == {"speed_rpm", "station", "amplification_factor", "separation_margin_pct",
                          "required_margin_pct", "pass"}
        assert c["amplification_factor"] is None                      # undamped: no finite AF
    # 2756 rpm is 25.3 % above 2200 rpm; an unbounded AF needs 26 %: fails, and the verdict says where
    top = d["criticals"][1]
    assert top["separation_margin_pct"] == pytest.approx(100 * (top["speed_rpm"] - 2200) / 2200)
    assert top["required_margin_pct"] == 26.0 and top["pass"] is False
    assert "Table 3, row 2" in d["verdict"]
    # Ur from the static loads (the rotor's weight on its journals) at the maximum continuous speed
    assert res.cases[0].unbalance_kg_m == pytest.approx(6350e-6 * sum(d["bearing_static_loads_kg"].values()) / 2200)
    assert d["total_mass_kg"] == pytest.approx(api617.total_mass_kg(rotorsim.build(res_rig(data))))
    md = markdown(res)
    assert "## Table 3. Criticals" in md and "Table 3, row 2" in md


def res_rig(data):
    return rig_from_dict(data, source="<friswell>")


@pytest.mark.slow
def test_report_of_friswell_has_every_section(tmp_path, capsys):
    rig = _friswell(tmp_path, {"operating": OPERATING, "clearances": [{"x": 0.0, "diametral_m": 2e-4}],
                               "level1": {"stages": [STAGE]}})
    out = tmp_path / "out"
    assert main(["report", str(rig), "--out", str(out), "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert set(d) == {"criticals", "level1", "verdict"}
    assert set(d["level1"]) == {"qa_n_per_m", "q0_n_per_m", "log_dec_at_qa", "verdict"}
    assert d["level1"]["qa_n_per_m"] == pytest.approx(1e5 * 3 * 9.55 * 1.4 / (0.3 * 0.02 * 2200))
    assert {p.name for p in out.iterdir()} == {"report.pdf", "report.json", "report.md"}
    pdf = (out / "report.pdf").read_bytes()
    assert pdf.startswith(b"%PDF")
    full = json.loads((out / "report.json").read_text())
    assert _page_count(pdf) == len(full["pdf_pages"])
    text = "\n".join(line for page in full["pdf_pages"] for line in page)
    for section in FRISWELL_SECTIONS + ("Figure 5. Level I stability", "Table 5. Level I"):
        assert section in text, section
    assert len(full["clearances"]) == 1 and full["criticals"] == d["criticals"]


def test_operating_range_from_the_command_line_and_refusals(tmp_path, capsys):
    rig = _friswell(tmp_path)
    assert main(["report", str(rig)]) == 2
    assert "analysis.operating" in capsys.readouterr().err
    assert main(["report", str(rig), "--min-rpm", "3000", "--max-rpm", "2000"]) == 2
    assert "--max-rpm: found 2000.0; expected a speed >= --min-rpm" in capsys.readouterr().err   # the flags, issue 22
    bad = _friswell(tmp_path, {"operating": {"min_rpm": 100, "max_rpm": 50}})
    assert main(["report", str(bad)]) == 2
    assert "analysis.operating.max_rpm" in capsys.readouterr().err


@pytest.mark.slow
def test_report_of_the_avc_rig_has_the_closed_loop_pages(tmp_path):
    out = tmp_path / "out"
    assert main(["report", "rigs/nasa_lewis_avc.yaml", "--min-rpm", "3000", "--max-rpm", "9000",
                 "--trip-rpm", "9900", "--out", str(out)]) == 0
    d = json.loads((out / "report.json").read_text())
    assert d["closed_loop_unstable_ranges_rpm"] == []
    text = "\n".join(line for page in d["pdf_pages"] for line in page)
    assert "Figure 6. Closed-loop stability" in text and "loop closed" in (out / "report.md").read_text()
    (c,) = d["criticals"]
    m = api617.margin(c["speed_rpm"], c["amplification_factor"], 3000, 9000)
    assert (m.separation_margin_pct, m.required_margin_pct) == pytest.approx(
        (c["separation_margin_pct"], c["required_margin_pct"]))


def test_clearance_check_against_an_independent_sweep():
    data = yaml.safe_load(open("rigs/housing_example.yaml"))
    data["analysis"] = {"operating": {"min_rpm": 1000, "max_rpm": 2000},
                        "clearances": [{"x": 0.5, "diametral_m": 3e-4}]}
    res = report(rig_from_dict(data, source="<housing>"))
    (case,) = res.cases                     # no critical below 2500 rpm: one response over the range
    assert case.critical_rpm is None and "no damped critical speed" in res.notes[-1]
    # Ur from the rig's journal loads at 2000 rpm, placed at the report's antinode, swept by hand
    loads = api617.bearing_static_loads_kg(rotorsim.build(rig_from_dict(data, source="<housing>")))
    ur = 6350e-6 * sum(loads.values()) / 2000
    hand = dict(data, imbalance=[{"x": case.x, "amount": ur}])
    sw = rotorsim.sweep(rig_from_dict(hand, source="<hand>"), np.linspace(0, 2000, 201), at=[0.5], refine=False)
    from rotorsim.analysis.sweep import orbit_axes
    a = 2 * orbit_axes(sw.station("x=0.5 x"), sw.station("x=0.5 y"))[0]
    (c,) = res.clearances
    assert c["scaled_m"] == pytest.approx(res.scc * a.max(), rel=1e-3)
    assert c["allowed_m"] == pytest.approx(0.75 * 3e-4) and c["pass"] == (c["scaled_m"] < c["allowed_m"])
    assert res.avl_m == pytest.approx(25.4e-6)                           # N = 2000 < 12000 rpm
