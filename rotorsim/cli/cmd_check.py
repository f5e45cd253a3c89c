"""``rotorsim check RIG``: validate a rig file and say what it holds: its total mass, shaft
length and static bearing loads (the only computation: one static solve), with warnings on
values that usually mean wrong units (:mod:`rotorsim.rig.unit_checks`; never a refusal).

What it says about stability is only what can be shown from the file: a bare rotor
with symmetric positive semi-definite bearings and no internal damping cannot gain
energy (:mod:`rotorsim.analysis.passivity`).  Actuators are not proven passive here
(the built-in hydraulic fit feeds power into the station between about 159 and
1628 Hz), so with any actuator attached the statement is "check it with
``rotorsim stability``", never "cannot become unstable".
"""
from __future__ import annotations

import json
import sys

import numpy as np

from .common import add_set_option, load_cli_rig
from ..rig.unit_checks import shaft_mass_kg, unit_warnings

#: where actuators are screened for bands in which they feed power (Hz)
SCREEN_HZ = np.logspace(-1, 5, 2001)


def add_parser(sub) -> None:
    p = sub.add_parser("check", help="validate a rig file (exit 0 if accepted, 2 with every problem if not)")
    p.add_argument("rig", help="rig file (YAML)")
    add_set_option(p)
    p.add_argument("--json", action="store_true", help="print what the rig holds as JSON on stdout")
    p.set_defaults(func=run)


def _active_bands(rig) -> dict:
    """Per actuator, the bands of :data:`SCREEN_HZ` where it feeds power with zero command."""
    out = {}
    for a in rig.actuators:
        bands = getattr(a.model, "active_bands", None)
        out[a.name] = [[float(lo), float(hi)] for lo, hi in bands(SCREEN_HZ)] if bands else []
    return out


def report(rig, source: str) -> dict:
    """What ``check`` says about an accepted rig, as JSON-ready data."""
    from ..analysis.passivity import passive_rotor
    from ..model import build_mesh

    mesh = build_mesh(rig)
    ctrl = rig.controller
    controller = None
    if ctrl is not None:
        controller = {"type": ctrl.type, "mimo": bool(ctrl.is_mimo),
                      "inputs": len(ctrl.inputs) if ctrl.is_mimo else None,
                      "outputs": len(ctrl.outputs) if ctrl.is_mimo else None,
                      "loops": None if ctrl.is_mimo else len(ctrl.loops)}
    bare = passive_rotor(rig, [0.0, float("inf")])
    return {
        "file": source, "accepted": True, "name": rig.name, "beam": rig.beam,
        "shaft_length_m": float(rig.length), "sections": len(rig.shaft),
        "elements": int(mesh.n_elements), "nodes": int(mesh.n_nodes),
        "disks": len(rig.disks), "bearings": len(rig.bearings),
        "housings": sum(b.housing is not None for b in rig.bearings),
        "supports": len(rig.supports), "imbalances": len(rig.imbalance),
        "sensors": [s.name for s in rig.sensors], "actuators": [a.name for a in rig.actuators],
        "controller": controller,
        # True: shown unable to go unstable at any speed; False: may; None: not shown either way
        "passive_without_actuators": bare,
        "passive_with_actuators": None if rig.actuators else bare,
        "actuator_active_bands_hz": _active_bands(rig),
        **_masses_and_loads(rig),
        **_amb_static(rig),
        "unit_warnings": unit_warnings(rig),
    }


def _masses_and_loads(rig) -> dict:
    """Total mass (shaft and disks, by hand) and each bearing's static load (the plant's
    statics, gravity along -y; None when the plant cannot be built)."""
    from ..analysis.api617 import GRAVITY, bearing_static_loads_kg, load_flags
    from ..errors import InputError
    from ..plant import build

    shaft = shaft_mass_kg(rig)
    disks = float(sum(d.mass for d in rig.disks))
    try:
        loads = bearing_static_loads_kg(build(rig)) if rig.bearings else {}
    except (InputError, ValueError, RuntimeError):
        loads = None
    return {"total_mass_kg": shaft + disks, "shaft_mass_kg": shaft, "disk_mass_kg": disks,
            "bearing_static_loads_kg": loads,
            "bearing_load_flags": None if loads is None else load_flags(loads, shaft + disks),
            "bearing_static_loads_n": None if loads is None else {k: v * GRAVITY for k, v in loads.items()}}


def _amb_static(rig) -> dict:
    """``amb_static_loads``: each magnetic bearing's share of the weight at rest, centred
    (``{}`` without AMBs, None when the plant cannot be built or the rotor is not held);
    ``amb_controller_offsets``: where the rig's controller holds them instead (None with
    integral action or no controller): :mod:`rotorsim.analysis.levitation`."""
    from ..analysis.levitation import AMB_TYPE, amb_static_loads, controller_offsets
    from ..errors import InputError
    from ..plant import build

    if not any(a.type == AMB_TYPE for a in rig.actuators):
        return {"amb_static_loads": {}, "amb_controller_offsets": None}
    try:
        plant = build(rig)
        return {"amb_static_loads": amb_static_loads(plant), "amb_controller_offsets": controller_offsets(plant)}
    except (InputError, ValueError, RuntimeError):
        return {"amb_static_loads": None, "amb_controller_offsets": None}


