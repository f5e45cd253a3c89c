"""Validation of the mechanical part of a rig: materials, shaft, disks, bearings,
supports and imbalance.

Each ``check_*`` function takes the :class:`~rotorsim.rig.validate.Checker` and
the raw top-level mapping, records every problem it finds and returns the
validated objects it could build (invalid entries are left out, so later checks
can go on without tripping over them).
"""
from __future__ import annotations

import math

from ..errors import MISSING
from .types import (BEARING_COEFFICIENTS, Bearing, Coefficient, Disk, Housing, Imbalance,
                    Material, Section, Support)
from ..budget import MAX_SPEED_RPM
from .validate import Checker, as_list, item, join, parse_number
from .validate_bearing_models import bearing_type, check_plain_journal, check_plugin

MATERIAL_KEYS = ("E", "G", "nu", "rho")
MAX_ELEMENTS = 100_000        # per section: 10 times the largest benchmarked rotor
# an element shorter than this fraction of the shaft is refused: the mesh merges nodes
# closer than 1e-9 of the shaft length (rotorsim/model/mesh.py), so a 1e-9 m section
# passed `check` and then every analysis failed with "no node at x = 1e-09"
MIN_ELEMENT_FRACTION = 1e-6
# |bearing or housing coefficient| in N/m or N s/m: 1e20 is beyond any bearing (use
# `supports` for a rigid one); 1e308 passed as finite and overflowed M^-1 K
MAX_COEFFICIENT = 1e20
SECTION_KEYS = ("length", "od", "id", "material", "elements", "shear_coefficient", "damping")
DAMPING_KEYS = ("alpha", "beta", "internal")
DISK_MASS_KEYS = ("mass", "Ip", "Id")
DISK_GEOMETRY_KEYS = ("od", "id", "width", "material")
DISK_KEYS = ("name", "x") + DISK_MASS_KEYS + DISK_GEOMETRY_KEYS
BEARING_KEYS = ("name", "x") + BEARING_COEFFICIENTS + ("housing",)
HOUSING_KEYS = ("mass",) + BEARING_COEFFICIENTS
TABLE_KEYS = ("speed_rpm", "value")
SUPPORT_KEYS = ("x", "fix")
SUPPORT_DOFS = ("x", "y", "rx", "ry")
IMBALANCE_KEYS = ("x", "amount", "phase_deg")


def check_materials(ck: Checker, data: dict):
    """Materials by name, and the set of names declared (valid or not).

    The declared names let sections that use a broken material stay quiet:
    the material's own problem already says what is wrong.  The set is
    ``None`` when the ``materials`` block itself is missing or not a mapping,
    so that every material reference is not reported a second time.
    """
    raw = data.get("materials", MISSING)
    what = "a mapping of material name -> {E, rho, and G or nu}"
    out: dict[str, Material] = {}
    if raw is MISSING or raw is None:
        ck.add("materials", MISSING, what)
        return out, None
    table = ck.mapping(raw, "materials", what)
    if table is None:
        return out, None
    if not table:
        ck.add("materials", raw, "at least one material")
    declared = set()
    for name, props in table.items():
        path = join("materials", name)
        if not isinstance(name, str) or not name.strip():
            ck.add(path, name, "a material name (a non-empty string)")
            continue
        declared.add(name)
        props = ck.mapping(props, path, "a mapping with E, rho, and G or nu")
        if props is None:
            continue
        ck.keys(props, path, MATERIAL_KEYS)
        E = ck.number(props, "E", path, gt=0.0)
        rho = ck.number(props, "rho", path, gt=0.0)
        G = None
        if "G" in props and "nu" in props:
            ck.add(path, {"G": props["G"], "nu": props["nu"]},
                   "G (shear modulus) or nu (Poisson's ratio), not both")
        elif "G" in props:
            G = ck.number(props, "G", path, gt=0.0)
            # the Poisson's ratio it implies feeds Cowper's shear coefficient
            if G is not None and E is not None and not -1.0 < E / (2.0 * G) - 1.0 < 0.5:
                ck.add(join(path, "G"), props["G"], f"a shear modulus > E/3 ({E / 3.0:g}) whose "
                       "Poisson's ratio E/(2G) - 1 is above -1 in double precision")
                G = None
        elif "nu" in props:
            nu = ck.number(props, "nu", path, gt=-1.0, lt=0.5)
            if nu is not None and E is not None:
                G = E / (2.0 * (1.0 + nu))
        else:
            ck.add(join(path, "G"), MISSING,
                   "G (shear modulus) > 0 or nu (Poisson's ratio), exactly one of them")
        if E is not None and rho is not None and G is not None:
            out[name] = Material(name=name, E=E, G=G, rho=rho)
    return out, declared


