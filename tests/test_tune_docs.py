"""docs/study.md's constraints are ones the shipped rig meets, and its tune command runs as written.

The check of the constraints is independent of tune and study: the shipped
rigs/nasa_lewis_avc.yaml at its own gains (kp = 5.06, kd = 0.04), one rotorsim.stability
and one rotorsim.margins over the speeds the docs' computes name.
"""
import re
import shlex
from pathlib import Path

import numpy as np
import pytest
import yaml

import rotorsim
from rotorsim.cli import main
from rotorsim.study.spec import parse_constraint, quote_flow_key_paths
from rotorsim.study.tune_spec import tune_from_dict

ROOT = Path(__file__).resolve().parents[1]
DOC = (ROOT / "docs" / "study.md").read_text()
RIG = ROOT / "rigs" / "nasa_lewis_avc.yaml"


def _blocks(kind):
    return re.findall(rf"```{kind}\n(.*?)```", DOC, re.S)


def _yaml(block):
    return yaml.safe_load(quote_flow_key_paths(block))      # as the study reader does


def _command():
    (block,) = _blocks("bash")
    argv = shlex.split(block.replace("\\\n", " "))
    assert argv[0] == "rotorsim"
    return argv[1:]


def _rules():
    """Every constraint the docs write: --subject-to flags, subject_to lists of yaml blocks."""
    argv = _command()
    short = {"least_damping": "stability.least_damping_ratio", "sensitivity_peak": "margins.sensitivity_peak"}
    rules = []
    for flag, value in zip(argv, argv[1:]):
        if flag == "--subject-to":
            name, op, bound = re.match(r"(\w+)(>=|<=)(.+)", value).groups()
            rules.append((short[name], op, float(bound)))
    for block in _blocks("yaml"):
        data = _yaml(block)
        for where in (data, data.get("best") or {}):
            rules += [parse_constraint(r) for r in where.get("subject_to", [])]
    return rules


def test_every_constraint_in_the_docs_is_met_by_the_shipped_rig_at_its_own_gains():
    rules = _rules()
    assert {c for c, _, _ in rules} == {"stability.least_damping_ratio", "margins.sensitivity_peak"}
    plant = rotorsim.build(rotorsim.load_rig(RIG))
    speeds = np.linspace(0.0, 12000.0, 25)        # the rig's analysis.sweep, 25 speeds (docs: at most 25)
    # the band of a study's stability compute (docs/study.md: 10 x the top speed, >= 1 kHz)
    band = max(1000.0, 10 * 12000.0 / 60)
    values = {"stability.least_damping_ratio": float(np.min(rotorsim.stability(
                  plant, speeds, max_frequency_hz=band).damping_ratio)),
              "margins.sensitivity_peak": float(np.max(rotorsim.margins(plant, speeds).sensitivity_peak_mimo))}
    for column, op, bound in rules:
        v = values[column]
        assert (v >= bound if op == ">=" else v <= bound), (column, op, bound, v)
    # ... and the least damping is the 387 Hz mode the docs name, near 0.00067
    assert values["stability.least_damping_ratio"] == pytest.approx(6.67e-4, rel=0.01)


def test_the_docs_tune_file_is_a_valid_tune_of_the_shipped_rig():
    block = next(b for b in _blocks("yaml") if "minimize:" in b and "search:" in b)
    spec = tune_from_dict(_yaml(block), "docs/study.md", base=ROOT)
    assert spec.rig == RIG and [b.key for b in spec.vary] == ["controller.kp", "controller.kd"]


@pytest.mark.slow     # 16 cases of the shipped rig (~30 s)
def test_the_docs_tune_command_runs_and_finds_a_feasible_best(tmp_path, capsys):
    argv = [a if a != "rigs/nasa_lewis_avc.yaml" else str(RIG) for a in _command()]
    # the docs' command with a small search (the docs' default one is ~500 cases)
    assert main(argv + ["--popsize", "2", "--maxiter", "1", "--refine", "0", "--out", str(tmp_path)]) == 0
    assert (tmp_path / "best.yaml").exists()
    assert "least_damping_ratio" in capsys.readouterr().out
