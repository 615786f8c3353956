"""The module's shape: the type stubs list what the module has, the settings are plain editable records, and the
scenario's fields edit in place."""

import ast
import inspect
import pathlib
import re

import numpy as np
import pytest

import arena
import arena._arena
from conftest import SOURCE

PACKAGE = pathlib.Path(arena.__file__).parent


def stub(name):
    return ast.parse((PACKAGE / name).read_text())


def stub_names(tree):
    """Top-level functions and classes of a stub, each class with its attributes and methods."""
    out = {}
    for node in tree.body:
        if isinstance(node, ast.FunctionDef):
            out[node.name] = None
        elif isinstance(node, ast.ClassDef):
            members = set()
            for item in node.body:
                if isinstance(item, ast.FunctionDef):
                    members.add(item.name)
                elif isinstance(item, ast.AnnAssign):
                    members.add(item.target.id)
            out[node.name] = members
    return out


@pytest.mark.parametrize("module, stub_file", [(arena._arena, "_arena.pyi"), (arena.power, "power.pyi")])
def test_the_stubs_describe_the_module(module, stub_file):
    names = stub_names(stub(stub_file))
    public = {n for n in dir(module) if not n.startswith("_") and n not in ("power",)}
    if module is arena.power:
        public -= {"VehicleProfile", "SpeedDependentPowerModel"}  # re-exported, described in _arena.pyi
    assert public <= set(names), public - set(names)
    for name, members in names.items():
        if name in ("ArrayLike", "Vector3") or not hasattr(module, name):
            continue
        thing = getattr(module, name)
        if members is None:
            assert callable(thing), name
            continue
        for member in members - {"__init__", "__len__", "__bool__"}:
            assert hasattr(thing, member), f"{name}.{member}"
        if hasattr(thing, "__dict__") and not issubclass(thing, tuple):
            actual = {m for m in thing.__dict__ if not m.startswith("_")}
            assert actual <= members, f"{name}: {actual - members} missing from {stub_file}"


def test_everything_public_has_a_docstring():
    for name in arena.__all__:
        thing = getattr(arena, name)
        assert inspect.getdoc(thing), name
    for name in ("fit", "validate", "read_flights", "load_vehicle", "save_vehicle"):
        assert inspect.getdoc(getattr(arena.power, name)), name


def test_planner_settings_are_a_record_of_every_field():
    settings = arena.PlannerSettings(generations=200, optimizer="pagmo-moead", seed=12)
    fields = settings.to_dict()
    assert fields["generations"] == 200 and fields["optimizer"] == "pagmo-moead" and fields["seed"] == 12
    assert fields["population"] == 40 and fields["degree"] == 3  # the paper's defaults
    assert arena.PlannerSettings(**fields) == settings
    assert arena.PlannerSettings(**fields) != arena.PlannerSettings()
    assert "generations=200" in repr(settings)
    copy = settings.copy()
    copy.generations = 10
    assert settings.generations == 200


def test_scenario_fields_edit_in_place(example):
    scenario = example.copy()
    scenario.planner.generations = 123
    scenario.risks.wind = 0.4
    scenario.start.speed = 0.5
    scenario.goal.position = [60, -26, 45]
    scenario.base_coefficients = arena.Coefficients(time=0.5, safety=0.25, energy=0.25)
    assert scenario.planner.generations == 123 and scenario.risks.wind == 0.4 and scenario.start.speed == 0.5
    np.testing.assert_array_equal(scenario.goal.position, [60, -26, 45])
    assert scenario.base_coefficients.time == 0.5
    # The example it was copied from is untouched.
    assert example.planner.generations == 1000 and example.risks.wind == 0 and example.start.speed == 0
    # Positions are views of the field.
    scenario.start.position[2] += 1.0
    assert scenario.start.position[2] == example.start.position[2] + 1.0
    bounds = scenario.bounds
    bounds.max[2] = 60
    scenario.bounds = bounds
    assert scenario.bounds.max[2] == 60
    zones = scenario.zones
    assert [z.label for z in zones][:2] == ["pylon", "conductor-low-north"]
    scenario.zones = zones[:1]
    assert len(scenario.zones) == 1 and len(example.zones) == 10
    assert scenario.bounds.min.tolist() == [-35, -33, 1]
    scenario.bounds = None
    assert scenario.bounds is None


def test_parse_scenario_reads_yaml_text(example):
    text = pathlib.Path(example.file).read_text()
    parsed = arena.parse_scenario(text, example.file)
    assert parsed.planner == example.planner and parsed.map_file == example.map_file
    assert parsed.zones[3].to_dict().keys() == {"label", "center", "half_extents", "rotation"}


def header_fields(struct, header):
    """The data members of `struct` in a C++ header (declarations like `double a = 1, b = 2;`), in order."""
    text = (SOURCE / header).read_text()
    body = text[text.index(f"struct {struct} {{"):]
    body = body[body.index("{") + 1:body.index("\n};")]
    body = re.sub(r"//[^\n]*", "", body)
    names = []
    for statement in body.split(";"):
        statement = " ".join(statement.split())
        if not statement or "(" in statement or statement.startswith(("using ", "struct ", "enum ")):
            continue
        depth, parts, current = 0, [], ""
        for ch in statement:  # split at the commas outside <...> and {...}
            depth += ch in "<{" and 1 or ch in ">}" and -1 or 0
            if ch == "," and depth == 0:
                parts.append(current)
                current = ""
            else:
                current += ch
        parts.append(current)
        for part in parts:
            names.append(part.split("=")[0].split("{")[0].split()[-1])
    return names


def test_every_planner_setting_of_the_library_is_bound():
    fields = header_fields("PlannerSettings", "include/arena/planner/planner.hpp")
    assert {"degree", "min_weight", "max_weight", "warm_start", "seed"} <= set(fields)
    assert list(arena.PlannerSettings().to_dict()) == fields
