"""``rotorsim draw RIG [--out DIR] [--nodes]``: the model as built, to scale, as PNG and SVG.

The picture every rotordynamics user looks at first to catch a wrong model: shaft sections,
disks, bearings (by model type), housings, supports, actuators, sensors and imbalance where
the built plant has them (:mod:`rotorsim.analysis.drawing`).  ``draw.png``, ``draw.svg`` and
``draw.json`` are rendered in memory and written as one set (:func:`rotorsim.io.write_file_set`);
a refused rig writes nothing.
"""
from __future__ import annotations

from .common import add_set_option, check_out_folder, load_cli_rig, print_text, refuse
from ..io import json_bytes, write_file_set


def add_parser(sub) -> None:
    p = sub.add_parser("draw", help="draw the model to scale (PNG and SVG): sections, disks, bearings, "
                                    "housings, supports, actuators, sensors, imbalance")
    p.add_argument("rig", help="rig file (YAML)")
    add_set_option(p)
    p.add_argument("--out", metavar="DIR", default=".",
                   help="folder for draw.png, draw.svg and draw.json (all written before any replaces "
                        "an old one)")
    p.add_argument("--nodes", action="store_true", help="number the mesh's nodes (from 1) and mark the "
                                                        "element boundaries")
    p.set_defaults(func=run)


def run(args) -> int:
    import matplotlib.pyplot as plt

    from .. import draw
    from ..io import png_bytes, svg_bytes

    check_out_folder(args.out)
    result = draw(load_cli_rig(args), nodes=args.nodes)
    fig = result.plot()
    try:
        files = {"draw.png": png_bytes(fig), "draw.svg": svg_bytes(fig), "draw.json": json_bytes(result.to_dict())}
    finally:
        plt.close(fig)
    try:
        written = write_file_set(args.out, "draw", files)
    except OSError as err:
        raise refuse("--out", args.out, f"a folder the drawing can be written to ({err.strerror or err})") from None
    print_text(result.summary())
    print_text("wrote " + ", ".join(str(p) for p in written))
    return 0
