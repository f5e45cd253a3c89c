"""A study's output folder cannot be corrupted: one run holds it, and --resume validates every row.

Issue 22 items 1 and 2: two studies on one --out interleaved their journals, and a resume
took rows of the other study (kp = 40 where the spec says 4), an out-of-range index, NaN
results and edited rows, and ended in exit 1 on three row shapes.
"""
import json
import os
import shutil
import socket
import subprocess
import sys
import warnings
from pathlib import Path

import pytest

import rotorsim
from rotorsim.cli import main
from rotorsim.study import study_from_dict
from rotorsim.study.journal import JOURNAL, row_check
from rotorsim.study.lock import LOCK_NAME, FolderLock, me

ROOT = Path(__file__).resolve().parents[1]
N = 24


@pytest.fixture
def spec(tmp_path):
    shutil.copy(ROOT / "rigs" / "housing_example.yaml", tmp_path / "base.yaml")
    return study_from_dict({"rig": "base.yaml",
                            "vary": [{"key": "bearings[0].kxx", "range": {"from": 1e7, "to": 5e7, "points": N}}],
                            "compute": [{"analysis": "modes", "speed_rpm": 0, "count": 2}]},
                           "s.yaml", base=tmp_path)


@pytest.fixture
def small(tmp_path):
    shutil.copy(ROOT / "rigs" / "housing_example.yaml", tmp_path / "base.yaml")
    return study_from_dict({"rig": "base.yaml", "vary": [{"key": "bearings[0].kxx", "values": [1e7, 2e7]}],
                            "compute": [{"analysis": "modes", "speed_rpm": 0, "count": 2}]}, "s.yaml", base=tmp_path)


class Stop(Exception):
    pass


def _interrupted(spec, out, at=0.5):
    def stop(fraction):
        if fraction >= at:
            raise Stop()
    with pytest.raises(Stop):
        rotorsim.study(spec, out=out, batch_size=1, progress=stop)
    lines = (Path(out) / JOURNAL).read_bytes().split(b"\n")
    return lines[0], [json.loads(x) for x in lines[1:] if x]


def _resume(spec, out):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        result = rotorsim.study(spec, out=out, resume=True)
    return result, [str(w.message) for w in caught if "--resume" in str(w.message)]


def test_resume_validates_every_row(spec, tmp_path):
    fresh = rotorsim.study(spec, out=tmp_path / "fresh")
    out = tmp_path / "cut"
    head, rows = _interrupted(spec, out)
    assert 10 <= len(rows) < N and (out / LOCK_NAME).exists() is False
    key = json.loads(head)["study"]
    good = rows[0]["row"]
    values = {"bearings[0].kxx": good["bearings[0].kxx"]}
    bad = []
    # an index outside the study, with a check the attacker computed himself
    r = dict(good, case=N)
    bad.append({"check": row_check(key, values, r), "row": r})
    # a NaN result with a matching check
    r = dict(rows[1]["row"], **{"modes.1.frequency_hz": float("nan")})
    bad.append({"check": row_check(key, {"bearings[0].kxx": r["bearings[0].kxx"]}, r), "row": r})
    # another case's values under this index (kp = 40 where the spec says 4)
    r = dict(rows[2]["row"], **{"bearings[0].kxx": 4.0e8})
    bad.append({"check": rows[2]["check"], "row": r})
    # an edited result with the old check
    r = dict(rows[3]["row"], **{"modes.1.frequency_hz": 1.0})
    bad.append({"check": rows[3]["check"], "row": r})
    # a status that is neither ok nor a recorded failure
    r = dict(rows[4]["row"], status="fine")
    bad.append({"check": row_check(key, {"bearings[0].kxx": r["bearings[0].kxx"]}, r), "row": r})
    shapes = [b"[]", b"3", b'"x"', b"{}", b'{"check": 1, "row": []}', b'{"check": "a", "row": {"case": "x"}}',
              b'{"check": "a", "row": {"case": 1.5}}', b'{"check": "a", "row": {"case": true}}',
              b'{"row": {"case": 0}}', b"\x00\x00\x00", b"\xff\xfe not utf-8", b'{"check": "a", "ro']
    text = head + b"\n" + b"\n".join([json.dumps(x).encode() for x in rows[5:] + bad] + shapes) + b"\n"
    # a duplicated identical row is harmless; the rows edited above are lost for their cases
    text += json.dumps(rows[6]).encode() + b"\n"
    (out / JOURNAL).write_bytes(text)
    result, said = _resume(spec, out)
    assert result.rows == fresh.rows and len(result.rows) == N
    assert (out / "cases.csv").read_bytes() == (tmp_path / "fresh" / "cases.csv").read_bytes()
    assert len(said) == 1 and f"--resume: {len(bad) + len(shapes)} (" in said[0], said
    assert "outside 0..23" in said[0] and "not a finite number" in said[0]


def test_two_different_valid_rows_of_one_case_keep_neither(spec, tmp_path):
    out = tmp_path / "cut"
    head, rows = _interrupted(spec, out)
    key = json.loads(head)["study"]
    r = dict(rows[0]["row"], warnings="another run's")
    twin = {"check": row_check(key, {"bearings[0].kxx": r["bearings[0].kxx"]}, r), "row": r}
    with open(out / JOURNAL, "a") as fh:
        fh.write(json.dumps(twin) + "\n")
    result, said = _resume(spec, out)
    assert "2 with two different rows of one case" in said[0]
    assert result.rows[rows[0]["row"]["case"]]["warnings"] == rows[0]["row"]["warnings"]


