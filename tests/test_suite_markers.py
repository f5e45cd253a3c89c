"""The quick subset: which tests are slow, and the README says how to leave them out."""
import ast
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text()


def _slow_tests() -> set[str]:
    """``file::name`` of every test function decorated with ``pytest.mark.slow``."""
    out = set()
    for path in sorted((ROOT / "tests").glob("test_*.py")):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.FunctionDef) and any(
                    ast.unparse(d).startswith("pytest.mark.slow") for d in node.decorator_list):
                out.add(f"{path.name}::{node.name}")
    return out


def test_the_long_cases_are_marked_slow():
    assert _slow_tests() == {
        "test_rig_fuzz.py::test_mangled_rigs_are_refused_or_run",
        "test_benchmarks_smoke.py::test_quick_run_writes_json_and_plot",
        "test_benchmarks_smoke.py::test_quick_run_slopes_match_its_own_medians",
        "test_benchmarks_smoke.py::test_quick_run_measures_memory_and_cli",
        "test_clean_session.py::test_plugin_tests_leave_pip_list_and_git_status_unchanged",
        "test_cli_progress.py::test_a_cold_cache_is_announced_by_the_cli_and_a_warm_one_is_not",
        "test_packaging.py::test_wheel_ships_the_rigs_and_reproduce_finds_them",
        "test_runup_reference.py::test_default_steps_against_reference_and_cardan_convention",
        "test_runup_reference.py::test_runup_with_spin_acceleration_matches_full_reference",
        "test_runup_spin_acceleration.py::test_the_ross_runup_matches_an_independent_integration_with_ross_ksdt",
        "test_study.py::test_an_interrupted_study_resumes_to_the_same_table",
        "test_study_journal.py::test_two_concurrent_cli_studies_on_one_folder",
        "test_study_broken_pool.py::test_a_worker_killed_mid_study_leaves_the_whole_table",
        "test_fuzz_physics.py::test_a_larger_slice_in_child_processes",
        "test_study_engines.py::test_a_two_worker_dask_cluster_and_a_process_pool_give_the_local_table",
        "test_tune.py::test_tune_reaches_a_dense_grids_best_within_1_percent_with_10x_fewer_evaluations",
        "test_tune_docs.py::test_the_docs_tune_command_runs_and_finds_a_feasible_best",
        "test_linearize.py::test_python_control_response_of_the_export_equals_frf",
        "test_report.py::test_report_of_the_avc_rig_has_the_closed_loop_pages",
        "test_report.py::test_report_of_friswell_has_every_section",
        "test_study_margins.py::test_the_one_line_tune_with_a_sensitivity_peak_constraint_runs_end_to_end",
        "test_rig_fuzz.py::test_a_large_speed_table_checks_fast",
        "test_shipped_rigs_commands.py::test_every_command_that_applies_runs",
    }
    # the fuzzing's own findings stay in the quick subset, and so does a slice of the mutator
    assert "test_rig_fuzz.py::test_the_cases_the_fuzzing_found" not in _slow_tests()
    assert "test_fuzz_physics.py::test_a_deterministic_slice" not in _slow_tests()


def test_readme_quickstart_is_two_commands_and_names_the_quick_subset():
    quick = README[README.index("## Quickstart"):README.index("## Commands")]
    (block,) = re.findall(r"```bash\n(.*?)```", quick, flags=re.S)
    assert block.splitlines() == [
        'python3 -m pip install -e ".[dev,control]" && rotorsim reproduce fig16 --out out/fig16',
        "python3 -m pytest"]
    assert "venv" in quick and 'python3 -m pytest -m "not slow"' in quick


def test_ci_runs_everything_and_installs_only_the_project():
    ci = (ROOT / ".ci" / "run").read_text()
    assert "python3 -m pytest -q\n" in ci and "-m " not in ci.split("pytest", 1)[1]
    assert "examples/" not in ci.replace("# ", "")
    assert "ROTORSIM_CHECK_CLEAN=1" in ci
