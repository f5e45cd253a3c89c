"""``rotorsim bearing RIG NAME``: a plain journal bearing's table over its speeds."""
from __future__ import annotations

from .common import add_output_options, add_set_option, emit_result, load_cli_rig


def add_parser(sub) -> None:
    p = sub.add_parser("bearing", help="a plain journal bearing's eccentricity, film and coefficients over speed")
    p.add_argument("rig", help="rig file (YAML)")
    p.add_argument("name", help="the bearing's name in the rig")
    add_set_option(p)
    add_output_options(p)
    p.set_defaults(func=run)


def run(args) -> int:
    from ..analysis.bearing_table import bearing_table
    from .common import check_out_folder

    check_out_folder(args.out)
    return emit_result(bearing_table(load_cli_rig(args), args.name), args, "bearing")
