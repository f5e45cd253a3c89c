"""Names that break outputs, output sets that stay whole, unusable --out, closed stdout,
and identify's extreme inputs (issue 13, items 7, 8, 10)."""
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from rotorsim import io as rio
from rotorsim.cli import main

ROOT = Path(__file__).resolve().parents[1]
NASA = ROOT / "rigs" / "nasa_lewis_avc.yaml"


def _rig(tmp_path, name):
    data = yaml.safe_load(NASA.read_text())
    data["name"] = name
    path = tmp_path / "r.yaml"
    path.write_text(yaml.safe_dump(data, allow_unicode=True))
    return str(path)


def test_a_mathtext_name_plots_literally(tmp_path, capsys):
    import matplotlib.pyplot as plt

    name = "rig $x^$ and $\\nosuch$"
    fig, ax = plt.subplots()
    ax.set_title(name)
    with pytest.raises(ValueError):          # what every --out did before: mathtext fails
        fig.savefig(tmp_path / "plain.png")
    assert rio.png_bytes(fig)[:8] == b"\x89PNG\r\n\x1a\n"
    plt.close(fig)
    out = tmp_path / "o"
    assert main(["sweep", _rig(tmp_path, name), "--points", "20", "--out", str(out)]) == 0
    assert {p.name for p in out.iterdir()} == {"sweep.json", "sweep.csv", "sweep.png"}
    assert name in capsys.readouterr().out


@pytest.mark.parametrize("name", ["red \x1b[31m", "bell\x07", "half \ud800"])
def test_names_with_control_characters_or_surrogates_are_refused(tmp_path, name, capsys):
    data = yaml.safe_load(NASA.read_text())
    data["name"] = name
    path = tmp_path / "r.yaml"
    # YAML's escapes carry what the file's text may not (\e, \a, \ud800)
    path.write_text(yaml.safe_dump(data, allow_unicode=False), encoding="utf-8")
    assert main(["check", str(path)]) == 2
    err = capsys.readouterr().err
    assert f"{path}: name: found " in err and "printable characters" in err
    assert "\x1b" not in err and "\x07" not in err       # the message escapes them


def test_printed_text_escapes_control_characters(capsys):
    from rotorsim.cli.common import print_text
    print_text("a\x1b[2Jb\ud800c\tok")
    assert capsys.readouterr().out == "a\\x1b[2Jb\\ud800c\tok\n"


@pytest.mark.parametrize("out", ["", "/dev/full", "FILE"])
def test_unusable_out_is_refused(tmp_path, out, capsys):
    if out == "FILE":
        out = str(tmp_path / "a_file")
        Path(out).write_text("keep")
    assert main(["sweep", str(NASA), "--points", "5", "--out", out]) == 2
    err = capsys.readouterr().err
    assert "--out" in err and "internal error" not in err
    if out.endswith("a_file"):
        assert Path(out).read_text() == "keep"


def test_out_that_only_fails_when_written_is_refused(tmp_path, capsys):
    assert main(["sweep", str(NASA), "--points", "5", "--out", "/proc/rotorsim-out"]) == 2
    assert "--out" in capsys.readouterr().err


def test_a_run_that_fails_midway_leaves_the_old_set_whole(tmp_path, monkeypatch, capsys):
    out = tmp_path / "o"
    assert main(["sweep", str(NASA), "--points", "10", "--out", str(out)]) == 0
    old = {p.name: p.read_bytes() for p in out.iterdir()}
    calls = []
    real = os.fsync

    def dies_on_the_third_file(fd):          # as if killed while the set was being written
        calls.append(fd)
        if len(calls) == 3:
            raise OSError(28, "No space left on device")
        real(fd)

    monkeypatch.setattr(rio.os, "fsync", dies_on_the_third_file)
    assert main(["sweep", str(NASA), "--points", "12", "--out", str(out)]) == 2
    assert "No space left" in capsys.readouterr().err
    assert {p.name: p.read_bytes() for p in out.iterdir()} == old      # no staging left either
    monkeypatch.setattr(rio.os, "fsync", real)
    assert main(["sweep", str(NASA), "--points", "12", "--no-refine", "--out", str(out)]) == 0
    assert len(json.loads((out / "sweep.json").read_text())["speed_rpm"]) == 12


