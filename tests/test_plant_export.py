"""``rotorsim plant`` for python-control (issue 18 item 8): the FRD export against the state space's
response (two computations: band solve vs the dense first-order model), the reduction error against
a comparison made here, the poles beyond the band, the loud default loop, and docs/control.md's
worked python-control example run as written."""
import contextlib
import io
import json
import re
import shlex
from pathlib import Path

import numpy as np
import pytest

import rotorsim
from rotorsim.cli import main

ROOT = Path(__file__).resolve().parents[1]
NASA = str(ROOT / "rigs" / "nasa_lewis_avc.yaml")


@pytest.fixture(scope="module")
def rig():
    return rotorsim.load_rig(NASA)


def _response(A, B, C, D, f):
    """C (i w I - A)^-1 B + D by dense solves, written here."""
    eye = np.eye(A.shape[0])
    return np.array([C @ np.linalg.solve(2j * np.pi * fk * eye - A, B) + D for fk in f])


@pytest.mark.parametrize("loop", ["open", "closed"])
def test_frd_equals_the_state_space_response(rig, tmp_path, loop):
    """The FRD comes from the band solve; the export's A, B, C, D from the first-order
    interconnection: they agree to 1e-8, the imbalance pattern columns (the +-w identity of
    plant_frd) included."""
    out = tmp_path / "o"
    assert main(["plant", NASA, "--speed-rpm", "3000", "--loop", loop, "--frd", "--freq-points", "60",
                 "--out", str(out)]) == 0
    d, s = np.load(out / "plant_frd.npz"), np.load(out / "plant.npz")
    assert d["response"].shape == (s["C"].shape[0], s["B"].shape[1], 60)
    assert np.allclose(d["omega"], 2 * np.pi * d["freq_hz"]) and d["freq_hz"][-1] == pytest.approx(2000.0)
    assert list(d["inputs"]) == list(s["inputs"]) and "imbalance.re" in list(d["inputs"])
    ref = np.moveaxis(_response(s["A"], s["B"], s["C"], s["D"], d["freq_hz"]), 0, -1)
    scale = np.max(np.abs(ref), axis=-1, keepdims=True)
    assert np.max(np.abs(d["response"] - ref) / np.where(scale > 0, scale, 1.0)) < 1e-8
    assert str(d["loop"]) == loop and list(d["control_inputs"])[-1] == "imbalance_im"


def test_reduced_export_reports_its_error_against_the_full_model(rig):
    """The reported error against one computed here: the full export's and the reduced export's
    responses by dense solves on a 3000-point grid to the band, the same channel-relative measure."""
    full = rotorsim.linearize(rig, 6000.0, loop="open")
    f = np.geomspace(2.0, 2000.0, 3000)
    H = _response(full.A, full.B, full.C, full.D, f)
    errors = []
    for modes in (10, 20):
        red = rotorsim.linearize(rig, 6000.0, loop="open", n_modes=modes)
        assert red.model.startswith("reduced") and red.n_states < full.n_states
        Hr = _response(red.A, red.B, red.C, red.D, f)
        scale = np.max(np.abs(H), axis=0)
        mine = np.max(np.max(np.abs(Hr - H), axis=0)[scale > 0] / scale[scale > 0])
        assert 0.8 * mine <= red.reduction_error <= 1.25 * mine, (modes, red.reduction_error, mine)
        errors.append(red.reduction_error)
        assert "reduction error" in red.summary()
    assert errors[1] < 0.2 * errors[0] and errors[1] < 1e-3        # 20 modes: below 0.1 %
    assert full.reduction_error is None


def test_poles_beyond_the_band_are_named_and_the_default_loop_is_loud(rig, tmp_path, capsys):
    assert main(["plant", NASA, "--speed-rpm", "0", "--out", str(tmp_path / "o")]) == 0
    text = capsys.readouterr().out
    assert "LOOP CLOSED" in text and "--loop open" in text
    js = json.loads((tmp_path / "o" / "plant.json").read_text())
    p = np.array(js["poles"]["real"]) + 1j * np.array(js["poles"]["imag"])
    assert js["band_hz"] == 2000.0                    # 10 x the rig's 12000 rpm top speed
    assert js["poles_beyond_band"] == (np.abs(p) / (2 * np.pi) > 2000.0).tolist()
    n_beyond = int(np.sum(js["poles_beyond_band"]))
    assert 0 < n_beyond < p.size and f"{n_beyond} of {p.size} poles beyond the model's band" in text
    # within the band the least damping is the 434 Hz mode's; beyond it lie undamped mesh modes
    inside = p[~np.array(js["poles_beyond_band"])]
    assert np.min(-inside.real / np.abs(inside)) > 1e-4
    assert main(["plant", NASA, "--speed-rpm", "0", "--loop", "open"]) == 0
    assert "loop open" in capsys.readouterr().out
    code = main(["plant", NASA, "--speed-rpm", "0", "--frd"])
    err = capsys.readouterr().err
    assert code == 2 and "--frd" in err and "Traceback" not in err
    code = main(["plant", NASA, "--speed-rpm", "0", "--frd", "--from-hz", "0", "--out", str(tmp_path / "bad")])
    assert code == 2 and "--from-hz" in capsys.readouterr().err and not (tmp_path / "bad").exists()


def test_the_worked_python_control_example_runs_as_written(tmp_path, monkeypatch):
    control = pytest.importorskip("control")
    text = (ROOT / "docs" / "control.md").read_text()
    section = text[text.index("### Worked example: python-control"):]
    sh = re.search(r"```sh\n(.*?)\n```", section, re.S).group(1).strip()
    code = re.search(r"```python\n(.*?)\n```", section, re.S).group(1)
    argv = shlex.split(sh)
    assert argv[0] == "rotorsim"
    argv = [NASA if a == "rigs/nasa_lewis_avc.yaml" else a for a in argv[1:]]
    monkeypatch.chdir(tmp_path)
    assert main(argv) == 0
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(code, "docs/control.md", "exec"), {"__name__": "__docs__"})
    printed = out.getvalue()
    gm = float(re.search(r"gain margin ([-0-9.]+) dB at ([0-9.]+) Hz", printed).group(1))
    ref = rotorsim.margins(rotorsim.load_rig(NASA), [0.0]).loops[0]
    assert abs(gm - ref.gain_margin_db[0]) < 0.01                     # python-control interpolates the FRD
    assert "gain margin 27.22 dB at 1072.1 Hz" in printed             # what the doc says it prints
    assert "least damping within 2000 Hz: 0.000933 (72 states)" in printed
    assert control.__version__
