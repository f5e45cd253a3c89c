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


def _shipped(name):
    """A shipped rig without its report keys: each test here gives its own (the rigs' own
    are run by tests/test_shipped_rigs_commands.py)."""
    data = yaml.safe_load(open(f"rigs/{name}.yaml"))
    for key in ("operating", "clearances", "level1"):
        data["analysis"].pop(key, None)
    return data


def _friswell(tmp_path, extra=None):
    data = _shipped("friswell_5_9_1")
    data["analysis"].update(extra or {})
    path = tmp_path / "friswell.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


OPERATING = {"min_rpm": 1500, "max_rpm": 2200, "trip_rpm": 2400}
STAGE = {"x": 0.75, "power_w": 1e5, "diameter_m": 0.3, "width_m": 0.02, "density_ratio": 1.4}


def test_report_numbers_of_friswell():
    data = _shipped("friswell_5_9_1")
    data["analysis"].update(operating=OPERATING)
    res = report(rig_from_dict(data, source="<friswell>"))
    d = res.to_dict()
    assert d["level1"] is None
    # the two forward criticals of Friswell 5.9.1 (Campbell: 830 and 2756 rpm), undamped
    speeds = [c["speed_rpm"] for c in d["criticals"]]
    assert speeds == pytest.approx([829.9, 2756.1], abs=0.5)
    for c in d["criticals"]:
        assert set(c) == {"speed_rpm", "station", "unbalance_x_m", "unbalance_g_mm", "unbalance_w_kg",
                          "unbalance_basis", "amplification_factor", "separation_margin_pct",
                          "required_margin_pct", "pass"}
        assert c["amplification_factor"] is None                      # undamped: no finite AF
    # 2756 rpm is 25.3 % above 2200 rpm; an unbounded AF needs 26 %: fails, and the verdict says where
    top = d["criticals"][1]
    assert top["separation_margin_pct"] == pytest.approx(100 * (top["speed_rpm"] - 2200) / 2200)
    assert top["required_margin_pct"] == 26.0 and top["pass"] is False
    assert d["verdict"] == "fail" and d["failed"] == ["separation margin of the critical at 2756 rpm (Table 3, row 2)"]
    # no clearances, no level I stages: named as not assessed, with why
    assert [a["item"] for a in d["not_assessed"]] == [
        "scaled response against the running clearances (Table 4)", "level I stability (Table 5)"]
    # 2 Ur, Ur = 6350 W / N g mm with W the rotor's weight (the sum of the journals' signed loads)
    w = sum(d["bearing_static_loads_kg"].values())
    assert w == pytest.approx(d["total_mass_kg"], rel=1e-9)
    assert res.cases[0].unbalance_kg_m == pytest.approx(2 * 6350e-6 * w / 2200)
    assert d["unbalance"] == pytest.approx({"multiple_of_ur": 2.0, "w_kg": w, "ur_g_mm": 6350 * w / 2200,
                                            "applied_g_mm": 2 * 6350 * w / 2200})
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
    assert set(d) == {"criticals", "level1", "verdict", "failed", "not_assessed"}
    assert set(d["level1"]) == {"qa_n_per_m", "q0_n_per_m", "log_dec_at_qa", "verdict", "loop", "q0_pole",
                                "at_qa_pole"}
    assert d["level1"]["loop"] == "no controller"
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
    err = capsys.readouterr().err
    # the flags given are named, not a rig key, and the trip speed defaulted says so
    assert "--min-rpm and --max-rpm" in err and "0 < min_rpm <= max_rpm <= trip_rpm" in err
    assert "analysis.operating" not in err and "not given" not in err   # no trip speed was given: none named
    assert main(["report", str(rig), "--min-rpm", "1000", "--max-rpm", "3000", "--trip-rpm", "2000"]) == 2
    assert "--max-rpm and --trip-rpm" in capsys.readouterr().err
    bad = _friswell(tmp_path, {"operating": {"min_rpm": 100, "max_rpm": 50}})
    assert main(["report", str(bad)]) == 2
    assert "analysis.operating.max_rpm" in capsys.readouterr().err


