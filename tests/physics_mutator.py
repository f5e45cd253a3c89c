"""A physics-aware mutator of rigs and studies, and a runner that judges every outcome.

Mutations a rotordynamicist's slips and stress tests produce (not random bytes: those are
tests/test_rig_fuzz.py's): bearing and housing coefficients scaled by decades, unit swaps
(mm for m, g for kg, N/mm for N/m, Hz for rpm), anisotropy and cross-coupling, actuators
moved to every node of the mesh, digital controllers with sample rates and delays from the
plausible to the absurd, and random study files (varied keys, ranges, distributions and
computes, some of them wrong).

Each case is a command line; the verdict (:func:`judge`) is one of:

* ``ok``: exit 0 and every number printed as JSON finite (null allowed), no NaN in CSVs;
* ``refused``: exit 2 and every error line names a key path or flag, the value found and
  what was expected (``rotorsim: error: SOURCE: KEY: found V; expected E``);
* anything else is a finding: exit 1 (internal error), a traceback, a NaN with exit 0,
  an unnamed refusal, or a hang (the per-case alarm or the subprocess timeout).
"""
from __future__ import annotations

import copy
import io
import json
import math
import random
import re
import signal
import sys
import contextlib
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
BASE_RIGS = ("housing_example", "friswell_5_9_1", "nasa_lewis_avc", "internal_damping")
COEFFS = ("kxx", "kyy", "kxy", "kyx", "cxx", "cyy", "cxy", "cyx", "mxx", "myy")
UNIT_FACTORS = {"m->mm": 1e3, "mm->m": 1e-3, "kg->g": 1e3, "N/m->N/mm": 1e-3, "rpm->Hz": 1 / 60.0,
                "Hz->rpm": 60.0, "GPa->Pa slip": 1e-9, "deg->rad": math.pi / 180}
UNIT_KEYS = ("x", "od", "id", "length", "width", "mass", "E", "rho", "Ip", "Id", "amount", "gain",
             "bandwidth_hz", "derivative_filter_hz", "kp", "kd")
_ERROR_LINE = re.compile(r"^rotorsim(?: \w[\w-]*)?: error: .+", re.M)
_NAMED = re.compile(r": (?:found .+|missing); expected .+|argument [-\w/ ]+: .+|the following arguments are required")


def base_rig(name: str) -> dict:
    """A shipped rig as plain data (YAML aliases, as the NASA rig's actuators share, unshared)."""
    from rotorsim.rig.loader import read_rig_data     # the rig reader's YAML: `on:` stays "on"
    data, _ = read_rig_data(ROOT / "rigs" / f"{name}.yaml")
    return json.loads(json.dumps(data))


def _numeric_leaves(obj, path=()):
    items = obj.items() if isinstance(obj, dict) else enumerate(obj) if isinstance(obj, list) else ()
    for k, v in items:
        if isinstance(v, (int, float)) and not isinstance(v, bool):
            yield path + (k,), v
        else:
            yield from _numeric_leaves(v, path + (k,))


def _set(obj, path, value):
    for k in path[:-1]:
        obj = obj[k]
    obj[path[-1]] = value


def _node_positions(rig: dict) -> list[float]:
    xs, x = [0.0], 0.0
    for section in rig.get("shaft", []):
        n = int(section.get("elements", 1))
        for i in range(1, n + 1):
            xs.append(x + float(section["length"]) * i / n)
        x += float(section["length"])
    return xs


# -- the mutations: each takes (rng, rig dict) and returns a description ------------------------
def scale_by_decades(rng, rig):
    targets = [b for b in rig.get("bearings", [])] + [b["housing"] for b in rig.get("bearings", [])
                                                      if isinstance(b.get("housing"), dict)]
    if not targets:
        return "no bearings"
    b, key = rng.choice(targets), rng.choice(COEFFS)
    factor = 10.0 ** rng.choice([-12, -8, -4, -2, 2, 4, 8, 12, 16])
    old = b.get(key, 1e6 if key[0] == "k" else 100.0 if key[0] == "c" else 0.1)
    if isinstance(old, dict) and isinstance(old.get("value"), list):          # a speed table: scale its values
        old["value"] = [v * factor if isinstance(v, (int, float)) else v for v in old["value"]]
    elif isinstance(old, (int, float)):
        b[key] = old * factor
    else:
        return f"{key}: not a number"
    return f"{key} x {factor:g}"


