"""The benchmark rotors: one uniform rotor, meshed with N shaft elements.

A steel shaft on two damped isotropic bearings at its ends, one rigid disk at
mid-span (given by mass properties) carrying an imbalance.  The same numbers
build the rotor in rotorsim (here) and in the peer code (``ross_worker.py``),
so both see the same physics.  N must be even so that the disk sits on a node.
"""
from __future__ import annotations

SIZES = (10, 50, 100, 200, 1000, 10000)
QUICK_SIZES = (10, 20)

# One place for the physical data, read by both codes.
ROTOR = {
    "length": 1.5, "od": 0.05, "id": 0.0,
    "E": 211.0e9, "G": 81.2e9, "rho": 7810.0,
    "disk": {"mass": 32.59, "Ip": 0.3296, "Id": 0.1781},
    "bearing": {"k": 1.0e7, "c": 1.0e3},
    "imbalance": 1.0e-4,             # kg m at the disk, phase 0
}

MODES_SPEED_RPM = 3000.0
MODES_COUNT = 12
CAMPBELL_SPEEDS = 20
CAMPBELL_MAX_RPM = 10000.0
SWEEP_SPEEDS = 1000
SWEEP_MAX_RPM = 10000.0


def poisson() -> float:
    """Poisson's ratio implied by E and G (the peer takes E and G too)."""
    return ROTOR["E"] / (2.0 * ROTOR["G"]) - 1.0


def shear_coefficient() -> float:
    """Cowper's coefficient for a solid circular section (given explicitly to both codes)."""
    nu = poisson()
    return 6.0 * (1.0 + nu) / (7.0 + 6.0 * nu)


def rig_dict(n_elements: int) -> dict:
    """The rotor as a rig mapping (``rig-format.md``) with ``n_elements`` shaft elements."""
    if n_elements < 2 or n_elements % 2:
        raise ValueError(f"n_elements must be even and >= 2, got {n_elements}")
    r = ROTOR
    mid = r["length"] / 2
    b = r["bearing"]
    return {
        "name": f"benchmark uniform rotor, {n_elements} elements",
        "beam": "timoshenko",
        "materials": {"steel": {"E": r["E"], "G": r["G"], "rho": r["rho"]}},
        "shaft": [{"length": r["length"], "od": r["od"], "id": r["id"], "material": "steel",
                   "elements": n_elements, "shear_coefficient": shear_coefficient()}],
        "disks": [{"name": "d1", "x": mid, **r["disk"]}],
        "bearings": [{"name": n, "x": x, "kxx": b["k"], "kyy": b["k"], "cxx": b["c"], "cyy": b["c"]}
                     for n, x in (("b1", 0.0), ("b2", r["length"]))],
        "imbalance": [{"x": mid, "amount": r["imbalance"], "phase_deg": 0.0}],
        "sensors": [{"name": "disk_x", "x": mid, "direction": "x"},
                    {"name": "disk_y", "x": mid, "direction": "y"}],
    }


def rig(n_elements: int):
    from rotorsim.rig import rig_from_dict
    return rig_from_dict(rig_dict(n_elements), source=f"<benchmark {n_elements}>")
