"""Rig builders shared by the FE tests (plain dicts through the real loader)."""
from __future__ import annotations

from rotorsim.rig import rig_from_dict

STEEL = {"E": 2.1e11, "nu": 0.3, "rho": 7800.0}


def uniform_shaft(length=1.0, od=0.05, id_=0.0, elements=20, beam="timoshenko", supports=True, **extra):
    data = {
        "name": "uniform shaft",
        "beam": beam,
        "materials": {"steel": dict(STEEL)},
        "shaft": [{"length": length, "od": od, "id": id_, "material": "steel", "elements": elements}],
    }
    if supports:
        data["supports"] = [{"x": 0.0, "fix": ["x", "y"]}, {"x": length, "fix": ["x", "y"]}]
    data.update(extra)
    return rig_from_dict(data, source="<test>")
