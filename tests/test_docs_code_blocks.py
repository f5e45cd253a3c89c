"""Every code example of README.md and docs/*.md runs as written, from the repository root
(issue 23 item 4: the README's sweep example raised "imbalance: found None").

- Every ```python block is executed, each in a fresh namespace with the repository root as
  the working directory (so `rigs/...` paths resolve as a reader's would) and Agg plots.
- Every `rotorsim ...` command in a fenced block (```bash, ``` or `$ rotorsim ...` lines)
  that names no placeholder is parsed by the real argument parser, and the cheap ones
  (CHEAP below) are run in-process and must exit 0 (any `--out` goes to a temporary
  folder). A command with placeholders (RIG, DIR, `[...]`: a synopsis), fenced or inline
  in the text, must name an existing subcommand and only options that subcommand has.

A block that is deliberately not runnable carries the marker line
``<!-- docs-test: not run (reason) -->`` right above its opening fence. Keep them rare: a
reader copies these blocks. ``yaml`` blocks of docs/rig-format.md are loaded by
tests/test_docs_rig_format.py.
"""
from __future__ import annotations

import argparse
import re
import shlex
import warnings
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
DOCS = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
NOT_RUN = "<!-- docs-test: not run"
FENCE = re.compile(r"^```(\w*)\n(.*?)^```", re.S | re.M)
# subcommands cheap enough to run here (well under a second each on a warm numba cache)
CHEAP = {"check", "actuators", "actuator", "identify", "modes"}
# a placeholder: an all-capitals word (RIG, DIR, KEY.PATH), an option list or an ellipsis
PLACEHOLDER = re.compile(r"\b[A-Z][A-Z_]*\b|\[|\.\.\.|\|")


def _blocks():
    """(doc, line, language, text, runnable) of every fenced block."""
    out = []
    for doc in DOCS:
        text = doc.read_text()
        for m in FENCE.finditer(text):
            line = text.count("\n", 0, m.start()) + 1
            before = text[:m.start()].rstrip("\n").rsplit("\n", 1)[-1]
            out.append((doc.relative_to(ROOT).as_posix(), line, m.group(1), m.group(2),
                        not before.startswith(NOT_RUN)))
    return out


BLOCKS = _blocks()
PYTHON = [b for b in BLOCKS if b[2] == "python"]


def _commands():
    """(doc:line, command) of each `rotorsim ...` in a fenced block (shell, plain or `$ `)."""
    out = []
    for doc, line, lang, text, runnable in BLOCKS:
        if lang not in ("", "bash", "sh", "console", "text") or not runnable:
            continue
        lines = text.replace("\\\n", " ").splitlines()       # shell line continuations joined
        for i, ln in enumerate(lines):
            for part in ln.split("&&"):
                part = part.split("#", 1)[0].strip().removeprefix("$ ").strip()
                if part.startswith("rotorsim "):
                    out.append((f"{doc}:{line + 1 + i}", part))
    return out


def _inline_commands():
    """(doc, command) of each `rotorsim ...` in backticks in the running text."""
    out = []
    for doc in DOCS:
        text = FENCE.sub("", doc.read_text())
        for m in re.finditer(r"`(rotorsim [^`]*)`", text):
            out.append((doc.relative_to(ROOT).as_posix(), " ".join(m.group(1).split())))
    return out


COMMANDS = _commands()
CONCRETE = [c for c in COMMANDS if not PLACEHOLDER.search(c[1])]
SYNOPSES = [c for c in COMMANDS if PLACEHOLDER.search(c[1])] + _inline_commands()


def _subparsers():
    from rotorsim.cli import build_parser
    parser = build_parser()
    (sub,) = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    return parser, sub.choices


def test_the_docs_have_examples_and_few_are_marked_not_run():
    assert len(PYTHON) >= 3 and len(CONCRETE) >= 3
    skipped = [(doc, line) for doc, line, lang, _, runnable in BLOCKS
               if not runnable and lang in ("python", "bash", "")]
    assert len(skipped) <= 3, skipped


@pytest.mark.parametrize("doc,line,block", [(d, n, t) for d, n, _, t, run in PYTHON if run],
                         ids=[f"{d}:{n}" for d, n, _, _, run in PYTHON if run])
def test_python_block_runs_as_written(doc, line, block, monkeypatch):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    monkeypatch.chdir(ROOT)
    namespace = {"__name__": "__docs__"}
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            exec(compile(block, f"{doc}:{line}", "exec"), namespace)
    finally:
        plt.close("all")
    # an example that warns (an undamped peak, an unstable speed) is not one to copy
    assert not [w for w in caught if issubclass(w.category, RuntimeWarning)], \
        [str(w.message) for w in caught]


@pytest.mark.parametrize("where,command", CONCRETE, ids=[w for w, _ in CONCRETE])
def test_shell_command_parses_and_the_cheap_ones_run(where, command, tmp_path, monkeypatch, capsys):
    from rotorsim.cli import main
    parser, _ = _subparsers()
    argv = shlex.split(command)[1:]
    try:
        parser.parse_args(argv)
    except SystemExit as stop:
        pytest.fail(f"{where}: `{command}` is not a valid invocation (argparse exit {stop.code})")
    if argv[0] not in CHEAP:
        return
    if "--out" in argv:
        argv[argv.index("--out") + 1] = str(tmp_path / "out")
    monkeypatch.chdir(ROOT)
    assert main(argv) == 0, capsys.readouterr().err


@pytest.mark.parametrize("where,command", SYNOPSES, ids=[f"{w}: {c[:50]}" for w, c in SYNOPSES])
def test_synopsis_names_a_command_and_its_options(where, command):
    _, commands = _subparsers()
    words = command.split()
    if words[1].startswith("-") or words[1] in ("COMMAND", "..."):
        return                                   # rotorsim --version, rotorsim COMMAND --help
    assert words[1] in commands, f"{where}: no subcommand {words[1]!r} in `{command}`"
    parser = commands[words[1]]
    nested = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    if nested and len(words) > 2 and words[2] in nested[0].choices:   # reproduce fig9
        parser = nested[0].choices[words[2]]
    known = {s for a in parser._actions for s in a.option_strings}
    named = set(re.findall(r"(?<![\w-])(--[a-z][a-z0-9-]*)", command))
    assert named <= known, f"{where}: `{command}` names {sorted(named - known)}"
