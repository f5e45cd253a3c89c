"""The physics-aware mutator (tests/physics_mutator.py): every mutated rig and random study ends
in exit 0 with finite results or exit 2 naming a key, never exit 1, a traceback or a hang.

The quick run keeps a deterministic slice (a fixed seed, in this process, each case under an
alarm); the slow run a larger one in child interpreters under a subprocess timeout, so a hang
inside compiled code is caught too.
"""
import json
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

import physics_mutator as pm

HERE = Path(__file__).resolve().parent


def _report(findings):
    return "\n".join(f"{f['verdict']}\n    {f['case']['what']}\n    rotorsim {' '.join(f['case']['argv'])}"
                     for f in findings)


def test_a_deterministic_slice(tmp_path):
    tally, *findings = pm.run_cases(pm.cases(seed=0, n=12, folder=tmp_path, quick=True), timeout_s=60)
    assert not findings, _report(findings)
    # the slice exercises both outcomes
    assert tally["tally"]["ok"] >= 3 and tally["tally"]["refused"] >= 2, tally


def test_an_actuator_at_every_node(tmp_path):
    """Actuators moved to every node of the mesh (ends, bearings, the disk): each rig is refused
    by name or gives finite modes."""
    from avc_helpers import avc_rig_dict
    rig = avc_rig_dict()          # transfer-function actuators on an 8-element shaft: 9 nodes
    nodes = pm._node_positions(rig)
    findings = []
    for node in range(len(nodes)):
        data = yaml.safe_load(yaml.safe_dump(rig))
        for a in data["actuators"]:
            a.pop("on", None)
            a["x"] = nodes[node]
        path = tmp_path / f"n{node}.yaml"
        path.write_text(yaml.safe_dump(data))
        argv = ["sweep", str(path), "--from-rpm", "0", "--to-rpm", "9000", "--points", "5", "--json"]
        code, out, err = pm.run_in_process(argv)
        verdict = pm.judge(code, out, err)
        if verdict:
            findings.append({"verdict": verdict, "case": {"what": f"x = {nodes[node]}", "argv": argv}})
    assert not findings, _report(findings)


def test_the_judge_catches_what_it_must():
    assert pm.judge(1, "", "rotorsim: internal error: ValueError: x") .startswith("internal error")
    assert pm.judge("hang", "", "") == "hang"
    assert pm.judge(2, "", "rotorsim: error: something broke") .startswith("a refusal that names no key")
    assert pm.judge(0, json.dumps({"a": [1.0, float("nan")]}), "") .startswith("a non-finite")
    assert pm.judge(2, "", "rotorsim: error: r.yaml: bearings[0].kxx: found -1; expected a number > 0") is None
    assert pm.judge(0, json.dumps({"a": [1.0, None]}), "") is None


@pytest.mark.slow    # 4 x 100 cases in child interpreters (minutes)
@pytest.mark.parametrize("seed", [1, 2, 3, 4])
def test_a_larger_slice_in_child_processes(tmp_path, seed):
    run = subprocess.run([sys.executable, str(HERE / "physics_mutator.py"), str(seed), "100", str(tmp_path)],
                         capture_output=True, text=True, timeout=1500,
                         env={**__import__("os").environ, "PYTHONPATH": str(HERE.parent), "MPLBACKEND": "Agg"})
    assert run.returncode == 0, run.stderr[-2000:]
    tally, *findings = json.loads(run.stdout)
    assert not findings, _report(findings)
    assert tally["tally"]["ok"] + tally["tally"]["refused"] == 100


@pytest.mark.parametrize("values", [["0x10", 3.0], [[1.0, 2.0], 3.0], [True, 3.0]])
def test_what_the_mutator_found_a_two_key_study_with_non_numbers(tmp_path, values):
    """Found by the slow slice (seed 1): two varied keys, one with a value the rig refuses
    ("0x10"), made study.png sort text against floats (TypeError, exit 1).  Such a study is
    plotted as the scatter, its refused cases left out."""
    from rotorsim.cli import main
    (tmp_path / "base.yaml").write_text(yaml.safe_dump(pm.base_rig("nasa_lewis_avc")))
    (tmp_path / "s.yaml").write_text(yaml.safe_dump({
        "rig": "base.yaml", "vary": [{"key": "controller.kd", "values": values},
                                     {"key": "bearings[1].kyy", "values": [2.0e7, 3.0e7]}],
        "compute": [{"analysis": "modes", "speed_rpm": 0, "count": 2}]}))
    assert main(["study", str(tmp_path / "s.yaml"), "--out", str(tmp_path / "out")]) == 0
    assert (tmp_path / "out" / "study.png").read_bytes()[:4] == b"\x89PNG"
