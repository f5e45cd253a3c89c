"""Every shipped rig runs every command that applies (issue 23 item 9).

Each rig in rigs/*.yaml goes through the command line in-process (``rotorsim.cli.main``)
with ``--out`` in tmp_path: a command that applies exits 0 and writes its files, each
non-empty (JSON parsed, no NaN); a command that does not apply (margins without a
controller, bearing on a rig without plain journal bearings, actuator without actuators,
critical-map without bearings, sweep and runup without imbalance) exits 2 with a message
naming what is missing, never exit 1 or a traceback.

The quick subset: check and modes on every rig and the refusals (cheap, deterministic).
The full matrix is marked slow. The report's level I qA is checked against the API 617
formula (docs/report.md: qA = P Bc C (rho_d / rho_s) / (Dc Hc N), Bc = 3, C = 9.55) computed
here from the rig's own stage data.
"""
import json
import math
from pathlib import Path

import pytest
import yaml

from rotorsim.cli import main

ROOT = Path(__file__).resolve().parents[1]
RIGS = sorted(p.stem for p in (ROOT / "rigs").glob("*.yaml"))
# no level I stages: a bare shaft has no impeller to put one at (the rig says so)
NO_STAGES = {"simply_supported"}
WRITES = {"modes": ("modes.csv", "modes.json", "modes.png"),
          "campbell": ("campbell.csv", "campbell.json", "campbell.png"),
          "sweep": ("sweep.csv", "sweep.json", "sweep.png"),
          "critical-map": ("critical_map.csv", "critical_map.json", "critical_map.png"),
          "stability": ("stability.csv", "stability.json", "stability.png"),
          "closed-loop-campbell": ("closed_loop_campbell.csv", "closed_loop_campbell.json",
                                   "closed_loop_campbell.png"),
          "runup": ("runup.csv", "runup.json", "runup.png"),
          "frf": ("frf.csv", "frf.json", "frf.png"),
          "plant": ("plant.json", "plant.mat", "plant.npz"),
          "margins": ("margins.csv", "margins.json", "margins.png"),
          "report": ("report.pdf", "report.json", "report.md"),
          "bearing": ("bearing.csv", "bearing.json", "bearing.png")}


def _path(name: str) -> str:
    return str(ROOT / "rigs" / f"{name}.yaml")


def _data(name: str) -> dict:
    return yaml.safe_load(Path(_path(name)).read_text())


def _station(data: dict) -> float:
    """The first disk's position, else mid-span (a node on every shipped rig)."""
    disks = data.get("disks") or []
    return disks[0]["x"] if disks else sum(s["length"] for s in data["shaft"]) / 2


def _no_nan(text: str):
    def refuse(const):
        raise AssertionError(f"{const} in JSON output")
    return json.loads(text, parse_constant=refuse)


def _run(capsys, argv: list) -> tuple:
    capsys.readouterr()
    rc = main(argv)
    cap = capsys.readouterr()
    assert "Traceback" not in cap.err and "internal error" not in cap.err, (argv, cap.err)
    return rc, cap.out, cap.err


def _runs(capsys, tmp_path, command: str, name: str, *extra, writes=None) -> Path:
    out = tmp_path / command.replace("-", "_")
    rc, _, err = _run(capsys, [command, _path(name), *extra, "--out", str(out)])
    assert rc == 0, (name, command, err)
    want = set(writes or WRITES[command])
    assert {p.name for p in out.iterdir()} == want, (name, command)
    for f in want:
        body = (out / f).read_bytes()
        assert body, (name, command, f)
        if f.endswith(".json"):
            _no_nan(body.decode())
    return out


def _refused(capsys, argv: list, *words):
    rc, _, err = _run(capsys, argv)
    assert rc == 2, (argv, err)
    assert "error:" in err and all(w in err for w in words), (argv, err)


def test_every_rig_has_what_a_full_report_needs():
    for name in RIGS:
        analysis = _data(name)["analysis"]
        op = analysis["operating"]
        assert 0 < op["min_rpm"] <= op["max_rpm"] <= op.get("trip_rpm", op["max_rpm"]), name
        assert analysis["clearances"], name
        assert ("level1" in analysis) == (name not in NO_STAGES), name
        # the assumption is said in the file, next to the values
        assert "ASSUMED" in Path(_path(name)).read_text().split("\nanalysis:", 1)[1], name


