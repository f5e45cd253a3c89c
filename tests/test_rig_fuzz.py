"""Mangled rigs never end in a traceback: either a refusal (InputError) or a result.

Deterministic: valid rigs with one to three values replaced (wrong types, empty
containers, 1e300, 1e-300, NaN, negative numbers) or keys removed, loaded and, when
accepted, run through modes, a short sweep and stability.  Before this test the
loader crashed on about 2 % of such files (unhashable names, overflowing disk
geometry, 1e300 element counts, plug-in errors other than InputError).
"""
import copy
import random
import warnings

import pytest
import yaml

import rotorsim
from rotorsim.errors import InputError
from rotorsim.rig import rig_from_dict

from avc_helpers import avc_rig_dict

VALUES = [None, -1.0, 0.0, 1e300, 1e-300, -1e300, float("nan"), "x", "", [], {}, [1, 2],
          {"a": 1}, True, [[1.0]], [[]], "1e6", -5, 3]


def _bases():
    out = [avc_rig_dict()]
    for name in ("friswell_5_9_1", "housing_example", "nasa_lewis_avc", "internal_damping"):
        with open(f"rigs/{name}.yaml") as fh:
            out.append(yaml.safe_load(fh))
    mimo = avc_rig_dict()
    mimo["controller"] = {"type": "state_space", "inputs": ["px", "py"], "outputs": ["ax", "ay"],
                          "A": [[-1e3, 0.0], [0.0, -2e3]], "B": [[1.0, 0.0], [0.0, 1.0]],
                          "C": [[1.0, 0.0], [0.0, 1.0]]}
    out.append(mimo)
    return out


def _paths(obj, prefix=()):
    yield prefix
    items = obj.items() if isinstance(obj, dict) else enumerate(obj) if isinstance(obj, list) else ()
    for k, v in items:
        yield from _paths(v, prefix + (k,))


def _mangle(rng, base):
    data = copy.deepcopy(base)
    for _ in range(rng.choice([1, 1, 2, 3])):
        path = rng.choice(list(_paths(data))[1:])
        parent = data
        for k in path[:-1]:
            parent = parent[k]
        if isinstance(parent, dict) and rng.random() < 0.15:
            del parent[path[-1]]
        else:
            parent[path[-1]] = copy.deepcopy(rng.choice(VALUES))
    return data


@pytest.mark.slow   # hundreds of mangled rigs per seed; the cases it found run below in any case
@pytest.mark.parametrize("seed", range(4))
def test_mangled_rigs_are_refused_or_run(seed):
    rng = random.Random(seed)
    bases = _bases()
    accepted = 0
    # 250 rigs: the shipped bases carry report keys now (operating, clearances, stages), more
    # places a mangle is refused at, so more draws keep enough accepted rigs to run analyses on
    for _ in range(250):
        data = _mangle(rng, rng.choice(bases))
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("error")      # no stray numpy warnings while loading
                rig = rig_from_dict(data, source="fuzz.yaml")
        except InputError as err:
            assert err.problems and all(p.source == "fuzz.yaml" for p in err.problems)
            continue
        accepted += 1
        if accepted % 2:          # analyses are slower: run half of the accepted rigs
            continue
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            try:
                rotorsim.modes(rig, 1000.0, count=4)
                if rig.imbalance:
                    rotorsim.sweep(rig, [500.0, 3000.0])
                rotorsim.stability(rig, [0.0, 3000.0])
            except InputError:
                pass
    assert accepted >= 5          # the mangling leaves rigs valid too: the analyses ran


def _refused_at(data):
    with pytest.raises(InputError) as err:
        rig_from_dict(data, source="case.yaml")
    return {p.key_path: p.expected for p in err.value.problems}