def _material_ref(ck: Checker, data: dict, path: str, materials, declared):
    name = data.get("material", MISSING)
    where = join(path, "material")
    if declared is None:
        return None
    known = ", ".join(sorted(declared)) or "none declared"
    if name is MISSING:
        ck.add(where, MISSING, f"the name of a material in `materials` ({known})")
        return None
    if not isinstance(name, str) or name not in declared:
        ck.add(where, name, f"the name of a material in `materials` ({known})")
        return None
    return materials.get(name)  # None when declared but itself invalid


def _diameters(ck: Checker, data: dict, path: str):
    od = ck.number(data, "od", path, gt=0.0)
    inner = ck.number(data, "id", path, default=0.0, ge=0.0)
    if od is not None and inner is not None and not inner < od:
        ck.add(join(path, "id"), data.get("id"), f"an inner diameter >= 0 and < od ({od:g})")
        inner = None
    return od, inner


def check_shaft(ck: Checker, data: dict, materials, declared):
    """Sections in order, and the shaft length (``None`` if any length is bad)."""
    sections = ck.sequence(data, "shaft", "", "a list of at least one shaft section",
                           required=True)
    if sections is None:
        return (), None
    out, where = [], []
    length = 0.0
    for i, raw in enumerate(sections):
        path = item("shaft", i)
        sec = ck.mapping(raw, path, "a shaft section {length, od, id, material, elements}")
        if sec is None:
            length = None
            continue
        ck.keys(sec, path, SECTION_KEYS)
        ln = ck.number(sec, "length", path, gt=0.0)
        od, inner = _diameters(ck, sec, path)
        mat = _material_ref(ck, sec, path, materials, declared)
        n = ck.integer(sec, "elements", path, default=1, ge=1, le=MAX_ELEMENTS)
        kappa = ck.number(sec, "shear_coefficient", path, default=None, gt=0.0)
        alpha, beta, internal = _section_damping(ck, sec, path)
        length = None if (ln is None or length is None) else length + ln
        if None not in (ln, od, inner, mat, n) and not _finite_section(ln / n, od, inner, mat):
            ck.add(path, {k: sec.get(k) for k in ("length", "od", "id", "elements") if k in sec},
                   "a section whose elements have finite, non-zero stiffness and mass and a "
                   "finite ratio of the two (E I / l^3, rho A l, l = length / elements, in "
                   "double precision)")
            od = None
        if None not in (ln, od, inner, mat, n, alpha, beta, internal):
            out.append(Section(length=ln, od=od, id=inner, material=mat, elements=n,
                               shear_coefficient=kappa, damping_alpha=alpha, damping_beta=beta,
                               damping_internal=internal))
            where.append(i)
    if length is not None:
        for i, sec in zip(where, out):
            if sec.length / sec.elements < MIN_ELEMENT_FRACTION * length:
                ck.add(join(item("shaft", i), "length"), sections[i].get("length"),
                       f"elements of at least {MIN_ELEMENT_FRACTION:g} of the shaft length "
                       f"({MIN_ELEMENT_FRACTION * length:.3g} m; this section's are "
                       f"{sec.length / sec.elements:.3g} m, merged away by the mesh)")
    return tuple(out), length


def _finite_section(le: float, od: float, inner: float, mat: Material) -> bool:
    """An element's stiffness and mass representable: 1e300 passes as a finite number."""
    try:
        area = math.pi * (od ** 2 - inner ** 2) / 4.0
        EI = mat.E * math.pi * (od ** 4 - inner ** 4) / 64.0
        k, m = EI / le ** 3, mat.rho * area * le
        # and k / m: its square root is the element's frequency scale, which the
        # first-order system (M^-1 K) carries
        values = (EI, area, k, m, mat.G * area / le, k / m, m / k)
    except (OverflowError, ZeroDivisionError):
        return False
    return all(math.isfinite(v) and v > 0.0 for v in values)


def _section_damping(ck: Checker, sec: dict, path: str):
    """``damping: {alpha, beta, internal}`` (each >= 0, default 0).

    Stationary ``C_e = alpha M_e + beta K_e``; ``internal`` is the material's
    viscous damping in the rotating frame, ``internal K_e``.
    """
    if "damping" not in sec:
        return 0.0, 0.0, 0.0
    where = join(path, "damping")
    block = ck.mapping(sec["damping"], where, "a mapping {alpha: 1/s, beta: s, internal: s}"
                       " (C = alpha M + beta K of the shaft, internal: rotating-frame beta)")
    if block is None:
        return None, None, None
    ck.keys(block, where, DAMPING_KEYS)
    return tuple(ck.number(block, key, where, default=0.0, ge=0.0) for key in DAMPING_KEYS)


