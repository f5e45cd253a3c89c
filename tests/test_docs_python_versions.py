"""The Python versions README states are the ones pyproject.toml declares (issue 23 item 13),
and the running interpreter is one of them."""
import re
import sys
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_readme_and_pyproject_state_the_same_versions():
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    listed = sorted((int(m.group(1)), int(m.group(2))) for c in project["classifiers"]
                    if (m := re.fullmatch(r"Programming Language :: Python :: (\d+)\.(\d+)", c)))
    assert listed == [(3, minor) for minor in range(listed[0][1], listed[-1][1] + 1)]   # no gaps
    assert project["requires-python"] == f">={listed[0][0]}.{listed[0][1]}"
    readme = (ROOT / "README.md").read_text()
    (lo, hi), = re.findall(r"Python versions: (3\.\d+) to (3\.\d+)", readme)
    assert (lo, hi) == (f"3.{listed[0][1]}", f"3.{listed[-1][1]}")
    assert sys.version_info[:2] in listed
