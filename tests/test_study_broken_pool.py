"""A process pool whose worker is killed: its lost batches run again on a new pool (issue 22 item 10:
BrokenProcessPool ended the study with exit 1)."""
import os
import shutil
import signal
import subprocess
import sys
import time
from concurrent.futures import Future
from concurrent.futures.process import BrokenProcessPool
from pathlib import Path

import pytest

import rotorsim
from rotorsim.errors import InputError
from rotorsim.study import engines

ROOT = Path(__file__).resolve().parents[1]


class _Pool:
    """Runs batches in this process; the pools listed in ``breaks`` break at their first batch."""

    made = 0

    def __init__(self, breaks):
        self.index = _Pool.made
        _Pool.made += 1
        self.broken = self.index in breaks

    def submit(self, fn, *args):
        f = Future()
        if self.broken:
            f.set_exception(BrokenProcessPool("a worker was killed"))
        else:
            f.set_result(fn(*args))
        return f

    def shutdown(self, **_):
        pass


def _work():
    return [[(0, {"x": 1})], [(1, {"x": 2})], [(2, {"x": 3})]]


def test_lost_batches_run_again_on_a_new_pool(monkeypatch):
    monkeypatch.setattr(engines, "run_batch", lambda context, batch: [{"case": i, **v} for i, v in batch])
    _Pool.made = 0
    rows = [r for rows in engines.run_processes(None, _work(), 2, make_pool=lambda n: _Pool({0}))
            for r in rows]
    assert sorted(r["case"] for r in rows) == [0, 1, 2] and _Pool.made == 2


def test_a_pool_that_keeps_breaking_is_a_clear_refusal(monkeypatch):
    monkeypatch.setattr(engines, "run_batch", lambda context, batch: [{"case": i, **v} for i, v in batch])
    _Pool.made = 0
    with pytest.raises(InputError) as err:
        list(engines.run_processes(None, _work(), 2, make_pool=lambda n: _Pool({0, 1, 2})))
    p = err.value.problems[0]
    assert p.key_path == "--workers" and "--resume" in p.expected and "3 cases are not done" in p.expected


def _workers_of(pid):
    """Process ids of the spawned pool workers under ``pid``."""
    out = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            stat = Path(f"/proc/{entry}/stat").read_text()
            cmd = Path(f"/proc/{entry}/cmdline").read_bytes()
        except OSError:
            continue
        if int(stat[stat.rindex(")") + 2:].split()[1]) == pid and b"spawn_main" in cmd:
            out.append(int(entry))
    return out


@pytest.mark.slow      # a real pool of two spawned interpreters, one killed with SIGKILL mid-study
def test_a_worker_killed_mid_study_leaves_the_whole_table(tmp_path):
    shutil.copy(ROOT / "rigs" / "housing_example.yaml", tmp_path / "base.yaml")
    (tmp_path / "s.yaml").write_text(
        "rig: base.yaml\nvary:\n  - {key: bearings[0].kxx, range: {from: 1.0e7, to: 5.0e7, points: 24}}\n"
        "compute:\n  - {analysis: sweep, from_rpm: 0, to_rpm: 9000, points: 200}\n")
    env = dict(os.environ, PYTHONPATH=str(ROOT), MPLBACKEND="Agg")
    proc = subprocess.Popen([sys.executable, "-m", "rotorsim", "study", str(tmp_path / "s.yaml"), "--out",
                             str(tmp_path / "out"), "--workers", "2"], env=env, stderr=subprocess.PIPE, text=True)
    killed = None
    deadline = time.monotonic() + 120
    while killed is None and proc.poll() is None and time.monotonic() < deadline:
        workers = _workers_of(proc.pid)
        journal = tmp_path / "out" / "cases.partial.jsonl"
        if workers and journal.exists() and journal.read_text().count("\n") >= 3:
            killed = workers[0]
            os.kill(killed, signal.SIGKILL)
        time.sleep(0.05)
    code = proc.wait(timeout=300)
    err = proc.stderr.read()
    assert killed is not None, "the study ended before a worker could be killed"
    assert code == 0, err
    rotorsim.study(tmp_path / "s.yaml", out=tmp_path / "local")
    assert (tmp_path / "out" / "cases.csv").read_bytes() == (tmp_path / "local" / "cases.csv").read_bytes()
    assert len((tmp_path / "out" / "cases.csv").read_text().splitlines()) == 25