def test_the_cases_the_fuzzing_found():
    data = avc_rig_dict()
    data["disks"][0].update(od=1e300)                                 # geometry overflows
    assert "a geometry whose mass and inertias are finite numbers" in _refused_at(data)["disks[0]"]
    data = avc_rig_dict()
    data["disks"][0]["name"] = [1, 2]                                 # unhashable name
    assert "disks[0].name" in _refused_at(data)
    data = avc_rig_dict()
    data["materials"]["s"] = {"E": 2.1e11, "G": 1e300, "rho": 7800.0}  # nu = -1 in floats
    assert "Poisson" in _refused_at(data)["materials.s.G"]
    data = avc_rig_dict()
    data["shaft"][0]["length"] = 1e300
    data["disks"][0]["x"] = data["imbalance"][0]["x"] = 0.4
    assert "finite, non-zero stiffness and mass" in _refused_at(data)["shaft[0]"]
    data = avc_rig_dict()
    data["shaft"][0]["elements"] = 1e6
    assert "<= 100000" in _refused_at(data)["shaft[0].elements"]
    data = avc_rig_dict()
    data["actuators"][0]["params"]["motion"]["den"] = [1e300, 2e-4]   # realization overflows
    assert "finite" in _refused_at(data)["actuators[0].params"]
    data = avc_rig_dict()
    data["controller"]["loops"][0]["gain"] = 1e305    # x the sensor's 7874 V/m: overflows
    with pytest.raises(InputError) as err:                          # found when building the plant
        rotorsim.sweep(rig_from_dict(data, source="case.yaml"), [1000.0])
    assert err.value.problems[0].key_path == "controller.loops[0].gain"


def test_a_stiffness_to_mass_ratio_that_overflows_is_the_rigs_problem(tmp_path, capsys):
    from rotorsim.cli import main

    data = avc_rig_dict()
    for key in ("actuators", "sensors", "controller"):
        del data[key]
    data["bearings"][0]["housing"] = {"mass": 1e-300, "kxx": 1e12, "kyy": 1e12}
    path = tmp_path / "tiny_housing.yaml"
    path.write_text(yaml.safe_dump(data))
    assert main(["modes", str(path), "--speed-rpm", "0"]) == 2
    err = capsys.readouterr().err
    assert f"{path}: (model)" in err and "K / M overflow" in err      # named by file, no traceback


# -- hostile text (issue 13, item 6): what a mutator of the file's text, not its values, finds --
HOSTILE_VALUES = [5e-324, -5e-324, 1e-310, 1e308, -1e308, 10 ** 400, "١٠٠٠٠٠٠", "１０", "1_000",
                  "0x10", " nan", "\x1b[31m", "a\x00b", "\ud800", "$x$"]


@pytest.mark.parametrize("seed", range(2))
def test_hostile_values_are_refused_or_run(seed):
    rng = random.Random(100 + seed)
    bases = _bases()
    for _ in range(120):
        data = copy.deepcopy(rng.choice(bases))
        chosen = []
        for _ in range(rng.choice([1, 2])):
            path = rng.choice(list(_paths(data))[1:])
            parent = data
            for k in path[:-1]:
                parent = parent[k]
            chosen.append(rng.choice(HOSTILE_VALUES))
            parent[path[-1]] = chosen[-1]
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("error")
                rig = rig_from_dict(data, source="fuzz.yaml")
        except InputError as err:
            assert all(len(p.message()) < 1200 for p in err.problems)
            continue
        if any(isinstance(v, (int, float)) and abs(v) > 1e300 for v in chosen):
            # a 1e308 disk inertia loads (it is a finite number) and is a model floats
            # cannot carry: judged by conditioning, issue 13 item 3, not the loader's
            continue
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            try:
                rotorsim.modes(rig, 1000.0, count=4)
            except InputError:
                pass


def _text_mutations(rng, text):
    """Ways of breaking a rig file's text that value mutations cannot reach."""
    lines = text.splitlines(keepends=True)
    k = rng.randrange(len(lines))
    choice = rng.randrange(6)
    if choice == 0:       # a control character anywhere, comments included
        ch = rng.choice(["\x00", "\x1b", "\x07", "\x7f", "\x85"[:0] or "\x0c"])
        pos = rng.randrange(len(lines[k]) + 1)
        lines[k] = lines[k][:pos] + ch + lines[k][pos:]
    elif choice == 1:     # nesting far beyond any rig
        depth = rng.choice([70, 300, 900, 3000])
        lines.append("extra: " + "[" * depth + "]" * depth + "\n")
    elif choice == 2:     # a billion laughs
        lines = ["l0: &l0 [lol, lol, lol, lol, lol, lol, lol, lol, lol]\n"]
        lines += [f"l{i}: &l{i} [" + ", ".join([f"*l{i - 1}"] * 9) + "]\n" for i in range(1, 9)]
        lines.append("name: *l8\n")
    elif choice == 3:     # a recursive alias
        lines.append("loop: &loop [*loop]\n")
    elif choice == 4:     # Unicode digits or a subnormal where a number goes
        lines = [ln.replace("1.0e6", rng.choice(["１.0e6", "١٠٠٠٠٠٠", "5e-324", "1_000_000"]))
                 for ln in lines]
    else:                 # a lone surrogate or an ANSI escape in the name, as a YAML escape
        lines.insert(0, rng.choice(['name: "x\\ud800"\n', 'name: "x\\e[2J"\n']))
    return "".join(lines)


