"""Misbehaving actuator plug-ins are contained (issue 13, item 2).

Before: a plug-in calling sys.exit on import made `rotorsim actuators` a silent exit 0;
one that hung on import hung `actuators` and the refusal of any misspelt type; a
from_params returning None dropped the actuator and failed later with KeyError; a
transfer function NaN away from the loader's two probe frequencies wrote NaN files and
exited 1.  The plug-ins are installed into a throwaway folder (a dist-info entry
point on sys.path for this test only), never into the environment.
"""
import importlib
import sys
import threading

import pytest

import rotorsim
import yaml

import actuators.registry as registry
from rotorsim.cli import main

from avc_helpers import avc_rig_dict

PLUGINS = {
    "exits_on_import": "import sys\nsys.exit(3)\n",
    "base_exception_on_import": "class Boom(BaseException):\n    pass\nraise Boom('not an Exception')\n",
    # blocks until the fixture's teardown opens the gate: a hang the test can end
    "hangs_on_import": "import rst_h_gate\nrst_h_gate.OPEN.wait()\n",
}
GOOD = '''
import numpy as np
from actuators import Actuator
from rotorsim.lti import tf


class _Spring(Actuator):
    description = "test"

    @classmethod
    def from_params(cls, params, key_path="params"):
        return cls()

    def channels(self):
        return tf([1.0], [1.0]), tf([-1.0e5], [1.0])


class ExitsInFromParams(_Spring):
    type_name = "exits_in_from_params"

    @classmethod
    def from_params(cls, params, key_path="params"):
        raise SystemExit(0)


class ReturnsNone(_Spring):
    type_name = "returns_none"

    @classmethod
    def from_params(cls, params, key_path="params"):
        return None


class NanAway(_Spring):
    """Finite at the loader's probes (1 Hz, 1 kHz), NaN from 20 to 500 Hz."""
    type_name = "nan_away"

    def transfer(self, s):
        s = np.asarray(s, dtype=complex)
        f = np.abs(s.imag) / (2 * np.pi)
        bad = (f > 20) & (f < 500)
        return np.where(bad, np.nan, 1.0) + 0j * s, np.where(bad, np.nan, -1.0e5) + 0j * s
'''


@pytest.fixture
def plugins(tmp_path, monkeypatch):
    dist = tmp_path / "rotorsim_hostile_plugins-0.0.1.dist-info"
    dist.mkdir()
    (dist / "METADATA").write_text("Metadata-Version: 2.1\nName: rotorsim-hostile-plugins\n"
                                   "Version: 0.0.1\n")
    lines = [f"{name} = rst_h_{name}:X" for name in PLUGINS]
    lines += ["exits_in_from_params = rst_h_good:ExitsInFromParams",
              "returns_none = rst_h_good:ReturnsNone", "nan_away = rst_h_good:NanAway"]
    (dist / "entry_points.txt").write_text("[rotorsim.actuators]\n" + "\n".join(lines) + "\n")
    for name, body in PLUGINS.items():
        (tmp_path / f"rst_h_{name}.py").write_text(body)
    (tmp_path / "rst_h_good.py").write_text(GOOD)
    (tmp_path / "rst_h_gate.py").write_text("import threading\nOPEN = threading.Event()\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    monkeypatch.setattr(registry, "IMPORT_TIMEOUT_S", 0.5)
    importlib.invalidate_caches()
    yield tmp_path
    gate = sys.modules.get("rst_h_gate")
    if gate is not None:          # let the hung import finish, then forget every test module
        gate.OPEN.set()
        for thread in threading.enumerate():
            if thread.name.startswith("rotorsim-plugin-import-"):
                thread.join()
    for name in [m for m in sys.modules if m.startswith("rst_h_")]:
        del sys.modules[name]


def _rig(tmp_path, kind):
    data = avc_rig_dict()
    data["actuators"][0]["type"] = kind
    data["actuators"][0]["params"] = {}
    path = tmp_path / f"{kind}.yaml"
    path.write_text(yaml.safe_dump(data))
    return str(path)


def test_listing_reports_each_broken_plugin_and_ends(plugins, capsys):
    assert main(["actuators"]) == 0         # it ends although one import never does
    lines = {ln.split()[0]: ln for ln in capsys.readouterr().out.splitlines()}
    assert "BROKEN" in lines["exits_on_import"] and "SystemExit: 3" in lines["exits_on_import"]
    assert "Boom: not an Exception" in lines["base_exception_on_import"]
    assert "did not finish within 0.5 s" in lines["hangs_on_import"]
    assert "[built-in]" in lines["piezohydraulic"]


def test_misspelt_type_is_refused_without_importing_plugins(plugins, monkeypatch, capsys):
    loaded = []
    real = registry._bounded_load
    monkeypatch.setattr(registry, "_bounded_load", lambda ep: loaded.append(ep.name) or real(ep))
    assert main(["check", _rig(plugins, "pusherr")]) == 2
    err = capsys.readouterr().err
    assert "actuators[0].type: found 'pusherr'" in err
    assert "hangs_on_import" in err and "exits_on_import" in err      # listed by name
    assert loaded == []


@pytest.mark.parametrize("kind,words", [
    ("exits_on_import", "SystemExit"),
    ("hangs_on_import", "did not finish"),
    ("exits_in_from_params", "SystemExit"),
    ("returns_none", "returned None"),
])
def test_a_rig_using_a_broken_plugin_is_refused(plugins, kind, words, capsys):
    assert main(["check", _rig(plugins, kind)]) == 2
    err = capsys.readouterr().err
    assert "actuators[0]" in err and words in err and "internal error" not in err


def test_nan_away_from_the_probes_is_refused_when_evaluated(plugins, tmp_path, capsys):
    rig = _rig(plugins, "nan_away")
    rotorsim.load_rig(rig)                  # finite at the loader's probe frequencies
    assert main(["check", rig]) == 2        # check evaluates it over 0.1 Hz..100 kHz (active bands)
    assert "finite at every frequency" in capsys.readouterr().err
    out = tmp_path / "out"
    assert main(["sweep", rig, "--from-rpm", "0", "--to-rpm", "12000", "--points", "61",
                 "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert "actuator type 'nan_away'" in err and "finite at every frequency" in err
    assert "rst_h_good.NanAway" in err
    assert not out.exists() or not any(out.iterdir())
