"""docs/bearings.md: its plug-in walk-through runs, is the damper it describes, and its
entry point and rig entry agree with it."""
import re
import tomllib
from pathlib import Path

import numpy as np
import pytest
import yaml

DOC = (Path(__file__).resolve().parents[1] / "docs" / "bearings.md").read_text()
SECTION = DOC[DOC.index("## Writing a bearing model plug-in"):]


def _blocks(text, lang):
    return re.findall(rf"```{lang}\n(.*?)```", text, flags=re.S)


def test_plugin_walk_through(capsys):
    ns = {}
    exec(_blocks(SECTION, "python")[0], ns)
    cls = ns["SqueezeFilmDamper"]
    # by hand: pi mu R L^3 / (2 C^3) for the centred short pi-film damper
    c = np.pi * 0.01 * 0.05 * 0.02 ** 3 / (2 * (2e-4) ** 3)
    np.testing.assert_allclose(ns["damper"].coefficients(5000.0).C, c * np.eye(2), rtol=1e-12)
    entry = tomllib.loads(_blocks(SECTION, "toml")[0])["project"]["entry-points"]["rotorsim.bearings"]
    rig = yaml.safe_load(_blocks(SECTION, "yaml")[0])["bearings"][0]
    assert set(entry) == {cls.type_name} == {rig["type"]}
    assert cls.from_params(rig["params"]).coefficients(0.0).K[0, 0] == 2.0e6
    with pytest.raises(ValueError, match="missing"):
        cls.from_params({"k": 1.0})


def test_rig_keys_example_is_a_valid_rig():
    from rotorsim.rig.loader import rig_from_dict

    (keys,) = [b for b in _blocks(DOC, "yaml") if "plain_journal" in b]
    entry = yaml.safe_load(keys)["bearings"][0]
    rig = rig_from_dict({"name": "doc", "materials": {"steel": {"E": 2e11, "nu": 0.3, "rho": 7800.0}},
                         "shaft": [{"length": 0.5, "od": 0.05, "material": "steel"}],
                         "bearings": [entry, dict(entry, name="b2", x=0.5)]})
    assert rig.bearings[0].params["grid"] == (180, 10) and len(rig.bearings[0].params["speeds_rpm"]) == 40
