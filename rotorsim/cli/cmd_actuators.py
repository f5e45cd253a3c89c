"""``rotorsim actuators``: every actuator type, with its description and where it comes from."""
from __future__ import annotations

import json
import sys
from dataclasses import asdict


def add_parser(sub) -> None:
    p = sub.add_parser("actuators", help="list the actuator types (built-in and plug-ins)",
                       description="List every registered actuator type: built-ins and those"
                       " that installed packages declare in the entry-point group"
                       " rotorsim.actuators.  A plug-in that fails to load is listed with"
                       " its error.")
    p.add_argument("--json", action="store_true", help="print the list as JSON on stdout")
    p.set_defaults(func=run)


def run(args) -> int:
    from actuators import available_actuator_types

    types = available_actuator_types()
    if args.json:
        json.dump([asdict(t) for t in types], sys.stdout, indent=2)
        sys.stdout.write("\n")
        return 0
    width = max(len(t.name) for t in types)
    for t in types:
        text = t.description if t.error is None else f"BROKEN: {t.error}"
        print(f"{t.name:<{width}}  {text}  [{t.source}]")
    return 0
