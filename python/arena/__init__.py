"""arena: risk-aware, energy-efficient trajectory planning for inspection drones (the ARENA planner).

The library behind the ``arena`` command line, for scripts and notebooks::

    import arena
    scenario = arena.load_scenario("examples/powerline.yaml")
    result = arena.plan(scenario, seed=1)
    choice = arena.vote(result, {"wind": 0.8, "battery": 0.3})
    samples = result.front[choice.index].sample(200)

docs/python.md describes the API. Errors are ValueError (bad input), FileNotFoundError (a missing file) and
RuntimeError (anything else), with the command line's one-line messages.
"""

from . import power
from ._arena import (
    Box,
    CheckReport,
    Coefficients,
    Environment,
    Evaluation,
    Metrics,
    Nurbs,
    ObjectiveSettings,
    PlannerSettings,
    PlanResult,
    Risks,
    Samples,
    Scenario,
    Selection,
    SpeedDependentPowerModel,
    Trajectory,
    VehicleLimits,
    VehicleProfile,
    Waypoint,
    Zone,
    __version__,
    build_environment,
    check,
    coefficients,
    evaluate,
    load_scenario,
    parse_scenario,
    plan,
    read_result,
    vote,
)

load_vehicle = power.load_vehicle

__all__ = [
    "Box",
    "CheckReport",
    "Coefficients",
    "Environment",
    "Evaluation",
    "Metrics",
    "Nurbs",
    "ObjectiveSettings",
    "PlannerSettings",
    "PlanResult",
    "Risks",
    "Samples",
    "Scenario",
    "Selection",
    "SpeedDependentPowerModel",
    "Trajectory",
    "VehicleLimits",
    "VehicleProfile",
    "Waypoint",
    "Zone",
    "build_environment",
    "check",
    "coefficients",
    "evaluate",
    "load_scenario",
    "load_vehicle",
    "parse_scenario",
    "plan",
    "power",
    "read_result",
    "vote",
]