def unit_swap(rng, rig):
    leaves = [(p, v) for p, v in _numeric_leaves(rig) if p[-1] in UNIT_KEYS]
    if not leaves:
        return "no unit leaf"
    (path, value), (name, factor) = rng.choice(leaves), rng.choice(sorted(UNIT_FACTORS.items()))
    _set(rig, path, value * factor)
    return f"{'.'.join(map(str, path))} {name}"


def anisotropy(rng, rig):
    if not rig.get("bearings"):
        return "no bearings"
    b = rng.choice(rig["bearings"])
    ratio = 10.0 ** rng.uniform(0.5, 5)
    for key, f in (("kxx", ratio), ("kyy", 1 / ratio)):
        if isinstance(b.get(key), (int, float)):
            b[key] = b[key] * f
    k = b.get("kxx") if isinstance(b.get("kxx"), (int, float)) else 1e7
    cross = rng.choice([0.0, 0.1, 1.0, 10.0, -3.0])
    b["kxy"], b["kyx"] = cross * k, -cross * k
    return f"anisotropy {ratio:.3g}, cross {cross:g}"


def actuator_at_node(rng, rig, node=None):
    acts = rig.get("actuators") or []
    if not acts:
        return "no actuators"
    nodes = _node_positions(rig)
    x = nodes[node % len(nodes)] if node is not None else rng.choice(nodes)
    a = rng.choice(acts)
    a.pop("on", None)
    a["x"] = x
    return f"actuator {a['name']} at x = {x:g}"


def digital_controller(rng, rig):
    c = rig.get("controller")
    if not isinstance(c, dict):
        return "no controller"
    rate = rng.choice([0.5, 1.0, 10.0, 200.0, 2e3, 2e4, 1e6, 1e7, 1e8, 1e-300])
    c["sample_rate_hz"] = rate
    c["delay_s"] = rng.choice([0.0, 1e-300, 1e-9, 1e-5, 1e-3, 0.5 / rate, 2000.0 / rate, 2.0])
    if rng.random() < 0.3:
        c["filters"] = [rng.choice([{"type": "notch", "freq_hz": rng.choice([50.0, 1e3, 1e13]), "width_hz": 10.0},
                                    {"type": "low_pass", "freq_hz": rng.choice([1e3, 1e-3, 5e12])},
                                    {"type": "lead_lag", "zero_hz": 100.0, "pole_hz": 1e4}])]
    return f"digital {rate:g} Hz, delay {c['delay_s']:g} s"


def coarse_mesh(rng, rig):
    section = rng.choice(rig["shaft"])
    section["elements"] = rng.choice([1, 1, 2])
    return f"{len(rig['shaft'])} sections, one of {section['elements']} elements"


def heavy_disk(rng, rig):
    if not rig.get("disks"):
        return "no disks"
    d = rng.choice(rig["disks"])
    factor = 10.0 ** rng.choice([2, 4, 6, 9])
    for key in ("mass", "Ip", "Id", "width"):
        if isinstance(d.get(key), (int, float)):
            d[key] = d[key] * factor
    if rng.random() < 0.5 and isinstance(d.get("Ip"), (int, float)) and isinstance(d.get("Id"), (int, float)):
        d["Ip"] = 2 * d["Id"]            # a thin disk: its forward conical mode never meets 1X
    return f"disk {d.get('name')} x {factor:g}"


def bearing_mass(rng, rig):
    if not rig.get("bearings"):
        return "no bearings"
    b = rng.choice(rig["bearings"])
    b.update(rng.choice([{"mxx": -10.0, "myy": -10.0}, {"mxx": -0.05, "myy": -0.05}, {"mxy": 0.5, "myx": -0.5},
                         {"mxx": 1.0, "myy": 1.0, "mxy": 3.0, "myx": 3.0},
                         {"mxx": {"speed_rpm": [0, 9000], "value": [0.0, -50.0]}}]))
    return "bearing mass " + ", ".join(f"{k}" for k in ("mxx", "myy", "mxy", "myx") if k in b)


def number_text(rng, rig):
    """A number written in a form the grammar refuses (as a user types it; YAML then keeps a string)."""
    leaves = list(_numeric_leaves(rig))
    path, _ = rng.choice(leaves)
    text = rng.choice(["0x10", "0b101", "1_000", "1:00", "1,5", "\u0661\u0660", "9" * 500, ".nan", "1e999"])
    _set(rig, path, text)
    return f"{'.'.join(map(str, path))} = {text[:12]!r}"


MUTATIONS = (scale_by_decades, unit_swap, anisotropy, actuator_at_node, digital_controller, coarse_mesh,
             heavy_disk, bearing_mass, number_text)