def test_hostile_text_is_refused_with_a_place_and_bounded_work(tmp_path, monkeypatch):
    """Bounded work, measured by what it allocates, not by a clock: the billion laughs, a
    recursive alias and deep nesting are loaded under tracemalloc, whose peak would show an
    expansion that slipped past the loader's MAX_EXPANDED_NODES or MAX_DEPTH (the first of
    each kind only: tracing every load makes the test five times slower). The expansion
    limit is lowered to 10,000 values here (the rigs have a few hundred) so that reaching
    it costs little; test_loader_limits_name_line_and_column checks the real one."""
    import tracemalloc

    from rotorsim.rig import load_rig, loader

    monkeypatch.setattr(loader, "MAX_EXPANDED_NODES", 10_000)

    rng = random.Random(7)
    bases = [open(f"rigs/{n}.yaml").read() for n in ("friswell_5_9_1", "nasa_lewis_avc")]
    traced = set()
    for i in range(60):
        path = tmp_path / f"t{i}.yaml"
        text = _text_mutations(rng, rng.choice(bases))
        path.write_text(text, encoding="utf-8", errors="surrogatepass")
        kind = next((m for m in ("*l8", "*loop", "[" * 70) if m in text), None)
        trace = kind is not None and kind not in traced     # one of each kind
        traced.add(kind)
        if trace:
            tracemalloc.start()
        try:
            load_rig(path)
        except InputError as err:
            assert all(p.source == str(path) for p in err.problems)
            assert sum(len(p.message()) for p in err.problems) < 20000
        finally:
            if trace:
                peak = tracemalloc.get_traced_memory()[1]
                tracemalloc.stop()
        if trace:
            assert peak < 5e6, (i, peak)
    assert {"*l8", "*loop", "[" * 70} <= traced


def test_loader_limits_name_line_and_column(tmp_path):
    from rotorsim.rig import load_rig
    from rotorsim.rig.loader import MAX_DEPTH, MAX_EXPANDED_NODES

    def problems(text):
        p = tmp_path / "r.yaml"
        p.write_text(text)
        with pytest.raises(InputError) as err:
            load_rig(p)
        return err.value.problems

    (nul,) = problems("name: x  # a comment with a NUL \x00\n")
    assert (nul.key_path, nul.value) == ("line 1, column 33", "U+0000")
    deep = problems("a: " + "[" * (MAX_DEPTH + 1) + "]" * (MAX_DEPTH + 1) + "\n")
    assert f"deeper than {MAX_DEPTH}" in deep[0].expected and deep[0].key_path.startswith("line 1")
    bomb = ["l0: &l0 [a, a, a, a, a, a, a, a, a]"]
    bomb += [f"l{i}: &l{i} [" + ", ".join([f"*l{i - 1}"] * 9) + "]" for i in range(1, 7)]
    # values once expanded, counted by hand: a list is 1 + its items, l0 = 1 + 9 and
    # l(i) = 1 + 9 l(i-1); the document adds its mapping and one key per line
    sizes = [10]
    for _ in range(6):
        sizes.append(1 + 9 * sizes[-1])
    total = 1 + 7 + sum(sizes)                          # 6,053,451
    (big,) = problems("\n".join(bomb) + "\n")
    assert MAX_EXPANDED_NODES == 10 ** 6 and f"{total:.3g}" in big.value
    assert 1 + 6 + sum(sizes[:6]) < MAX_EXPANDED_NODES   # l0..l5: 672,610 values
    under = problems("\n".join(bomb[:6]) + "\n")      # read, then refused as a rig
    assert all("aliases" not in str(p.value) for p in under)