def disk_from_geometry(material: Material, od: float, inner: float, width: float):
    """Mass, polar and diametral inertia of a uniform annular disk.

    The diametral inertia is about a diameter through the disk's centre:
    ``Id = Ip/2 + m w^2 / 12`` (thin-ring term plus the width's contribution).
    """
    mass = material.rho * math.pi * width * (od ** 2 - inner ** 2) / 4.0
    Ip = mass * (od ** 2 + inner ** 2) / 8.0
    Id = Ip / 2.0 + mass * width ** 2 / 12.0
    return mass, Ip, Id


def default_names(entries, prefix: str) -> list[str]:
    """A name for each entry: ``d1``, ``d2``, ... by position, skipping names given.

    An unnamed entry never clashes with a name the user wrote elsewhere in the
    list, so the only duplicate-name problems are the user's own.
    """
    given = {e.get("name") for e in entries if isinstance(e, dict) and isinstance(e.get("name"), str)}
    out, k = [], 0
    for i, _ in enumerate(entries):
        k = max(k, i + 1)
        while f"{prefix}{k}" in given:
            k += 1
        out.append(f"{prefix}{k}")
        k += 1
    return out


def check_disks(ck: Checker, data: dict, length, materials, declared):
    entries = ck.sequence(data, "disks", "", "a list of disks")
    out, seen = [], set()
    defaults = default_names(entries or [], "d")
    for i, raw in enumerate(entries or ()):
        path = item("disks", i)
        disk = ck.mapping(raw, path, "a disk {name, x, and mass, Ip, Id or od, id, width, "
                                     "material}")
        if disk is None:
            continue
        ck.keys(disk, path, DISK_KEYS)
        name = ck.text(disk, "name", path, default=defaults[i])
        ck.unique(name, seen, join(path, "name"), "disk")
        x = ck.position(disk, "x", path, length)
        by_mass = [k for k in DISK_MASS_KEYS if k in disk]
        by_geometry = [k for k in DISK_GEOMETRY_KEYS if k in disk]
        props = None
        if by_mass and by_geometry:
            ck.add(path, {k: disk[k] for k in by_mass + by_geometry},
                   "either mass properties (mass, Ip, Id) or geometry (od, id, width, "
                   "material), not both")
        elif by_geometry:
            od, inner = _diameters(ck, disk, path)
            width = ck.number(disk, "width", path, gt=0.0)
            mat = _material_ref(ck, disk, path, materials, declared)
            if None not in (od, inner, width, mat):
                try:
                    props = disk_from_geometry(mat, od, inner, width)
                except OverflowError:
                    props = (math.inf,)
                if not all(math.isfinite(v) for v in props):
                    ck.add(path, {k: disk[k] for k in by_geometry},
                           "a geometry whose mass and inertias are finite numbers")
                    props = None
        elif by_mass:
            props = (ck.number(disk, "mass", path, gt=0.0),
                     ck.number(disk, "Ip", path, ge=0.0),
                     ck.number(disk, "Id", path, ge=0.0))
            if None in props:
                props = None
        else:
            ck.add(path, disk, "mass properties (mass, Ip, Id) or geometry (od, id, width, "
                               "material)")
        if name is not None and x is not None and props is not None:
            out.append(Disk(name=name, x=x, mass=props[0], Ip=props[1], Id=props[2]))
    return tuple(out)


def check_coefficient(ck: Checker, value, path: str):
    """A bearing or housing coefficient: a number or a speed table."""
    if not isinstance(value, dict):
        number = parse_number(value)
        if number is not None and abs(number) > MAX_COEFFICIENT:
            ck.add(path, value, f"a coefficient of magnitude <= {MAX_COEFFICIENT:g} (N/m or N s/m; "
                   "a rigid support is a `supports` entry)")
            return None
        if number is None:
            ck.add(path, value, "a finite number" + (", not a boolean" if isinstance(value, bool)
                                                    else "")
                   + ", or a speed table {speed_rpm: [...], value: [...]}")
            return None
        return Coefficient(number)
    ck.keys(value, path, TABLE_KEYS)
    raw, nums = {}, {}
    for key in TABLE_KEYS:
        where = join(path, key)
        seq = as_list(value.get(key, MISSING))
        if not seq:
            ck.add(where, value.get(key, MISSING), "a list of at least one number")
            continue
        raw[key] = seq
        parsed = [ck.value_number(v, item(where, j), ge=0.0 if key == "speed_rpm" else -MAX_COEFFICIENT,
                                  le=MAX_SPEED_RPM if key == "speed_rpm" else MAX_COEFFICIENT)
                  for j, v in enumerate(seq)]
        nums[key] = None if None in parsed else parsed
    speeds, values = nums.get("speed_rpm"), nums.get("value")
    ok = speeds is not None and values is not None
    if len(raw) == 2 and len(raw["speed_rpm"]) != len(raw["value"]):
        ck.add(join(path, "value"), raw["value"],
               f"as many values as speeds ({len(raw['speed_rpm'])} in speed_rpm, found "
               f"{len(raw['value'])})")
        ok = False
    if speeds is not None:
        for j in range(1, len(speeds)):
            if not speeds[j] > speeds[j - 1]:
                ck.add(item(join(path, "speed_rpm"), j), raw["speed_rpm"][j],
                       f"speeds strictly increasing (a number > {speeds[j - 1]:g})")
                ok = False
                break
    if not ok:
        return None
    return Coefficient(value=tuple(values), speed_rpm=tuple(speeds))