@pytest.mark.parametrize("name", RIGS)
def test_check_and_modes_run_on_every_rig(name, capsys, tmp_path):
    rc, out, err = _run(capsys, ["check", _path(name), "--json"])
    assert rc == 0, err
    assert _no_nan(out)
    _runs(capsys, tmp_path, "modes", name)


@pytest.mark.parametrize("name", RIGS)
def test_commands_that_do_not_apply_say_why(name, capsys):
    data, rig = _data(name), _path(name)
    if not data.get("controller"):
        _refused(capsys, ["margins", rig], "controller")
    journals = [b["name"] for b in data.get("bearings") or [] if b.get("type") == "plain_journal"]
    if not journals:
        bearings = [b["name"] for b in data.get("bearings") or []]
        if bearings:
            _refused(capsys, ["bearing", rig, bearings[0]], "plain_journal")
        else:
            _refused(capsys, ["bearing", rig, "b1"], "it has no bearings")
            _refused(capsys, ["critical-map", rig], "bearing")
    if not data.get("actuators"):
        _refused(capsys, ["actuator", rig, "a1"], "it has: none")
    if not data.get("imbalance"):
        for command in ("sweep", "runup"):
            _refused(capsys, [command, rig], "imbalance", "--set")


@pytest.mark.slow
@pytest.mark.parametrize("name", RIGS)
def test_every_command_that_applies_runs(name, capsys, tmp_path):
    data = _data(name)
    x = _station(data)
    # the validation rigs carry no imbalance (their published cases have none): one via --set
    unbalance = [] if data.get("imbalance") else ["--set", f"imbalance=[{{x: {x}, amount: 1.0e-4}}]"]
    n = data["analysis"]["operating"]["min_rpm"]
    _runs(capsys, tmp_path, "campbell", name, "--points", "5")
    _runs(capsys, tmp_path, "sweep", name, "--points", "11", *unbalance)
    _runs(capsys, tmp_path, "stability", name, "--points", "5")
    _runs(capsys, tmp_path, "closed-loop-campbell", name, "--points", "5")
    _runs(capsys, tmp_path, "runup", name, *unbalance)
    sensors = [s["name"] for s in data.get("sensors") or []]
    actuators = [a["name"] for a in data.get("actuators") or []]
    _runs(capsys, tmp_path, "frf", name, "--speed-rpm", str(n), "--points", "20",
          "--input", actuators[0] if actuators else f"x={x}:x", "--output", sensors[0] if sensors else f"x={x}:x")
    _runs(capsys, tmp_path, "plant", name, "--speed-rpm", str(n))
    if data.get("bearings"):
        _runs(capsys, tmp_path, "critical-map", name, "--points", "5")
    if data.get("controller"):
        _runs(capsys, tmp_path, "margins", name, "--points", "3", "--freq-points", "50")
    for b in data.get("bearings") or []:
        if b.get("type") == "plain_journal":
            _runs(capsys, tmp_path / b["name"], "bearing", name, b["name"])
    for a in actuators[:1]:
        _runs(capsys, tmp_path, "actuator", name, a, writes=[f"actuator_{a}.{e}" for e in ("csv", "json", "png")])
    # the report from the rig alone: no flags; the clearances and level I assessed
    d = json.loads((_runs(capsys, tmp_path, "report", name) / "report.json").read_text())
    assert d["verdict"] == ("fail" if d["failed"] else "incomplete" if d["not_assessed"] else "pass")
    assert d["failed"] == [f"{v['item']} ({v['where']})" for v in d["verdicts"] if not v["pass"]]
    not_assessed = {a["item"] for a in d["not_assessed"]}
    assert "scaled response against the running clearances (Table 4)" not in not_assessed
    assert len(d["clearances"]) == len(data["analysis"]["clearances"])
    assert all(math.isfinite(c["scaled_m"]) for c in d["clearances"])
    if not data.get("bearings"):
        assert any(a["item"].startswith("undamped critical speed map") and "no bearings" in a["why"]
                   for a in d["not_assessed"])
    if name in NO_STAGES:
        assert d["level1"] is None and "level I stability (Table 5)" in not_assessed
    else:
        # float(): YAML 1.1 reads 5.0e4 (no exponent sign) as a string; rotorsim's loader takes it
        (stage,) = ({k: float(v) for k, v in s.items()} for s in data["analysis"]["level1"]["stages"])
        qa = (stage["power_w"] * 3 * 9.55 * stage["density_ratio"]
              / (stage["diameter_m"] * stage["width_m"] * float(data["analysis"]["operating"]["max_rpm"])))
        assert d["level1"]["qa_n_per_m"] == pytest.approx(qa, rel=1e-12)