def mutated_rig(rng, name=None):
    name = name or rng.choice(BASE_RIGS)
    rig = base_rig(name)
    done = [m.__name__ + ": " + m(rng, rig) for m in rng.sample(MUTATIONS, rng.choice([1, 1, 2]))]
    return name, rig, done


# -- what runs on a mutated rig ----------------------------------------------------------------
CHEAP = ("check", "modes", "sweep")     # the quick slice's commands (the others solve many eigen problems)


def rig_commands(rng, path: str, quick: bool = False) -> list[str]:
    if quick:
        return rng.choice([["check", path, "--json"],
                           ["modes", path, "--count", "4", "--json"],
                           ["sweep", path, "--from-rpm", "0", "--to-rpm", "9000", "--points", "10", "--json"]])
    return rng.choice([
        ["check", path, "--json"],
        ["modes", path, "--speed-rpm", rng.choice(["0", "3000"]), "--count", "4", "--json"],
        ["sweep", path, "--from-rpm", "0", "--to-rpm", "9000", "--points", "15", "--json"],
        ["stability", path, "--from-rpm", "0", "--to-rpm", "9000", "--points", "2", "--json"],
        ["runup", path, "--from-rpm", "0", "--to-rpm", "6000", "--duration-s", "0.1", "--json"],
        ["critical-map", path, "--points", "3", "--count", "3", "--json"],
        ["campbell", path, "--from-rpm", "0", "--to-rpm", "9000", "--points", "4", "--count", "4", "--json"],
        ["margins", path, "--from-rpm", "1000", "--to-rpm", "5000", "--points", "2", "--freq-points", "40",
         "--json"],
    ])


# -- random study files ------------------------------------------------------------------------
STUDY_KEYS = ["bearings[0].kxx", "bearings[1].kyy", "bearings[0].cxx", "disks[0].x", "controller.kp",
              "controller.kd", "controller.sample_rate_hz", "shaft[0].elements", "nowhere.x", "bearings[9].kxx"]


def random_study(rng) -> tuple[dict, dict]:
    """(base rig dict, study dict) of a small study, sometimes wrong on purpose."""
    rig = base_rig(rng.choice(("housing_example", "nasa_lewis_avc")))
    vary = []
    for key in rng.sample(STUDY_KEYS, rng.choice([1, 1, 2])):
        kind = rng.choice(["values", "range", "distribution", "values"])
        if kind == "values":
            vary.append({"key": key, "values": rng.choice([[1e6, 2e7], [0.5, 5.0], ["0x10", 3.0], [True], [-1.0, 1e300],
                                                          [[1.0, 2.0], 3.0],
                                                          [4, 40], [1e-300]])})
        elif kind == "range":
            vary.append({"key": key, "range": {"from": rng.choice([0.0, 1e6, -5.0]), "to": rng.choice([1e7, 10.0]),
                                               "points": rng.choice([2, 3, 1, "1:00"])}})
        else:
            vary.append({"key": key, "distribution": rng.choice(["normal", "uniform", "lognormal", "truncated_normal",
                                                                 "cauchy"]),
                         "mean": rng.choice([1e7, 5.0, -1.0]), "std": rng.choice([1e6, 0.5, 0.0, -1.0]),
                         "low": 0.0, "high": rng.choice([1e8, 10.0])})
    compute = [rng.choice([{"analysis": "modes", "speed_rpm": rng.choice([0, 3000]), "count": 2},
                           {"analysis": "sweep", "from_rpm": 0, "to_rpm": 9000, "points": rng.choice([5, 1])},
                           {"analysis": "stability", "from_rpm": 0, "to_rpm": 9000, "points": 2},
                           {"analysis": "margins", "speed_rpm": 3000, "freq_points": 30,
                            "to_hz": rng.choice([1e4, 1e300])},
                           {"analysis": "nonsense"}])]
    study = {"rig": "base.yaml", "vary": vary, "compute": compute, "seed": rng.randrange(100)}
    if any("distribution" in v for v in vary):
        study["samples"] = rng.choice([2, 3, 0, 10 ** 9])
    if rng.random() < 0.2:
        study["combine"] = "paired"
    if rng.random() < 0.2:
        study["best"] = {"minimize": "modes.1.frequency_hz"}
    return rig, study


# -- running and judging -----------------------------------------------------------------------
class Hang(Exception):
    pass


def _alarm(signum, frame):
    raise Hang()


