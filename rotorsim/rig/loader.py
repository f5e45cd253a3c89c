"""Reading rig files: YAML text -> checked :class:`~rotorsim.rig.types.Rig`.

Everything that can be wrong with a rig file (it is missing, it is not YAML,
a key is misspelt, a number is negative, a sensor names a bearing that does not
exist) becomes a :class:`~rotorsim.errors.Problem`; all of them are collected
and raised together as one :class:`~rotorsim.errors.InputError`, so a user
fixes a file in one round instead of one error per run.
"""
from __future__ import annotations

import os
import re
import warnings
from pathlib import Path

import yaml

from ..budget import analysis_block_problems
from ..errors import MISSING, UNSHOWABLE, InputError, Problem
from .overrides import apply_overrides, check_overrides, overridden_source
from .plausible import accepted_warning, implausible_problems, unsupported_problem
from .types import BEAM_THEORIES, Rig
from .validate import Checker, item, join
from .validate_blocks import check_actuators, check_analysis, check_sensors
from .validate_controller import check_controller
from .validate_rotor import (check_bearings, check_disks, check_imbalance, check_materials,
                             check_shaft, check_supports)

TOP_LEVEL_KEYS = ("name", "description", "beam", "materials", "shaft", "disks", "bearings",
                  "supports", "imbalance", "sensors", "actuators", "controller", "analysis")

_BOOL_TAG = "tag:yaml.org,2002:bool"

# Limits of what a rig file may ask of the reader (rig files are written by hand: the
# largest in rigs/ is 6 KB, 6 levels deep, with no aliases).
MAX_FILE_BYTES = 8 * 2 ** 20      # 8 MiB: a 10,000-point speed table is about 300 KB
MAX_DEPTH = 64                    # nested mappings/lists; Python recursion ends near 300
MAX_EXPANDED_NODES = 1_000_000    # values after alias expansion (a billion laughs: 9**9)
# YAML's printable set (1.2 spec, 5.1) less what PyYAML refuses anyway; found here,
# with its line and column, because PyYAML's own error is raised before parsing starts
_NOT_PRINTABLE = re.compile("[^\x09\x0A\x0D\x20-\x7E\x85\xA0-\uD7FF\uE000-\uFFFD"
                            "\U00010000-\U0010FFFF]")


class _RigYamlLoader(yaml.SafeLoader):
    """Safe YAML loader that reads numbers by the one number grammar (number_grammar.py).

    * Only ``true``/``false`` are booleans.  YAML 1.1 also reads ``on``, ``off``,
      ``yes`` and ``no`` as booleans, which would turn the rig key ``on:`` into
      ``True``.
    * A plain scalar is a number only when it is ASCII decimal (``12``, ``-0.5``,
      ``1e6``, ``010`` is ten); YAML 1.1's other forms, ``0x10``, ``0b10000``, ``0o17``,
      ``1_000_000`` and the sexagesimal ``1:00`` (sixty), stay strings, which the number
      grammar then refuses with the key's name; ``.inf``/``.nan`` stay floats, refused as
      not finite.  Dates (``2001-12-14``) stay strings too.
    * Every mapping key is the string written (``true:``, ``1:``, ``null:`` included),
      so a key is never a boolean or a number: rig, study and tune keys are names.

    Keys given twice in one mapping are found by :func:`_duplicate_keys` on the
    node tree, before construction (which silently keeps the last one).  Nesting
    deeper than ``MAX_DEPTH`` is refused while composing (the composer recurses).
    """

    _depth = 0

    def compose_node(self, parent, index):
        self._depth += 1
        try:
            if self._depth > MAX_DEPTH:
                mark = self.peek_event().start_mark
                raise yaml.MarkedYAMLError(
                    problem=f"nesting deeper than {MAX_DEPTH} levels of mappings and lists",
                    problem_mark=mark)
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1

    def construct_decimal_int(self, node):
        # SafeLoader's int constructor reads a leading 0 as octal (010 -> 8); beyond 400
        # digits (past any double) Python refuses int() at 4300, so the float, inf, it is
        text = self.construct_scalar(node)
        return int(text, 10) if len(text) <= 400 else float(text)