def test_resume_with_all_rows_valid_says_nothing(spec, tmp_path):
    fresh = rotorsim.study(spec)
    _interrupted(spec, tmp_path / "cut")
    result, said = _resume(spec, tmp_path / "cut")
    assert said == [] and result.rows == fresh.rows


def test_a_journal_of_another_study_is_refused(spec, tmp_path):
    out = tmp_path / "cut"
    _interrupted(spec, out)
    other = study_from_dict({"rig": "base.yaml", "vary": [{"key": "bearings[0].kxx", "values": [4.0, 40.0]}],
                             "compute": [{"analysis": "modes", "speed_rpm": 0, "count": 2}]}, "o.yaml",
                            base=tmp_path)
    with pytest.raises(rotorsim.InputError, match="--resume"):
        rotorsim.study(other, out=out, resume=True)


def test_a_held_folder_is_refused(small, tmp_path, capsys):
    out = tmp_path / "out"
    with FolderLock(out):
        with pytest.raises(rotorsim.InputError) as err:
            rotorsim.study(small, out=out)
        assert err.value.problems[0].key_path == "--out"
        assert f"process {os.getpid()}" in err.value.problems[0].expected
    assert not (out / LOCK_NAME).exists()
    rotorsim.study(small, out=out)                # free again
    assert not (out / LOCK_NAME).exists()


def _write_lock(out, **changes):
    out.mkdir(parents=True, exist_ok=True)
    (out / LOCK_NAME).write_text(json.dumps({**me(), **changes}))


def test_a_stale_lock_is_recognised(small, tmp_path):
    gone = subprocess.Popen([sys.executable, "-c", "pass"])
    gone.wait()
    cases = {"dead process": {"pid": gone.pid}, "reused id": {"start_ticks": -5},
             "before a reboot": {"boot_id": "another-boot"}, "garbage": None}
    for i, (what, changes) in enumerate(cases.items()):
        out = tmp_path / f"o{i}"
        if changes is None:
            out.mkdir()
            (out / LOCK_NAME).write_bytes(b"\x00{not json")
        else:
            _write_lock(out, **changes)
        result = rotorsim.study(small, out=out)
        assert result.n_ok == 2 and not (out / LOCK_NAME).exists(), what


def test_a_lock_of_another_host_is_refused_by_the_cli(spec, tmp_path, capsys):
    out = tmp_path / "o"
    _write_lock(out, host=socket.gethostname() + "-elsewhere", pid=1)
    (tmp_path / "s.yaml").write_text("rig: base.yaml\nvary:\n  - {key: bearings[0].kxx, values: [1.0e7]}\n"
                                     "compute:\n  - {analysis: modes, speed_rpm: 0, count: 2}\n")
    assert main(["study", str(tmp_path / "s.yaml"), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert "--out" in err and "-elsewhere" in err and "delete the file" in err
    assert (out / LOCK_NAME).exists()          # not ours to remove


@pytest.mark.slow     # two interpreters importing rotorsim: ~13 s
def test_two_concurrent_cli_studies_on_one_folder(tmp_path):
    """Two processes started together: one runs, the other is refused (exit 2) or runs after it;
    the folder always ends with one whole table."""
    shutil.copy(ROOT / "rigs" / "housing_example.yaml", tmp_path / "base.yaml")
    for name, kxx in (("a.yaml", 4.0e7), ("b.yaml", 4.0e8)):
        (tmp_path / name).write_text(f"rig: base.yaml\nvary:\n  - {{key: bearings[0].kxx, values: [{kxx}, 1.0e7]}}\n"
                                     "compute:\n  - {analysis: modes, speed_rpm: 0, count: 2}\n")
    env = dict(os.environ, PYTHONPATH=str(ROOT), MPLBACKEND="Agg")
    procs = [subprocess.Popen([sys.executable, "-m", "rotorsim", "study", str(tmp_path / n), "--out",
                               str(tmp_path / "out")], env=env, stderr=subprocess.PIPE, text=True)
             for n in ("a.yaml", "b.yaml")]
    codes = [p.wait(timeout=300) for p in procs]
    errs = [p.stderr.read() for p in procs]
    assert set(codes) <= {0, 2} and 0 in codes, errs
    for code, err in zip(codes, errs):
        assert code == 0 or "--out" in err, err
    csv = (tmp_path / "out" / "cases.csv").read_text().splitlines()
    assert len(csv) == 3 and csv[1].split(",")[1] in ("40000000.0", "400000000.0")
    assert not (tmp_path / "out" / LOCK_NAME).exists()


def test_the_cli_says_how_many_rows_it_computes_again(spec, tmp_path, capsys):
    import yaml
    (tmp_path / "s.yaml").write_text(yaml.safe_dump({
        "rig": "base.yaml", "vary": [{"key": "bearings[0].kxx", "range": {"from": 1e7, "to": 5e7, "points": N}}],
        "compute": [{"analysis": "modes", "speed_rpm": 0, "count": 2}]}))
    from rotorsim.study import load_study
    out = tmp_path / "cut"
    head, rows = _interrupted(load_study(tmp_path / "s.yaml"), out)
    with open(out / JOURNAL, "ab") as fh:
        fh.write(b'{"check": "0", "row": {"case": 99}}\n\x00\x00\n')
    assert main(["study", str(tmp_path / "s.yaml"), "--out", str(out), "--resume"]) == 0
    err = capsys.readouterr().err
    assert "rotorsim: warning: --resume: 2 (" in err
    assert f"did not validate and are not used; kept {len(rows)} rows of {N} cases, computing the other" in err
    assert len((out / "cases.csv").read_text().splitlines()) == N + 1