def test_a_closed_stdout_ends_quietly(tmp_path):
    env = dict(os.environ, PYTHONPATH=str(ROOT), MPLBACKEND="Agg")
    r = subprocess.run(f"{sys.executable} -m rotorsim sweep {NASA} --points 400 --json | head -1; "
                       "exit ${PIPESTATUS[0]}", shell=True, executable="/bin/bash", env=env,
                       capture_output=True, text=True, timeout=300, cwd=tmp_path)
    assert r.returncode == 0 and r.stdout == "{\n" and r.stderr == ""


# -- identify (item 10) ---------------------------------------------------------------
def _measurement(tmp_path, freq, mag, name="m.csv"):
    path = tmp_path / name
    path.write_text("freq_hz,mag,phase_deg\n"
                    + "".join(f"{float(f)!r},{float(m)!r},-10\n" for f, m in zip(freq, mag)))
    return str(path)


F = np.logspace(1, 3, 30)
H = 1.0 / np.abs(1 + 1j * F / 100)


@pytest.mark.parametrize("case,extra,words", [
    ("huge", [], "magnitudes between 1e-150 and 1e+150"),
    ("denormal", [], "a number that is 0 or of magnitude"),
    ("tiny_f", [], "a frequency of 0 or 1e-12 to 1e+12 Hz"),
    ("ok", ["--scale", "1e308"], "after scaling by 1e+308"),
    ("field", [], "field larger than field limit"),
])
def test_identify_extremes_are_refused(tmp_path, case, extra, words, capsys):
    if case == "huge":
        path = _measurement(tmp_path, F, 1e307 * H)
    elif case == "denormal":
        path = _measurement(tmp_path, F * 1e-320, H)
    elif case == "tiny_f":
        path = _measurement(tmp_path, F * 1e-15, H)
    elif case == "ok":
        path = _measurement(tmp_path, F, H)
    else:
        path = str(tmp_path / "field.csv")
        Path(path).write_text('freq_hz,mag,phase_deg\n10,1,"' + "1" * 10_000_000 + '"\n20,1,0\n')
    out = tmp_path / "o"
    assert main(["identify", path, "--num-order", "0", "--den-order", "1", "--out", str(out)]
                + extra) == 2
    err = capsys.readouterr().err
    assert words in err and "internal error" not in err
    assert not out.exists()


def test_identify_at_the_edge_of_the_magnitude_range_fits(tmp_path, capsys):
    # 1e149 / (1 + s / (2 pi 100)): the fit recovers the corner and the gain
    h = 1e149 / (1 + 1j * F / 100)
    path = tmp_path / "edge.csv"
    path.write_text("freq_hz,real,imag\n" + "".join(f"{float(f)!r},{float(z.real)!r},{float(z.imag)!r}\n"
                                                  for f, z in zip(F, h)))
    assert main(["identify", str(path), "--num-order", "0", "--den-order", "1", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    num, den = d["num"], d["den"]
    assert num[0] / den[0] == pytest.approx(1e149, rel=1e-9)
    assert den[0] / den[1] == pytest.approx(2 * np.pi * 100, rel=1e-9)


def test_an_out_name_beyond_the_file_systems_limit_is_exit_2(tmp_path, capsys):
    """Issue 22 item 10: an --out name over 255 bytes ended in OSError (exit 1)."""
    rig = str(Path(__file__).resolve().parents[1] / "rigs" / "housing_example.yaml")
    for out in (tmp_path / ("a" * 300), tmp_path / ("\u00e9" * 128) / "x", tmp_path / "/".join(["b" * 200] * 25)):
        assert main(["modes", rig, "--out", str(out)]) == 2
        err = capsys.readouterr().err
        assert "--out" in err and "bytes" in err
    assert main(["modes", rig, "--out", str(tmp_path / ("c" * 255))]) == 0      # at the limit: fine


def test_a_huge_rig_name_is_shortened_in_plots(tmp_path):
    """Issue 22 item 12: a 100 kB rig name took 32 s to lay out (and a figure metres wide).
    Titles keep the name's start and what the plot is."""
    import struct
    out = tmp_path / "o"
    assert main(["sweep", _rig(tmp_path, "N" * 100_000), "--points", "20", "--out", str(out)]) == 0
    png = (out / "sweep.png").read_bytes()
    width, height = struct.unpack(">II", png[16:24])       # the IHDR chunk
    assert width < 1500 and height < 1500, (width, height)
    from rotorsim.plots.base import MAX_LINE_CHARS, shortened
    title = shortened("N" * 100_000 + ": imbalance response")
    assert len(title) == MAX_LINE_CHARS and title.endswith(": imbalance response")