def _amb_lines(data: dict) -> list[str]:
    loads = data["amb_static_loads"]
    if loads is None:
        return ["  magnetic bearings at rest: not determined (bearings and AMB axes do not hold the rotor "
                "at rest)"]
    lines = []
    if not data["bearings"] and not data["supports"]:
        lines.append("  no bearings: the rotor is held by its magnetic bearings alone (their negative "
                     "stiffness makes it unstable with zero command)")
    for name, d in (loads or {}).items():
        text = (f"  AMB {name} at rest, centred (as integral action holds it): load {d['load_n']:.4g} N, "
                f"static control current {d['static_current_a']:.4g} A")
        if d["capacity_n"] is not None:
            text += f", capacity {d['capacity_n']:.4g} N, margin {d['margin_n']:.4g} N"
            if d["margin_n"] < 0:
                text += " (OVERLOADED: the weight share exceeds the linear load capacity)"
        lines.append(text)
        off = (data["amb_controller_offsets"] or {}).get(name)
        if off is not None and (off["offset_m"] or off["current_a"]):
            text = (f"    with this controller (no integral action): off centre by {off['offset_m'] * 1e6:.4g} um"
                    f" along its line of action, control current {off['current_a']:.4g} A")
            room = off.get("room_m")
            if room is not None and abs(off["offset_m"]) > room:
                text += (f" -- BEYOND the {room * 1e6:.4g} um it has (touchdown clearance or air gap): the "
                         "loop's static stiffness (ki gain g_s kp - ks) is too small to hold the rotor, "
                         "and the linearized force law does not apply there")
            lines.append(text)
    return lines


def _stability_lines(data: dict, path: str) -> list[str]:
    if data["passive_without_actuators"] and not data["bearings"] and not data["supports"]:
        # nothing holds the rotor but its actuators: "cannot become unstable" would mislead
        lines = ["  without actuators nothing holds the rotor (no bearings, no supports): it is free-free, "
                 "its rigid-body modes at 0 Hz"]
    elif data["passive_without_actuators"]:
        lines = ["  without actuators the rotor cannot become unstable at any speed (symmetric, "
                 "positive semi-definite bearing coefficients; no internal shaft damping)"]
    else:
        lines = ["  without actuators the rotor may become unstable (cross-coupled or indefinite bearing "
                 "coefficients, or internal shaft damping): see `rotorsim stability`"]
    if not data["actuators"]:
        return lines
    lines.append(f"  with its actuators attached it is not shown stable: check `rotorsim stability {path}"
                 " --avc off` (zero command)" + (" and --avc on" if data["controller"] else ""))
    for name, bands in data["actuator_active_bands_hz"].items():
        if bands:
            where = ", ".join(f"{lo:.4g}..{hi:.4g} Hz" for lo, hi in bands)
            lines.append(f"    actuator {name} feeds power into its station at {where} (zero command;"
                         " screened 0.1 Hz..100 kHz)")
    return lines


def run(args) -> int:
    rig = load_cli_rig(args)
    data = report(rig, args.rig)
    if args.json:
        json.dump(data, sys.stdout, indent=2)
        sys.stdout.write("\n")
        return 0
    print(f"{args.rig}: accepted: {rig.name}")
    print(f"  {rig.beam} beam, shaft {rig.length:g} m in {data['sections']} sections, "
          f"{data['elements']} elements, {data['nodes']} nodes")
    print(f"  {data['disks']} disks, {data['bearings']} bearings ({data['housings']} in housings), "
          f"{data['supports']} supports, {data['imbalances']} imbalances")
    ctrl, c = rig.controller, data["controller"]
    if ctrl is None:
        what = ""
    elif c["mimo"]:
        what = f", {ctrl.type} controller with {c['inputs']} inputs and {c['outputs']} outputs"
    else:
        what = f", {ctrl.type} controller with {c['loops']} loops"
    print(f"  {len(rig.sensors)} sensors, {len(rig.actuators)} actuators{what}")
    print(f"  total mass {data['total_mass_kg']:.4g} kg (shaft {data['shaft_mass_kg']:.4g} kg, disks "
          f"{data['disk_mass_kg']:.4g} kg), shaft length {rig.length:g} m")
    loads = data["bearing_static_loads_n"]
    if loads:
        print("  static bearing loads (gravity along -y): " + ", ".join(
            f"{b} {n:.4g} N ({data['bearing_static_loads_kg'][b]:.4g} kg)" for b, n in loads.items())
              + " (signed: positive holds the shaft up)")
        for b, why in data["bearing_load_flags"].items():
            print(f"  look at bearing {b}: {why}")
    if data["amb_static_loads"] != {}:
        print("\n".join(_amb_lines(data)))
    import warnings
    for w in data["unit_warnings"]:
        warnings.warn(w + " (the rig is accepted as written)", RuntimeWarning)
    print("\n".join(_stability_lines(data, args.rig)))
    print(f"  look at the model as built (to scale, PNG and SVG): rotorsim draw {args.rig} --out DIR")
    return 0
