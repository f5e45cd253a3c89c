"""A plug-in's own exception is told as its failure, once per type, traceback on --debug
(issue 23, item 12a).

Before: a ValueError raised in a plug-in's from_params was reported as "parameters a
'my_shaker' model can be built from", once per actuator using it, and ``--debug``
printed nothing more, so the plug-in's author never saw the failing line.
"""
import pickle

import pytest
import yaml

import rotorsim
from actuators import registry
from actuators.base import Actuator
from rotorsim.cli import main
from rotorsim.errors import InputError
from rotorsim.lti import tf
from tests.avc_helpers import avc_rig_dict


class BadFromParams(Actuator):
    type_name = "test_bad_from_params"
    description = "raises in from_params (test)"

    @classmethod
    def from_params(cls, params, key_path="params"):
        gain = params["gain"]
        return cls(1.0 / (gain - gain))     # ZeroDivisionError: the author's bug, on this line

    def channels(self):  # pragma: no cover - never reached
        return tf([1.0], [1.0]), tf([0.0], [1.0])


class BadChannels(Actuator):
    type_name = "test_bad_channels"
    description = "raises in channels (test)"

    @classmethod
    def from_params(cls, params, key_path="params"):
        return cls()

    def channels(self):
        raise ValueError("coil table not loaded")


class BadStructure(BadChannels):
    type_name = "test_bad_structure"

    def channels(self):
        return tf([1.0], [1.0]), tf([0.0], [1.0])

    def structure(self):
        raise KeyError("armature")


@pytest.fixture(autouse=True)
def bad_plugins(monkeypatch):
    monkeypatch.setitem(registry.BUILTINS, "test_bad_from_params", f"{__name__}:BadFromParams")
    monkeypatch.setitem(registry.BUILTINS, "test_bad_channels", f"{__name__}:BadChannels")
    monkeypatch.setitem(registry.BUILTINS, "test_bad_structure", f"{__name__}:BadStructure")


def rig_file(tmp_path, kind):
    d = avc_rig_dict()
    for a in d["actuators"]:       # every actuator of the rig uses the failing type
        a["type"], a["params"] = kind, {"gain": 2.0}
    assert len(d["actuators"]) >= 2
    path = tmp_path / f"{kind}.yaml"
    path.write_text(yaml.safe_dump(d))
    return str(path), len(d["actuators"])


@pytest.mark.parametrize("kind,cls,error,method", [
    ("test_bad_from_params", "BadFromParams", "ZeroDivisionError: float division by zero", "from_params"),
    ("test_bad_channels", "BadChannels", "ValueError: coil table not loaded", "channels"),
    ("test_bad_structure", "BadStructure", "KeyError: 'armature'", "structure"),
])
def test_one_message_per_type_worded_as_the_plugins_failure(tmp_path, capsys, kind, cls, error, method):
    path, n = rig_file(tmp_path, kind)
    assert main(["check", path]) == 2
    err = capsys.readouterr().err
    lines = [ln for ln in err.splitlines() if "plug-in" in ln]
    assert len(lines) == 1, err                       # not once per actuator
    line = lines[0]
    assert f"plug-in {kind} ({__name__}:{cls}) raised {error} in {method}" in line
    assert all(f"actuators[{i}]" in line for i in range(n))    # every actuator using it named
    assert "expected parameters" not in err and "Traceback" not in err


def test_debug_prints_the_plugins_traceback_and_still_exits_2(tmp_path, capsys):
    path, _ = rig_file(tmp_path, "test_bad_from_params")
    assert main(["--debug", "check", path]) == 2
    err = capsys.readouterr().err
    assert "Traceback (most recent call last)" in err
    assert "return cls(1.0 / (gain - gain))" in err and __file__ in err   # the author's line
    assert err.count("Traceback (most recent call last)") == 1
    assert "internal error" not in err


def test_a_failure_at_evaluation_is_the_plugins_too_and_survives_pickling():
    model = BadChannels()
    with pytest.raises(InputError) as info:
        model.frequency_response([10.0])
    (problem,) = info.value.problems
    assert "raised ValueError: coil table not loaded in channels" in problem.message()
    assert 'raise ValueError("coil table not loaded")' in problem.trace
    # the CLI names the rig file in a problem that named none: the wording and trace stay
    (named,) = info.value.with_source("rig.yaml").problems
    assert named.message() == "rig.yaml: " + problem.message() and named.trace == problem.trace
    back = pickle.loads(pickle.dumps(named))      # text only: it crosses process boundaries
    assert back.message() == named.message() and back.trace == named.trace


def test_the_api_refusal_names_the_plugin(tmp_path):
    path, _ = rig_file(tmp_path, "test_bad_channels")
    with pytest.raises(InputError, match=r"plug-in test_bad_channels .* in channels"):
        rotorsim.load_rig(path)