def run_in_process(argv: list[str], timeout_s: int = 60) -> tuple[int | str, str, str]:
    """(exit code or "hang", stdout, stderr) of ``rotorsim ARGV`` in this process."""
    import warnings
    from rotorsim.cli import main
    out, err = io.StringIO(), io.StringIO()
    old = signal.signal(signal.SIGALRM, _alarm)
    signal.alarm(timeout_s)
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err), warnings.catch_warnings():
            try:
                code = main(argv)
            except SystemExit as stop:      # argparse
                code = stop.code if isinstance(stop.code, int) else 2
    except Hang:
        code = "hang"
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)
    return code, out.getvalue(), err.getvalue()


def _non_finite(obj) -> bool:
    if isinstance(obj, float):
        return not math.isfinite(obj)
    if isinstance(obj, dict):
        return any(_non_finite(v) for v in obj.values())
    if isinstance(obj, list):
        return any(_non_finite(v) for v in obj)
    return False


def judge(code, stdout: str, stderr: str, out_dir: Path | None = None) -> str | None:
    """None when the outcome is acceptable (module docstring), else what is wrong."""
    if code == "hang":
        return "hang"
    if "Traceback" in stderr or "internal error" in stderr:
        return "internal error: " + stderr.strip().splitlines()[-1][:300]
    if code == 2:
        lines = _ERROR_LINE.findall(stderr)
        if not lines:
            return "exit 2 without an error line: " + stderr[-300:]
        bad = [ln for ln in lines if not _NAMED.search(ln)]
        return ("a refusal that names no key: " + bad[0][:300]) if bad else None
    if code != 0:
        return f"exit {code}: " + stderr[-300:]
    text = stdout.strip()
    if text.startswith(("{", "[")):
        try:
            data = json.loads(text)
        except ValueError:
            return "stdout is not JSON: " + text[:200]
        if _non_finite(data):
            return "a non-finite number in the JSON with exit 0"
    if out_dir is not None:
        for csv_path in Path(out_dir).glob("*.csv"):
            cells = set(re.split(r"[,\n]", csv_path.read_text().lower()))
            if cells & {"nan", "inf", "-inf"}:
                return f"a non-finite cell in {csv_path.name} with exit 0"
    return None


def cases(seed: int, n: int, folder: Path, quick: bool = False) -> list[dict]:
    """``n`` deterministic cases (argv, what was done), their files written into ``folder``
    (``quick``: the cheap commands and studies of modes only)."""
    rng = random.Random(seed)
    out = []
    for i in range(n):
        where = folder / f"case{seed}_{i}"
        where.mkdir(parents=True, exist_ok=True)
        if rng.random() < 0.2:
            rig, study = random_study(rng)
            if quick:
                study["compute"] = [{"analysis": "modes", "speed_rpm": 0, "count": 2}]
            (where / "base.yaml").write_text(yaml.safe_dump(rig))
            (where / "study.yaml").write_text(yaml.safe_dump(study))
            out.append({"argv": ["study", str(where / "study.yaml"), "--out", str(where / "out"), "--budget-s", "30"],
                        "what": f"study {json.dumps(study, default=str)[:300]}", "out": str(where / "out")})
            continue
        name, rig, done = mutated_rig(rng, "housing_example" if quick and rng.random() < 0.5 else None)
        path = where / f"{name}.yaml"
        path.write_text(yaml.safe_dump(rig))
        argv = rig_commands(rng, str(path), quick)
        if argv[0] not in ("check", "modes"):
            argv += ["--budget-s", "30"]       # a slow case is refused (exit 2), never waited for
        out.append({"argv": argv, "what": f"{name}: " + "; ".join(done), "out": None})
    return out


def run_cases(case_list: list[dict], timeout_s: int = 60) -> list[dict]:
    """Each case run and judged: the findings (case, verdict), and a tally of outcomes."""
    findings, tally = [], {"ok": 0, "refused": 0}
    for case in case_list:
        code, stdout, stderr = run_in_process(case["argv"], timeout_s)
        verdict = judge(code, stdout, stderr, case["out"])
        if verdict is None:
            tally["ok" if code == 0 else "refused"] += 1
        else:
            findings.append({"case": case, "verdict": verdict})
    return [{"tally": tally}] + findings


if __name__ == "__main__":        # the slow slice's child: python tests/physics_mutator.py SEED N FOLDER
    seed, n, folder = int(sys.argv[1]), int(sys.argv[2]), Path(sys.argv[3])
    print(json.dumps(run_cases(cases(seed, n, folder))))