def _coefficients(ck: Checker, entry: dict, path: str):
    out, ok = {}, True
    for key in BEARING_COEFFICIENTS:
        if key in entry:
            coef = check_coefficient(ck, entry[key], join(path, key))
            if coef is None:
                ok = False
            else:
                out[key] = coef
    return out, ok


def check_bearings(ck: Checker, data: dict, length):
    """Bearings, and the names of all bearings given (with whether each has a housing)."""
    entries = ck.sequence(data, "bearings", "", "a list of bearings")
    out, seen, housed = [], set(), {}
    defaults = default_names(entries or [], "b")
    for i, raw in enumerate(entries or ()):
        path = item("bearings", i)
        entry = ck.mapping(raw, path, "a bearing {name, x, kxx, kxy, ..., cyy, housing}")
        if entry is None:
            continue
        kind = bearing_type(ck, entry, path)
        params = {}
        if kind == "coefficients":
            ck.keys(entry, path, BEARING_KEYS + ("type",))
        name = ck.text(entry, "name", path, default=defaults[i])
        ck.unique(name, seen, join(path, "name"), "bearing")
        x = ck.position(entry, "x", path, length)
        if kind == "coefficients":
            coefs, ok = _coefficients(ck, entry, path)
        else:   # a bearing model: its own keys (validate_bearing_models)
            coefs = {}
            params = (None if kind is None else check_plain_journal(ck, entry, path) if kind == "plain_journal"
                      else check_plugin(ck, entry, path, kind))
            ok = params is not None
        housing = None
        if entry.get("housing") is not None:
            hpath = join(path, "housing")
            hraw = ck.mapping(entry["housing"], hpath,
                              "a housing {mass, kxx, kxy, ..., cyy}")
            if hraw is None:
                ok = False
            else:
                ck.keys(hraw, hpath, HOUSING_KEYS)
                mass = ck.number(hraw, "mass", hpath, gt=0.0)
                hcoefs, hok = _coefficients(ck, hraw, hpath)
                if mass is None or not hok:
                    ok = False
                else:
                    housing = Housing(mass=mass, coefficients=hcoefs)
        elif "housing" in entry:
            ck.add(join(path, "housing"), None, "a housing {mass, kxx, kxy, ..., cyy}")
            ok = False
        if name is not None:
            housed[name] = "housing" in entry
        if ok and name is not None and x is not None:
            out.append(Bearing(name=name, x=x, coefficients=coefs, housing=housing, type=kind, params=params))
    return tuple(out), housed


def check_supports(ck: Checker, data: dict, length):
    entries = ck.sequence(data, "supports", "", "a list of supports {x, fix}")
    out = []
    for i, raw in enumerate(entries or ()):
        path = item("supports", i)
        entry = ck.mapping(raw, path, "a support {x, fix: [some of x, y, rx, ry]}")
        if entry is None:
            continue
        ck.keys(entry, path, SUPPORT_KEYS)
        x = ck.position(entry, "x", path, length)
        fix = entry.get("fix", MISSING)
        fix = as_list(fix) if as_list(fix) is not None else fix
        expected = "a non-empty list of distinct items from x, y, rx, ry"
        good = (isinstance(fix, list) and len(fix) > 0
                and all(isinstance(d, str) and d in SUPPORT_DOFS for d in fix)
                and len(set(fix)) == len(fix))
        if not good:
            ck.add(join(path, "fix"), fix, expected)
        elif x is not None:
            out.append(Support(x=x, fix=tuple(fix)))
    return tuple(out)


def check_imbalance(ck: Checker, data: dict, length):
    entries = ck.sequence(data, "imbalance", "", "a list of imbalances {x, amount, phase_deg}")
    out = []
    for i, raw in enumerate(entries or ()):
        path = item("imbalance", i)
        entry = ck.mapping(raw, path, "an imbalance {x, amount, phase_deg}")
        if entry is None:
            continue
        ck.keys(entry, path, IMBALANCE_KEYS)
        x = ck.position(entry, "x", path, length)
        amount = ck.number(entry, "amount", path, ge=0.0)
        phase = ck.number(entry, "phase_deg", path, default=0.0)
        if None not in (x, amount, phase):
            out.append(Imbalance(x=x, amount=amount, phase_deg=phase))
    return tuple(out)