@pytest.mark.slow
def test_report_of_the_avc_rig_has_the_closed_loop_pages(tmp_path):
    """The closed loop and the controller failed, each judged and labelled (issue 18 item 3)."""
    out = tmp_path / "out"
    rig = tmp_path / "avc.yaml"
    rig.write_text(yaml.safe_dump(_shipped("nasa_lewis_avc")))
    assert main(["report", str(rig), "--min-rpm", "3000", "--max-rpm", "9000",
                 "--trip-rpm", "9900", "--out", str(out)]) == 0
    d = json.loads((out / "report.json").read_text())
    # issue 18 item 3: no level I stages and no clearances were given: never "pass"
    assert d["verdict"] in ("fail", "incomplete")
    assert {a["item"] for a in d["not_assessed"]} == {"scaled response against the running clearances (Table 4)",
                                                      "level I stability (Table 5)"}
    loops = [s["loop"] for s in d["loop_states"]]
    assert loops == ["loop closed (AVC on)", "controller failed (zero command)"]
    for state in d["loop_states"]:
        assert any(v["item"].endswith(f"[{state['loop']}]") for v in d["verdicts"])
        for c in state["criticals"]:
            m = api617.margin(c["speed_rpm"], c["amplification_factor"], 3000, 9000)
            assert (m.separation_margin_pct, m.required_margin_pct, m.passed) == pytest.approx(
                (c["separation_margin_pct"], c["required_margin_pct"], c["pass"]))
    # the verdict is fail exactly when some check failed, and the failures are the failed checks
    assert d["failed"] == [f"{v['item']} ({v['where']})" for v in d["verdicts"] if not v["pass"]]
    assert d["verdict"] == ("fail" if d["failed"] else "incomplete")
    assert d["closed_loop_unstable_ranges_rpm"] == d["loop_states"][0]["unstable_ranges_rpm"] == []
    # signed static loads (lever rule: -0.490 kg on b1) and 2 Ur from the rotor's 7.975 kg
    assert d["bearing_static_loads_kg"]["b1"] == pytest.approx(-0.4900516, abs=1e-6)
    assert d["unbalance"]["w_kg"] == pytest.approx(7.97535, abs=1e-4)
    assert d["unbalance"]["applied_g_mm"] == pytest.approx(2 * 6350 * 7.97535 / 9000, rel=1e-5)
    text = "\n".join(line for page in d["pdf_pages"] for line in page)
    for fig in ("Figure 6a. Stability over speed (loop closed (AVC on))",
                "Figure 6b. Stability over speed (controller failed (zero command))",
                "Table 3b. Criticals (controller failed (zero command))"):
        assert fig in text, fig
    md = (out / "report.md").read_text()
    assert f"**Verdict: {d['verdict'].upper()}**" in md and "NOT ASSESSED: level I stability" in md


def test_clearance_check_against_an_independent_sweep():
    data = yaml.safe_load(open("rigs/housing_example.yaml"))
    data["analysis"] = {"operating": {"min_rpm": 1000, "max_rpm": 2000},
                        "clearances": [{"x": 0.5, "diametral_m": 3e-4}]}
    res = report(rig_from_dict(data, source="<housing>"))
    (case,) = res.cases                     # no critical below 2500 rpm: one response over the range
    assert case.critical_rpm is None and "no damped critical speed" in res.notes[-1]
    # Ur from the rig's journal loads at 2000 rpm, placed at the report's antinode, swept by hand
    ur = 2 * 6350e-6 * api617.total_mass_kg(rotorsim.build(rig_from_dict(data, source="<housing>"))) / 2000
    hand = dict(data, imbalance=[{"x": case.x, "amount": ur}])
    sw = rotorsim.sweep(rig_from_dict(hand, source="<hand>"), np.linspace(0, 2000, 201), at=[0.5], refine=False)
    from rotorsim.analysis.sweep import orbit_axes
    a = 2 * orbit_axes(sw.station("x=0.5 x"), sw.station("x=0.5 y"))[0]
    (c,) = res.clearances
    assert c["scaled_m"] == pytest.approx(res.scc * a.max(), rel=1e-3)
    assert c["allowed_m"] == pytest.approx(0.75 * 3e-4) and c["pass"] == (c["scaled_m"] < c["allowed_m"])
    assert res.avl_m == pytest.approx(25.4e-6)                           # N = 2000 < 12000 rpm
    # clearances given, no level I stages: incomplete, and it says why
    assert res.verdict == ("fail" if res.failed else "incomplete")
    assert res.not_assessed == [("level I stability (Table 5)", "no stage data given (analysis.level1.stages)")]


def _page_texts(fig) -> str:
    return "\n".join(str(t.get_text()) for t in fig.findobj(lambda a: hasattr(a, "get_text")))


