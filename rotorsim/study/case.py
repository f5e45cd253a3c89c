"""One case of a study: the base rig with the case's values set, built once, every compute run on it.

Runs in a worker (a process of the pool, a Dask worker), so everything it needs
arrives in a :class:`CaseContext` (plain data, pickled once per batch) and it
returns plain rows.  A case that fails is a row too: its ``status`` says why (the
rig's refusal of a value, a singular solve) and its results are empty.

Columns: each compute's, as :mod:`rotorsim.study.computes` declares them.
"""
from __future__ import annotations

import traceback
import threading
import warnings
from dataclasses import dataclass

from ..errors import InputError
from .computes import COMPUTES


@dataclass(frozen=True)
class CaseContext:
    """What every case of a study shares: the base rig's parsed mapping and the computes."""

    base: dict
    source: str
    compute: tuple     # spec.Compute


_WARNINGS_LOCK = threading.Lock()
# the plant of this process's last case: the next case with the same rotor (a controller
# or actuator varied) takes its structure and reduced rotors (plant.build's ``reuse``)
_LAST_PLANT: dict = {}

def prefixes(compute) -> list[str]:
    """Column prefix of each compute: its analysis, numbered from the second of a kind."""
    seen, out = {}, []
    for c in compute:
        seen[c.analysis] = seen.get(c.analysis, 0) + 1
        out.append(c.analysis if seen[c.analysis] == 1 else f"{c.analysis}_{seen[c.analysis]}")
    return out


def judged_elsewhere(c, compute) -> bool:
    """A sweep whose speeds a stability compute of the same loop covers: that compute is
    the verdict, and the sweep's own advisory check (13 reduced-model eigen solutions)
    would repeat it."""
    lo, hi = float(c.params["from_rpm"]), float(c.params["to_rpm"])
    return any(o.analysis == "stability" and o.params["avc"] == c.params["avc"] and
               float(o.params["from_rpm"]) <= lo and float(o.params["to_rpm"]) >= hi for o in compute)


def compute_on(plant, c, prefix: str, judged: bool = False) -> dict:
    """One compute's result columns for a built plant (the single-run analysis, unchanged;
    ``judged``: a sweep's stability is judged by another compute of the case)."""
    declared = COMPUTES[c.analysis]
    return declared.columns(prefix, declared.run(plant, c.params, judged), c.params)


def run_case(context: CaseContext, index: int, values: dict) -> dict:
    """The row of one case: ``case``, its values, its results, ``status`` and ``warnings``."""
    from ..plant import build
    from ..rig import rig_from_dict
    row = {"case": index, **values}
    caught = []
    try:
        # warnings' filters and records are process-wide: cases on threads of one process
        # (an in-process Dask cluster) take turns, so each row gets its own warnings
        with _WARNINGS_LOCK, warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            plant = build(rig_from_dict(context.base, context.source, overrides=values),
                          reuse=_LAST_PLANT.get("plant"))
            _LAST_PLANT["plant"] = plant
            for c, prefix in zip(context.compute, prefixes(context.compute)):
                judged = c.analysis == "sweep" and judged_elsewhere(c, context.compute)
                row.update(compute_on(plant, c, prefix, judged))
        row["status"] = "ok"
    except InputError as err:
        row["status"] = "refused: " + "; ".join(p.message() for p in err.problems)
    except (MemoryError, KeyboardInterrupt):
        raise
    except Exception as err:   # a singular solve, an eigen failure: this case's, not the study's
        last = traceback.extract_tb(err.__traceback__)[-1]
        row["status"] = f"failed: {type(err).__name__}: {err} (at {last.name})"
    row["warnings"] = "; ".join(dict.fromkeys(str(w.message) for w in caught))
    return row


def run_batch(context: CaseContext, batch: list) -> list[dict]:
    """Rows of a batch of ``(index, values)`` cases, in order (the unit of work sent to a worker)."""
    from ..threads import blas_limited
    with blas_limited():
        return [run_case(context, i, v) for i, v in batch]
