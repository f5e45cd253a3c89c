"""Every analysis, declared once: what the facade, the command line, studies and budgets read.

An :class:`Analysis` names its function and result (as ``module:attribute``, loaded on first
use, so reading the registry costs no numerics), the ``rotorsim`` subcommand that runs it,
and whether a study can compute it (the study's declaration of its keys, run, result
columns and work estimate is in :mod:`rotorsim.study.computes`, under the same name).
``tests/test_registry.py`` fails when a declared analysis is missing from a consumer, or a
consumer lists one that is not declared.

Adding an analysis: its module (function and result class), its ``cmd_<name>.py`` and an
entry here; a study compute is one declaration in ``study/computes.py``.

Examples
--------
>>> [a.name for a in ANALYSES if a.study]
['sweep', 'stability', 'runup', 'modes', 'margins']
>>> analysis("campbell").command
'campbell'
"""
from __future__ import annotations

import importlib
from dataclasses import dataclass


@dataclass(frozen=True)
class Analysis:
    """One query over a plant: ``function`` and ``result`` as ``module:attribute``."""

    name: str
    function: str
    result: str
    command: str | None = None     # the rotorsim subcommand (cli/cmd_<command with _>.py)
    study: bool = False            # a study compute of this name exists (study/computes.py)

    def load(self):
        """The function itself."""
        module, _, attr = self.function.partition(":")
        return getattr(importlib.import_module(module), attr)

    def result_type(self):
        module, _, attr = self.result.partition(":")
        return getattr(importlib.import_module(module), attr)


_A = "rotorsim.analysis."
# in the order a study file lists its computes' kinds (docs/study.md), then the rest
ANALYSES = (
    Analysis("sweep", _A + "sweep:sweep", _A + "sweep:SweepResult", "sweep", study=True),
    Analysis("stability", _A + "stability:stability", _A + "stability:StabilityResult", "stability", study=True),
    Analysis("runup", _A + "runup:runup", _A + "runup_result:RunupResult", "runup", study=True),
    Analysis("modes", _A + "modes:modes", _A + "modes:ModesResult", "modes", study=True),
    Analysis("margins", _A + "margins:margins", _A + "margins:MarginsResult", "margins", study=True),
    Analysis("build", "rotorsim.plant.build:build", "rotorsim.plant.plant:Plant"),
    Analysis("campbell", _A + "campbell:campbell", _A + "campbell:CampbellResult", "campbell"),
    Analysis("critical_speed_map", _A + "critical_map:critical_speed_map", _A + "critical_map:CriticalSpeedMap",
             "critical-map"),
    Analysis("frequency_response", _A + "response:frequency_response", _A + "response:FrequencyResponse", "frf"),
    Analysis("linearize", _A + "linearize:linearize", _A + "linearize:LinearPlant", "plant"),
    Analysis("closed_loop_campbell", _A + "closed_loop_campbell:closed_loop_campbell",
             _A + "closed_loop_campbell:ClosedLoopCampbellResult", "closed-loop-campbell"),
    Analysis("reduce_rotor", _A + "reduction:reduce_rotor", _A + "reduction:ReducedRotor"),
    Analysis("bearing_table", _A + "bearing_table:bearing_table", _A + "bearing_table:BearingTableResult",
             "bearing"),
    Analysis("draw", _A + "drawing:draw", _A + "drawing:Drawing", "draw"),
)
NAMES = tuple(a.name for a in ANALYSES)
#: subcommands that run no analysis of the registry (files, plug-ins, the paper, studies)
OTHER_COMMANDS = ("check", "actuator", "actuators", "identify", "report", "reproduce", "study", "tune")


def analysis(name: str) -> Analysis:
    """The declaration of ``name`` (KeyError if none)."""
    for a in ANALYSES:
        if a.name == name:
            return a
    raise KeyError(name)