def test_first_page_says_incomplete_and_what_was_not_assessed():
    from rotorsim.plots.report_pages import pages
    data = _shipped("friswell_5_9_1")
    data["analysis"].update(operating={"min_rpm": 1000, "max_rpm": 2000, "trip_rpm": 2100})
    res = report(rig_from_dict(data, source="<friswell>"))
    assert res.verdict == "incomplete" and not res.failed          # 830 and 2756 rpm both clear 1000..2000
    figs = pages(res)
    first = " ".join(_page_texts(figs[0]).split())          # the page's wrapped lines, joined
    assert "Verdict: INCOMPLETE" in first
    assert len(res.not_assessed) == 2
    for what, why in res.not_assessed:
        assert " ".join(f"NOT ASSESSED {what}: {why}".split()) in first
    import matplotlib.pyplot as plt
    for f in figs:
        plt.close(f)


def test_report_of_the_simply_supported_shaft_says_the_map_is_not_applicable(tmp_path, capsys):
    out = tmp_path / "out"
    assert main(["report", "rigs/simply_supported.yaml", "--min-rpm", "1000", "--max-rpm", "3000",
                 "--out", str(out), "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["verdict"] == "incomplete"
    (cm,) = [a for a in d["not_assessed"] if a["item"].startswith("undamped critical speed map")]
    assert "no bearings" in cm["why"]
    full = json.loads((out / "report.json").read_text())
    assert full["bearing_static_loads_kg"] == {} and full["criticals"] == []
    assert full["models"]["critical_speed_map"] == "not applicable (no bearings)"


@pytest.mark.parametrize("mass,code", [(-5.0, 2), (-0.05, 0)])
def test_a_negative_bearing_mass_is_refused_or_reported(tmp_path, capsys, mass, code):
    # -5 kg at x = 0 outweighs the shaft's own 1.3 kg there: an indefinite mass matrix;
    # -0.05 kg does not: a rotor with a positive mass, reported
    data = _shipped("friswell_5_9_1")
    data["bearings"][0].update(mxx=mass, myy=mass)
    data["analysis"].update(operating={"min_rpm": 1000, "max_rpm": 2000})
    path = tmp_path / "neg.yaml"
    path.write_text(yaml.safe_dump(data))
    assert main(["report", str(path), "--json"]) == code
    cap = capsys.readouterr()
    if code == 2:
        assert "bearings[0].mxx" in cap.err and "positive definite" in cap.err and "Traceback" not in cap.err
    else:
        assert json.loads(cap.out)["verdict"] in ("pass", "fail", "incomplete")


def test_report_of_the_simply_supported_shaft_finds_its_critical():
    # Euler-Bernoulli pinned-pinned: w1 = (pi / L)^2 sqrt(E I / (rho A)), I / A = d^2 / 16, L = 1 m;
    # Timoshenko's shear and the synchronous whirl's gyroscopic stiffening move it by under 0.5 %
    w1 = np.pi ** 2 * np.sqrt(2.1e11 * 0.05 ** 2 / 16 / 7800.0)
    res = report(rig_from_dict(_shipped("simply_supported"), source="<simply>"), 3000, 6000, 6500)
    (c,) = res.criticals()
    assert c["speed_rpm"] == pytest.approx(w1 * 60 / (2 * np.pi), rel=5e-3)
    assert c["station"] == "x=0.5" and c["unbalance_x_m"] == 0.5       # read and placed mid-span
    assert res.verdict == "fail" and res.failed == [f"separation margin of the critical at "
                                                    f"{c['speed_rpm']:.0f} rpm (Table 3, row 1)"]


def test_report_level1_for_both_loop_states_is_the_stability_onset():
    from level1_helpers import N, STAGES, onset_by_bearings, two_disk
    rig = two_disk(analysis={"operating": {"min_rpm": 2000, "max_rpm": N, "trip_rpm": 3300},
                              "level1": {"stages": STAGES}})
    res = report(rig)
    qa = res.level1.qa_n_per_m
    d = res.to_dict()
    for state, avc in zip(d["loop_states"], (True, False)):
        assert state["level1"]["loop"] == state["loop"]
        assert state["level1"]["q0_n_per_m"] == pytest.approx(onset_by_bearings(avc, 10 * qa), rel=1e-6)
    assert [v["where"] for v in d["verdicts"] if v["item"].startswith("level I")] == ["Table 5a", "Table 5b"]
    md = markdown(res)
    assert "## Table 5a. Level I stability (API 617), loop closed (AVC on)" in md
    assert "## Table 5b. Level I stability (API 617), controller failed (zero command)" in md


def test_an_overhung_mode_gets_2_ur_of_the_overhung_mass():
    # API 617: for a mode whose largest deflection is at the shaft's end, W is the overhung
    # mass (the rotor outboard of the bearing): here the 0.1 m of 25 mm shaft beyond b2 and the
    # 6 kg disk, by hand
    import sys
    sys.path.insert(0, "tests")
    from test_api617 import _overhung
    overhung = 7830.0 * np.pi / 4 * 0.025 ** 2 * 0.1 + 6.0
    res = report(_overhung(), 3000, 4000, 4200)
    (c,) = res.criticals()                                  # the disk's mode near 2050 rpm
    assert c["unbalance_x_m"] == 0.5 and c["unbalance_basis"] == "overhung mass outboard of x = 0.4 m"
    assert c["unbalance_w_kg"] == pytest.approx(overhung, rel=1e-12)
    assert c["unbalance_g_mm"] == pytest.approx(2 * 6350 * overhung / 4000, rel=1e-12)
    # a mode between the bearings takes the rotor's mass
    total = api617.total_mass_kg(rotorsim.build(_overhung()))
    assert api617.unbalance_weight_kg(_overhung(), 0.2, total) == (total, "the rotor's mass (sum of the journal loads)")


def test_level1_between_2_and_10_lists_the_gas_density_chart_as_not_assessed():
    # a Jeffcott rotor (rigid shaft, 2 x 1e6 N/m, 2 x 1000 N s/m): Q0 = c w in closed form;
    # the stage's power makes qA = Q0 / 4, so level I passes on Q0/qA and log dec, and API 617
    # would then read the critical speed ratio / gas density chart, which needs the gas density
    m_total = 50.0 + 7810.0 * np.pi / 4 * 0.2 ** 2 * 0.4
    q0 = 2000.0 * np.sqrt(2e6 / m_total)
    power = q0 / 4 * (0.3 * 0.02 * 5000.0) / (3 * 9.55 * 1.5)
    rig = rig_from_dict({
        "name": "Jeffcott", "materials": {"stiff": {"E": 211e11, "G": 81.2e11, "rho": 7810.0}},
        "shaft": [{"length": 0.4, "od": 0.2, "material": "stiff", "elements": 4}],
        "disks": [{"name": "d", "x": 0.2, "mass": 50.0, "Ip": 0.5, "Id": 0.3}],
        "bearings": [{"name": f"b{i}", "x": x, "kxx": 1e6, "kyy": 1e6, "cxx": 1000.0, "cyy": 1000.0}
                     for i, x in ((1, 0.0), (2, 0.4))],
        # above the translatory (1109 rpm) and conical (about 2900 rpm) criticals, clear of both
        "analysis": {"operating": {"min_rpm": 4000, "max_rpm": 5000},
                     "clearances": [{"x": 0.2, "diametral_m": 1.0}],
                     "level1": {"stages": [{"x": 0.2, "power_w": power, "diameter_m": 0.3, "width_m": 0.02,
                                            "density_ratio": 1.5}]}}}, source="<jeffcott>")
    res = report(rig)
    assert res.level1.q0_n_per_m == pytest.approx(q0, rel=1e-5)
    assert res.level1.ratio == pytest.approx(4.0, rel=1e-5) and res.level1.passed
    assert res.verdict == "incomplete" and not res.failed, res.failed
    ((what, why),) = res.not_assessed
    assert what == "level I critical speed ratio / average gas density chart [no controller]"
    assert "Q0/qA = 4 is below 10" in why


def test_a_loop_state_unstable_in_the_sweep_range_is_judged_by_its_stability_only():
    """The AMB rotor with its controller failed is unstable at every speed (the open-loop pole
    +sqrt(2 ks / m), tests/test_amb_rotor.py): its unbalance responses have no steady state, so
    its margins and clearances are not assessed (said why), and its instability is the failure;
    the closed loop, stable, is judged on everything."""
    from rotorsim.analysis.report import report
    res = report(rotorsim.load_rig("rigs/amb_jeffcott.yaml"))
    failed_state = [la for la in res.loops if "controller failed" in la.loop][0]
    assert failed_state.stability.unstable_ranges and not failed_state.stability.stable
    judged = [what for what, _, _ in res.verdicts()]
    assert not any("controller failed" in w and ("clearance" in w or "separation" in w) for w in judged)
    assert any("clearance" in w and "loop closed" in w for w in judged)
    assert any("controller failed" in a and "no steady state" in why for a, why in res.not_assessed)
    assert res.verdict == "fail" and all("controller failed" in f for f in res.failed)