_INT_TAG, _FLOAT_TAG, _STR_TAG = ("tag:yaml.org,2002:int", "tag:yaml.org,2002:float",
                                  "tag:yaml.org,2002:str")
_KEPT = ("tag:yaml.org,2002:null", "tag:yaml.org,2002:merge", "tag:yaml.org,2002:value",
         "tag:yaml.org,2002:yaml")
_RigYamlLoader.yaml_implicit_resolvers = {
    first: [(tag, rx) for tag, rx in resolvers if tag in _KEPT]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
_RigYamlLoader.add_implicit_resolver(
    _BOOL_TAG, re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"), list("tTfF"))
_RigYamlLoader.add_implicit_resolver(_INT_TAG, re.compile(r"^[-+]?[0-9]+$"), list("-+0123456789"))
# the grammar's decimal form (YAML 1.2's): `1e6` and `1.0e6` are numbers, though YAML 1.1
# wants a dot and a signed exponent, so actuator plug-ins, which get their params
# unchecked, see floats too.  A quoted "1e6" stays a string.
_RigYamlLoader.add_implicit_resolver(
    _FLOAT_TAG, re.compile(r"^[-+]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][-+]?[0-9]+)?$"),
    list("-+.0123456789"))
_RigYamlLoader.add_implicit_resolver(
    _FLOAT_TAG, re.compile(r"^(?:[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))$"), list("-+."))
_RigYamlLoader.add_constructor(_INT_TAG, _RigYamlLoader.construct_decimal_int)


def _string_keys(node, visited: set) -> None:
    """Tag every scalar mapping key (but a merge ``<<``) as a string, in place."""
    if id(node) in visited:
        return
    visited.add(id(node))
    if isinstance(node, yaml.MappingNode):
        for key_node, value_node in node.value:
            if isinstance(key_node, yaml.ScalarNode) and key_node.tag != "tag:yaml.org,2002:merge":
                key_node.tag = _STR_TAG
            _string_keys(value_node, visited)
    elif isinstance(node, yaml.SequenceNode):
        for child in node.value:
            _string_keys(child, visited)


def parse_yaml(text: str, source: str):
    """Parse rig-file text.

    Returns
    -------
    data : object or None
        The parsed document (``None`` when it could not be parsed).
    problems : list of Problem
        Syntax errors (with line and column) and duplicate keys.
    """
    bad = _NOT_PRINTABLE.search(text)
    if bad is not None:
        line = text.count("\n", 0, bad.start()) + 1
        column = bad.start() - (text.rfind("\n", 0, bad.start()) + 1) + 1
        return None, [Problem(f"line {line}, column {column}", f"U+{ord(bad.group()):04X}",
                              "printable text (no control characters such as NUL or ESC, "
                              "also not in comments)", source)]
    loader = _RigYamlLoader(text)
    try:
        node = loader.get_single_node()
        if node is not None:
            expanded = _expanded_size(node, {})
            if expanded > MAX_EXPANDED_NODES:
                found = ("a recursive alias (an anchor used inside itself)" if expanded == float("inf")
                         else f"aliases that expand to {expanded:.3g} values")
                return None, [Problem("(yaml)", found,
                                      f"at most {MAX_EXPANDED_NODES} values once aliases (*name) "
                                      "are expanded", source)]
        problems = [] if node is None else _duplicate_keys(node, "", source, set())
        if node is not None:
            _string_keys(node, set())
        data = None if node is None else loader.construct_document(node)
    except yaml.MarkedYAMLError as err:
        mark = err.problem_mark or err.context_mark
        what = "; ".join(p for p in (err.context, err.problem) if p) or "unreadable YAML"
        if err.context_mark is not None and err.problem_mark is not None \
                and err.context_mark.line != err.problem_mark.line:
            what += (f"; the construct began at line {err.context_mark.line + 1}, "
                     f"column {err.context_mark.column + 1}")
        if mark is None:
            return None, [Problem("(yaml)", MISSING, f"valid YAML ({what})", source)]
        lines = text.splitlines()
        found = lines[mark.line].strip() if 0 <= mark.line < len(lines) else "(end of file)"
        return None, [Problem(f"line {mark.line + 1}, column {mark.column + 1}", found,
                              f"valid YAML ({what})", source)]
    except yaml.YAMLError as err:
        return None, [Problem("(yaml)", MISSING, f"valid YAML ({err})", source)]
    finally:
        loader.dispose()
    return data, problems


def _expanded_size(node, memo: dict) -> float:
    """How many nodes the tree holds with every alias expanded (memoized per node).

    An alias is the same node object reached twice, so the count is cheap even
    when the expansion is exponential.  A recursive alias counts as infinite.
    """
    key = id(node)
    if key in memo:
        return memo[key]
    memo[key] = float("inf")   # reached again while being counted: a cycle
    if isinstance(node, yaml.MappingNode):
        size = 1.0 + sum(_expanded_size(k, memo) + _expanded_size(v, memo) for k, v in node.value)
    elif isinstance(node, yaml.SequenceNode):
        size = 1.0 + sum(_expanded_size(child, memo) for child in node.value)
    else:
        size = 1.0
    memo[key] = size
    return size


def _duplicate_keys(node, path: str, source: str, visited: set) -> list[Problem]:
    """A problem for every key given twice in one mapping, at its key path.

    A copy-paste slip such as two ``kxx`` in one bearing would otherwise pass
    unnoticed: YAML keeps the last value.
    """
    if id(node) in visited:  # an alias of a node already walked
        return []
    visited.add(id(node))
    out = []
    if isinstance(node, yaml.MappingNode):
        first_line: dict = {}
        for key_node, value_node in node.value:
            if not isinstance(key_node, yaml.ScalarNode) or key_node.value == "<<":
                continue
            key, line = key_node.value, key_node.start_mark.line + 1
            where = join(path, key)
            if key in first_line:
                found = (value_node.value if isinstance(value_node, yaml.ScalarNode)
                         else f"a second {key!r} at line {line}")
                out.append(Problem(where, found, f"{key!r} given once in this mapping (it is "
                                                 f"given at line {first_line[key]} and again "
                                                 f"at line {line})", source))
            else:
                first_line[key] = line
            out.extend(_duplicate_keys(value_node, where, source, visited))
    elif isinstance(node, yaml.SequenceNode):
        for i, child in enumerate(node.value):
            out.extend(_duplicate_keys(child, item(path, i), source, visited))
    return out


def read_rig_data(path: str | os.PathLike):
    """A rig file's parsed YAML, unchecked: (data, problems such as duplicate keys).

    The file's own limits and YAML errors raise :class:`InputError` here; a study
    reads its base rig once this way and checks it per case with the case's values.
    """
    source = str(path)
    try:
        size = os.stat(path).st_size
        if size > MAX_FILE_BYTES:
            raise InputError([Problem("(file)", f"{size} bytes", f"a rig file of at most "
                                      f"{MAX_FILE_BYTES} bytes ({MAX_FILE_BYTES // 2 ** 20} MiB)",
                                      source)])
        text = Path(path).read_text(encoding="utf-8")
    except FileNotFoundError:
        raise InputError([Problem("(file)", source, "an existing rig file", source)]) from None
    except IsADirectoryError:
        raise InputError([Problem("(file)", source, "a rig file, not a folder", source)]) from None
    except UnicodeDecodeError as err:
        raise InputError([Problem("(file)", source, f"UTF-8 text ({err.reason} at byte "
                                                    f"{err.start})", source)]) from None
    except OSError as err:
        raise InputError([Problem("(file)", source, f"a readable file ({err.strerror or err})",
                                  source)]) from None
    data, problems = parse_yaml(text, source)
    if data is None and problems:
        raise InputError(problems)
    return data, problems


def load_rig(path: str | os.PathLike, overrides: dict | None = None,
             allow_implausible: bool = False) -> Rig:
    """Load and check a rig file, optionally with values set by key path.

    Parameters
    ----------
    path : str or path-like
        The YAML rig file (see ``rig-format.md``).
    overrides : dict, optional
        Key path -> value, set on the file's mapping before it is checked
        (``{"controller.kp": 8.0, "bearings[1].kxx": 2.0e7}``): the values are
        validated like the file's, and a problem with one names its key path.
        Values are Python values (a numeric string such as ``"1e6"`` is read by the
        number grammar, as in the file).  See :mod:`rotorsim.rig.overrides`.
    allow_implausible : bool, optional
        Accept magnitudes outside their quantity's plausible range (a shaft in mm, E in
        GPa: :mod:`rotorsim.rig.plausible`) with a warning each, instead of refusing them.

    Returns
    -------
    Rig
        The validated rig, in SI units.

    Raises
    ------
    InputError
        With one problem per thing wrong in the file, each naming the file,
        the key path, the value found and what was expected.
    """
    data, problems = read_rig_data(path)
    return _build_overridden(data, str(path), problems, overrides, allow_implausible=allow_implausible)


def _build_overridden(data, source: str, problems: list[Problem], overrides, label: str = "set by",
                      allow_implausible: bool = False) -> Rig:
    """Apply ``overrides`` to the parsed mapping, then check it as a rig."""
    overrides = check_overrides(overrides)
    if not overrides:
        return _build(data, source, problems, allow_implausible)
    data, bad = apply_overrides(data, overrides, source)
    try:
        rig = _build(data, source, problems + bad, allow_implausible)
    except InputError as err:
        raise InputError(overridden_source(err.problems, overrides, label)) from None
    return rig


def rig_from_dict(data: dict, source: str = "<dict>", overrides: dict | None = None,
                  allow_implausible: bool = False) -> Rig:
    """Check a rig given as a mapping (what a rig file's YAML parses to).

    Parameters
    ----------
    data : dict
        Top-level rig keys as in ``rig-format.md``.  Numbers may be numeric
        strings (``"1e6"``).
    source : str
        Named in every problem.
    overrides : dict, optional
        Key path -> value, as for :func:`load_rig` (``data`` is not changed).
    allow_implausible : bool, optional
        As for :func:`load_rig`.

    Returns
    -------
    Rig

    Raises
    ------
    InputError
        With every problem found.
    """
    return _build_overridden(data, source, [], overrides, allow_implausible=allow_implausible)


def _summary(value) -> object:
    if isinstance(value, (list, tuple)):
        return f"a list of {len(value)} items"
    return value


def _build(data, source: str, problems: list[Problem], allow_implausible: bool = False) -> Rig:
    ck = Checker(source)
    ck.problems.extend(problems)
    if not isinstance(data, dict):
        ck.add("(top level)", MISSING if data is None else _summary(data),
               "a mapping of rig keys (" + ", ".join(TOP_LEVEL_KEYS) + ")")
        raise InputError(ck.problems)
    ck.keys(data, "", TOP_LEVEL_KEYS)
    name = ck.text(data, "name", "", what="a rig name (a non-empty string)")
    description = data.get("description", "")
    if description is None:
        description = ""
    if not isinstance(description, str):
        ck.add("description", description, "free text (a string)")
    elif UNSHOWABLE.search(description):
        ck.add("description", description, "free text of printable characters (no control "
               "characters such as ESC, no lone surrogates)")
    beam = ck.text(data, "beam", "", default="timoshenko", choices=BEAM_THEORIES)

    materials, declared = check_materials(ck, data)
    shaft, length = check_shaft(ck, data, materials, declared)
    disks = check_disks(ck, data, length, materials, declared)
    bearings, housed = check_bearings(ck, data, length)
    supports = check_supports(ck, data, length)
    imbalance = check_imbalance(ck, data, length)
    sensors, sensor_names = check_sensors(ck, data, length, housed)
    actuators, actuator_names = check_actuators(ck, data, length, housed)
    controller = check_controller(ck, data, sensor_names, actuator_names)
    analysis = check_analysis(ck, data)
    held = unsupported_problem(data, source)
    if held is not None:
        ck.problems.append(held)

    if ck.problems:
        raise InputError(ck.problems)
    rig = Rig(name=name, materials=materials, shaft=shaft, description=description,
              beam=beam, disks=disks, bearings=bearings, supports=supports,
              imbalance=imbalance, sensors=sensors, actuators=actuators,
              controller=controller, analysis=analysis, source=source)
    over = analysis_block_problems(rig)
    if over:
        raise InputError(over)
    implausible = implausible_problems(rig, data)
    if implausible and not allow_implausible:
        raise InputError(implausible)
    for p in implausible:
        warnings.warn(accepted_warning(p), UserWarning, stacklevel=4)
    return rig
