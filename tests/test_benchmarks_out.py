"""A quick benchmark run does not overwrite the committed results (issue 23, item 12e)."""
import subprocess

import benchmarks.__main__ as harness


def test_a_quick_run_writes_to_an_ignored_folder(tmp_path, monkeypatch):
    monkeypatch.setattr(harness, "HERE", str(tmp_path))
    out = harness.output_folder(harness.parse(["--quick"]))
    assert out == str(tmp_path / "results" / "quick")
    assert "*" in (tmp_path / "results" / "quick" / ".gitignore").read_text().split()
    assert harness.output_folder(harness.parse([])) == str(tmp_path / "results")
    asked = tmp_path / "mine"
    assert harness.output_folder(harness.parse(["--quick", "--out", str(asked)])) == str(asked)
    assert asked.is_dir() and not (asked / ".gitignore").exists()


def test_git_ignores_what_a_quick_run_writes(tmp_path, monkeypatch):
    # the folder's own .gitignore ("*") is what git reads: checked with git itself
    quick = tmp_path / "results" / "quick"
    subprocess.run(["git", "init", "-q", str(tmp_path)], check=True)
    monkeypatch.setattr(harness, "HERE", str(tmp_path))
    harness.output_folder(harness.parse(["--quick"]))
    (quick / "latest.json").write_text("{}")
    ignored = subprocess.run(["git", "-C", str(tmp_path), "check-ignore", "-q", str(quick / "latest.json")])
    assert ignored.returncode == 0
