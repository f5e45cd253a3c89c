"""``rotorsim check RIG``: validate a rig file and say what it holds, computing nothing."""
from __future__ import annotations


def add_parser(sub) -> None:
    p = sub.add_parser("check", help="validate a rig file (exit 0 if accepted, 2 with every problem if not)")
    p.add_argument("rig", help="rig file (YAML)")
    p.set_defaults(func=run)


def run(args) -> int:
    from .. import load_rig
    from ..model import build_mesh

    rig = load_rig(args.rig)
    mesh = build_mesh(rig)
    print(f"{args.rig}: accepted: {rig.name}")
    print(f"  {rig.beam} beam, shaft {rig.length:g} m in {len(rig.shaft)} sections, "
          f"{mesh.n_elements} elements, {mesh.n_nodes} nodes")
    print(f"  {len(rig.disks)} disks, {len(rig.bearings)} bearings "
          f"({sum(b.housing is not None for b in rig.bearings)} in housings), {len(rig.supports)} supports, "
          f"{len(rig.imbalance)} imbalances")
    ctrl = rig.controller
    if ctrl is None:
        what = ""
    elif ctrl.is_mimo:
        what = f", {ctrl.type} controller with {len(ctrl.inputs)} inputs and {len(ctrl.outputs)} outputs"
    else:
        what = f", {ctrl.type} controller with {len(ctrl.loops)} loops"
    print(f"  {len(rig.sensors)} sensors, {len(rig.actuators)} actuators{what}")
    from ..analysis.passivity import passive_rotor

    if passive_rotor(rig, [0.0, float("inf")]):
        print("  without actuators the rotor cannot become unstable at any speed (symmetric, "
              "positive semi-definite bearing coefficients; no internal shaft damping)")
    else:
        print("  without actuators the rotor may become unstable (cross-coupled or indefinite bearing "
              "coefficients, or internal shaft damping): see `rotorsim stability`")
    return 0
