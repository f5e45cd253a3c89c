"""The tune's local refinement on problems whose constrained optimum is known in closed form."""
import numpy as np
import pytest

from rotorsim.study.spec import constraint_number
from rotorsim.study.tune import _number, most_evaluations
from rotorsim.study.tune_refine import refine
from rotorsim.study.tune_spec import Bound, TuneSpec


def spec(subject_to=(), refine_budget=40, low=(-2.0, 10.0), high=(2.0, 30.0)):
    return TuneSpec(rig=None, vary=(Bound("a", low[0], high[0]), Bound("b", low[1], high[1])), compute=(),
                    minimize="f", subject_to=tuple(subject_to),
                    search={"popsize": 8, "maxiter": 5, "tol": 0.0, "refine": refine_budget})


class Cases:
    """A stand-in for the tune's evaluator: one row per distinct point, counted."""

    def __init__(self, f, g=None, fails=lambda x: False):
        self.f, self.g, self.fails, self.rows = f, g, fails, {}

    def __call__(self, points):
        out = []
        for p in np.atleast_2d(points):
            key = tuple(map(float, p))
            if key not in self.rows:
                row = {"a": key[0], "b": key[1], "status": "failed: singular" if self.fails(key) else "ok"}
                if row["status"] == "ok":
                    row["f"] = float(self.f(*key))
                    if self.g is not None:
                        row["g"] = float(self.g(*key))
                self.rows[key] = row
            out.append(self.rows[key])
        return out


def test_the_refinement_finds_an_active_constraints_optimum_within_its_evaluations():
    # least (a - 1)^2 + ((b - 25)/10)^2 with a + (b - 20)/10 <= 0.5: on the bound, by Lagrange the
    # closest point of the line a + c = 0.5 (c = (b - 20)/10) to (1, 0.5) is a = 0.5, c = 0
    f = lambda a, b: (a - 1) ** 2 + ((b - 25) / 10) ** 2
    g = lambda a, b: a + (b - 20) / 10
    cases = Cases(f, g)
    s = spec([("g", "<=", 0.5)])
    x0 = (-1.0, 15.0)
    cases(np.array([x0]))                     # the start is a case of the global search
    ran = refine(cases, _number, constraint_number, s, x0, 40)
    assert ran == len(cases.rows) - 1 <= 40
    ok = [r for r in cases.rows.values() if r["g"] <= 0.5]
    best = min(ok, key=lambda r: r["f"])
    assert best["a"] == pytest.approx(0.5, abs=2e-3) and best["b"] == pytest.approx(20.0, abs=2e-2)
    assert best["f"] == pytest.approx(0.5, rel=1e-3)


def test_the_refinement_stops_at_its_budget_and_survives_failed_cases():
    f = lambda a, b: np.cos(3 * a) + ((b - 20) / 10) ** 2       # a wavy valley: COBYQA would go on
    cases = Cases(f, fails=lambda x: x[0] > 1.5)
    x0 = (0.3, 12.0)
    cases(np.array([x0]))
    assert refine(cases, _number, constraint_number, spec(refine_budget=7), x0, 7) == 7
    assert len(cases.rows) == 8
    assert refine(cases, _number, constraint_number, spec(refine_budget=0), x0, 0) == 0


def test_an_empty_margin_meets_a_lower_bound_and_a_failed_case_none():
    row = {"status": "ok", "margins.phase_margin_deg": None, "margins_2.gain_margin_db": None, "x": None}
    assert constraint_number(row, "margins.phase_margin_deg") == np.inf
    assert constraint_number(row, "margins_2.gain_margin_db") == np.inf
    assert constraint_number(row, "x") is None and constraint_number(row, "absent") is None
    assert constraint_number({**row, "status": "refused: x"}, "margins.phase_margin_deg") is None


def test_the_most_evaluations_count_scipys_population():
    # scipy: popsize x keys, at least 5, then a power of 2 for the Sobol' start
    from scipy.optimize import differential_evolution
    for popsize, maxiter in ((8, 5), (6, 4), (2, 1), (3, 2)):
        s = spec(refine_budget=11)
        s.search.update(popsize=popsize, maxiter=maxiter)
        calls = []
        differential_evolution(lambda x: (calls.append(np.shape(x)[-1]), np.sum(x ** 2, axis=0))[1],
                               [(0, 1), (0, 1)], popsize=popsize, maxiter=maxiter, tol=0.0, init="sobol",
                               polish=False, vectorized=True, updating="deferred", rng=1)
        assert most_evaluations(s) == sum(calls) + 11, (popsize, maxiter)
