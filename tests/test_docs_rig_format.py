"""docs/rig-format.md is the whole rig format (issue 23 item 5): every key the loader accepts
is named in it, and its YAML examples load.

The keys come from the loader's own allowed-key tables (every ``*_KEYS`` table and choice
list of the rig validators, found by name, so a table added later is covered too) and from
the built-in actuators' refusals of an unknown parameter (which list the allowed ones): a
key the code accepts and the page does not name fails here.
"""
from __future__ import annotations

import copy
import importlib
import re
from pathlib import Path

import pytest
import yaml

from rotorsim.errors import InputError
from rotorsim.rig import rig_from_dict

ROOT = Path(__file__).resolve().parents[1]
DOC = (ROOT / "docs" / "rig-format.md").read_text()
CHOICES = ("BEAM_THEORIES", "DIRECTIONS", "SUPPORT_DOFS", "CONTROLLER_TYPES", "FILTER_TYPES",
           "BEARING_COEFFICIENTS", "BLOCK_TYPES")
YAML_BLOCKS = re.findall(r"^```yaml\n(.*?)^```", DOC, flags=re.S | re.M)


def _strings(value):
    if isinstance(value, str):
        yield value
    elif isinstance(value, dict):
        for k, v in value.items():
            yield from _strings(k)
            yield from _strings(v)
    elif isinstance(value, (tuple, list, set, frozenset)):
        for v in value:
            yield from _strings(v)


def loader_keys() -> dict[str, str]:
    """key -> the table it comes from, for every allowed-key table and choice list."""
    import pkgutil

    import rotorsim.rig
    out = {}
    for info in pkgutil.iter_modules(rotorsim.rig.__path__):    # every module of the loader
        name = f"rotorsim.rig.{info.name}"
        module = importlib.import_module(name)
        for attr, value in vars(module).items():
            if attr.endswith("_KEYS") or attr in CHOICES:
                for key in _strings(value):
                    out.setdefault(key, f"{name}.{attr}")
    return out


def actuator_param_keys() -> dict[str, str]:
    """The params keys of each built-in actuator type, as its refusal of an unknown one lists them."""
    from actuators.registry import BUILTINS, get_actuator_type
    out = {}
    for kind in BUILTINS:
        with pytest.raises(InputError) as err:
            get_actuator_type(kind).from_params({"not_a_key": 1.0})
        for p in err.value.problems:
            m = re.search(r"allowed keys(?: here)?: (.*)", p.expected)
            if m:
                for key in m.group(1).split(", "):
                    out.setdefault(key.strip(), f"actuators {kind}.params")
        out.setdefault("allow_unstable", "actuators (every type)")
    from actuators.piezo_stack import PHYSICAL_KEYS
    for key in PHYSICAL_KEYS:
        out.setdefault(key, "actuators piezohydraulic.params.piezo")
    return out


def _documented_words() -> set[str]:
    """Identifiers inside the page's inline code and code blocks."""
    spans = re.findall(r"^```\w*\n(.*?)^```", DOC, flags=re.S | re.M)
    spans += re.findall(r"`([^`\n]+)`", re.sub(r"^```\w*\n.*?^```", "", DOC, flags=re.S | re.M))
    return {w for s in spans for w in re.findall(r"[A-Za-z_][A-Za-z0-9_]*", s)}


def test_the_tables_are_found():
    keys = loader_keys()
    for key in ("kxx", "mxy", "housing", "internal", "bandwidth_hz", "capacitance_f", "delay_s",
                "depth_db", "inputs", "diametral_m", "density_ratio", "stages", "fix", "phase_deg"):
        assert key in keys, key
    params = actuator_param_keys()
    for key in ("piezo", "hydraulic", "G21_inv", "input_gain", "command", "motion", "k", "gain",
                "mass_form", "c0", "d33n"):
        assert key in params, key


@pytest.mark.parametrize("source", ["loader", "actuators"])
def test_every_accepted_key_is_documented(source):
    keys = loader_keys() if source == "loader" else actuator_param_keys()
    words = _documented_words()
    missing = {k: where for k, where in keys.items() if k not in words and f"`{k}`" not in DOC}
    assert not missing, f"keys accepted but not in docs/rig-format.md: {missing}"


def _types_here(fragment) -> set:
    """The controller and actuator types a fragment uses that this checkout does not have."""
    from actuators.registry import registered_type_names
    from rotorsim.rig.validate_controller import CONTROLLER_TYPES
    used = {(fragment.get("controller") or {}).get("type")} - {None} - set(CONTROLLER_TYPES)
    used |= {a.get("type") for a in fragment.get("actuators") or ()} - set(registered_type_names())
    return used


def test_the_complete_example_and_every_fragment_load():
    """The first block whole, every later one merged onto it (its top-level keys replace the
    first's). A fragment of a type this checkout lacks (documented for a branch merged
    alongside) is skipped: at most two, so that the page cannot drift from the code."""
    assert len(YAML_BLOCKS) >= 10
    base = yaml.safe_load(YAML_BLOCKS[0])
    rig = rig_from_dict(base, source="rig-format.md: the complete example")
    assert len(rig.sensors) == 2 and len(rig.actuators) == 2 and rig.controller is not None
    skipped = []
    for i, block in enumerate(YAML_BLOCKS[1:], start=1):
        fragment = yaml.safe_load(block)
        if _types_here(fragment):
            skipped.append((i + 1, _types_here(fragment)))
            continue
        data = copy.deepcopy(base)
        data.update(fragment)
        rig_from_dict(data, source=f"rig-format.md yaml block {i + 1}: {sorted(fragment)}")
    assert len(skipped) <= 2, skipped


def test_the_contract_keys_keep_working():
    """/work/shared/rig-format.md's own example (the original contract), its housing line
    uncommented so its actuator on housing:b1 has one, loads: every key it defines works."""
    base = yaml.safe_load(YAML_BLOCKS[0])
    contract = copy.deepcopy(base)
    contract["bearings"][0]["housing"] = {"mass": 0.8, "kxx": 5.0e6, "kyy": 5.0e6, "cxx": 50, "cyy": 50}
    contract["sensors"] = [{"name": "px", "x": 0.1651, "direction": "x", "gain": 7874.0}]
    contract["actuators"] = [dict(base["actuators"][0]), dict(base["actuators"][0], name="ax2")]
    contract["controller"] = {"type": "pd", "kp": 5.06, "kd": 0.004, "derivative_filter_hz": 2000,
                              "loops": [{"sensor": "px", "actuator": "ax1"},
                                        {"sensor": "px", "actuator": "ax2", "gain": -1}]}
    rig_from_dict(contract, source="the contract's example")