@pytest.mark.parametrize("text,ok", [("1e6", 1e6), (" -2.5 ", -2.5), ("١٠٠٠", None), ("１０", None),
                                     ("1_000", None), ("nan", None), ("5e-324", None),
                                     ("2.2250738585072014e-308", 2.2250738585072014e-308)])
def test_one_number_grammar_for_rig_params_and_identify(text, ok):
    from actuators.params import ParamChecker
    from rotorsim.identify import parse_measurement
    from rotorsim.rig.validate import parse_number

    assert parse_number(text) == ok
    ck = ParamChecker({"k": text}, "p")
    assert ck.number("k") == ok
    csv = f"freq_hz,real,imag\n10,{text},1\n20,1,1\n"
    if ok is None:
        with pytest.raises(InputError):
            parse_measurement(csv)
    else:
        assert parse_measurement(csv).response[0].real == ok


def test_denormals_and_filters_are_blamed_on_their_own_keys():
    for where, key, value in (("controller", "derivative_filter_hz", 5e-324),
                              ("controller", "derivative_filter_hz", 1e300),
                              ("sensors", "bandwidth_hz", 1e300)):
        data = avc_rig_dict()
        target = data["controller"] if where == "controller" else data["sensors"][0]
        target[key] = value
        refused = _refused_at(data)
        path = f"controller.{key}" if where == "controller" else f"sensors[0].{key}"
        assert list(refused) == [path], refused
    data = avc_rig_dict()
    data["controller"] = {"type": "state_space", "A": [[-5e-324]], "B": [[1.0]], "C": [[1.0]],
                          "loops": data["controller"]["loops"]}
    assert "subnormal" in _refused_at(data)["controller.A[0][0]"]


@pytest.mark.slow   # parsing 20,000 numbers of YAML twice: 6 s on the shared machine
def test_a_large_speed_table_checks_fast(tmp_path, capsys, monkeypatch):
    """``check`` of a 10,000-point table looks the table up a handful of times, not per
    breakpoint (it took 19 s when each breakpoint re-converted the table, and 12 s more
    when the passivity check evaluated every coefficient at every breakpoint one by one);
    counted, not timed: the machine is shared."""
    from rotorsim.cli import main
    from rotorsim.rig import types

    data = yaml.safe_load(open("rigs/friswell_5_9_1.yaml"))
    n = 10000
    data["bearings"][0]["kxx"] = {"speed_rpm": [float(i) for i in range(n)],
                                  "value": [1e6 + i for i in range(n)]}
    path = tmp_path / "table.yaml"
    path.write_text(yaml.safe_dump(data))
    calls, look_up = [], types.Coefficient.at
    monkeypatch.setattr(types.Coefficient, "at", lambda self, s: calls.append(1) or look_up(self, s))
    assert main(["check", str(path)]) == 0
    assert len(calls) < 200
    monkeypatch.undo()
    rig = rotorsim.load_rig(path)
    k = rig.bearings[0].coefficient("kxx")
    assert k.at(2500.5) == pytest.approx(1e6 + 2500.5, rel=1e-15)   # linear between points


def test_a_section_shorter_than_the_mesh_tolerance_is_refused():
    data = yaml.safe_load(open("rigs/friswell_5_9_1.yaml"))
    data["shaft"].append({"length": 1e-9, "od": 0.05, "material": "steel"})
    refused = _refused_at(data)
    assert "merged away by the mesh" in refused["shaft[1].length"]
    data["shaft"][1]["length"] = 1e-3            # 1 mm on 1.5 m: kept, and every analysis runs
    rig = rig_from_dict(data)
    assert rotorsim.build(rig).layout.mesh.node_x[-1] == pytest.approx(1.501, rel=1e-12)


def test_a_file_beyond_the_size_limit_is_refused_unread(tmp_path):
    from rotorsim.rig import load_rig
    from rotorsim.rig.loader import MAX_FILE_BYTES

    path = tmp_path / "big.yaml"
    text = open("rigs/friswell_5_9_1.yaml").read()
    path.write_text(text + "# " + "x" * (MAX_FILE_BYTES - len(text)) + "\n")
    with pytest.raises(InputError) as err:
        load_rig(path)
    (p,) = err.value.problems
    assert p.key_path == "(file)" and p.value == f"{path.stat().st_size} bytes"
    assert "8 MiB" in p.expected
