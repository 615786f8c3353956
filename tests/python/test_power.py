"""arena.power against `arena power fit|validate` on synthetic flights, and the vehicle profiles shipped."""

import re

import numpy as np
import pytest
import yaml

import arena
from conftest import SOURCE, cli_error, run_cli


@pytest.fixture(scope="module")
def flights(tmp_path_factory):
    """Flight tables made by `arena power synth`: the paper's 42 directions at 2 m/s, and flights at several speeds."""
    folder = tmp_path_factory.mktemp("flights")
    run_cli("power", "synth", "--preset", "paper42", "-o", folder / "paper42.csv")
    run_cli("power", "synth", "--preset", "speeds", "-o", folder / "speeds.csv")
    return folder


def without_description(text):
    return [line for line in text.splitlines() if not line.startswith("description:")]


@pytest.mark.parametrize("table, options", [
    ("paper42.csv", {}),
    ("paper42.csv", {"axes_only": True}),
    ("paper42.csv", {"residual": "algebraic", "max_acceleration": 3.0}),
    ("speeds.csv", {}),
    ("speeds.csv", {"cruise_speed": 4.0, "speed_dependent": False}),
])
def test_fit_is_arena_power_fit(flights, table, options):
    flags = {"axes_only": ["--axes-only"], "residual": ["--residual", options.get("residual")],
             "max_acceleration": ["--max-acceleration", options.get("max_acceleration")],
             "cruise_speed": ["--cruise-speed", options.get("cruise_speed")],
             "speed_dependent": ["--no-speed-dependent"]}
    args = [a for key in options for a in flags[key]]
    cli = run_cli("power", "fit", flights / table, "--mass", 20, *args).stdout
    profile = arena.power.fit(flights / table, mass_kg=20, **options)
    assert without_description(profile.to_yaml()) == without_description(cli)
    assert profile.description.startswith(f"Fitted by arena.power.fit from {flights / table}: ")


def test_fit_from_arrays_and_columns_is_the_fit_from_the_file(flights):
    path = flights / "paper42.csv"
    from_file = arena.power.fit(path, mass_kg=20)
    columns = arena.power.read_flights(path)
    assert set(columns) == {"vx", "vy", "vz", "power", "duration", "label"} and len(columns["label"]) == 42
    from_columns = arena.power.fit(columns, mass_kg=20)
    rows = np.column_stack([columns[k] for k in ("vx", "vy", "vz", "power", "duration")])
    from_rows = arena.power.fit(rows, mass_kg=20)
    for profile in (from_columns, from_rows):
        np.testing.assert_array_equal(profile.power_model, from_file.power_model)
    # The synthetic flights all last as long: without durations (equal weights) the same model.
    assert len(set(columns["duration"])) == 1
    np.testing.assert_allclose(arena.power.fit(rows[:, :4], mass_kg=20).power_model, from_file.power_model,
                               rtol=1e-12)


def test_the_fitted_quadric_returns_the_tables_powers(flights):
    columns = arena.power.read_flights(flights / "paper42.csv")
    profile = arena.power.fit(flights / "paper42.csv", mass_kg=20, axes_only=True)
    # The closed form on the six axis flights gives their powers back exactly (to rounding).
    for label, axis in [("+x", "positive_x"), ("-x", "negative_x"), ("+y", "positive_y"), ("-y", "negative_y"),
                        ("+z", "ascent"), ("-z", "descent")]:
        i = columns["label"].index(label)
        direction = [columns["vx"][i], columns["vy"][i], columns["vz"][i]]
        assert profile.power(direction, 2.0) == pytest.approx(columns["power"][i], rel=1e-12)
        assert profile.axis_powers[axis] == pytest.approx(columns["power"][i], rel=1e-12)
    # Vectorised over directions.
    directions = np.column_stack([columns["vx"], columns["vy"], columns["vz"]])
    powers = profile.power(directions, 2.0)
    assert powers.shape == (42,)
    assert powers[5] == profile.power(directions[5], 2.0)


def test_validate_is_arena_power_validate(tmp_path, flights):
    path = flights / "paper42.csv"
    cli = run_cli("power", "validate", path, "--vehicle", "linedrone", "--out", tmp_path / "v").stdout
    v = arena.power.validate(path, arena.power.load_vehicle("linedrone"))
    assert v.summary() in cli
    assert v.count == 36 and int(np.sum(v.used_for_fit)) == 6
    np.testing.assert_allclose(v.mean_difference, np.mean((v.measured - v.model)[~v.used_for_fit]), rtol=1e-12)
    # The paper's protocol: the closed form on the table's six axis flights, validated on the other 36.
    cli = run_cli("power", "validate", path, "--out", tmp_path / "w").stdout
    assert arena.power.validate(path).summary() in cli


def test_vehicle_profiles_load_save_and_round_trip(tmp_path):
    assert {"linedrone", "quad2650g"} <= set(arena.power.vehicles())
    linedrone = arena.power.load_vehicle("linedrone")
    # The shipped file's figures.
    shipped = yaml.safe_load((SOURCE / "share" / "vehicles" / "linedrone.yaml").read_text())
    assert linedrone.mass_kg == shipped["mass_kg"] and linedrone.max_speed == shipped["max_speed"]
    for axis, power in shipped["axis_powers"].items():
        assert linedrone.axis_powers[axis] == pytest.approx(power, rel=1e-12)
    assert linedrone.power([1, 0, 0], 2.0) == pytest.approx(shipped["axis_powers"]["positive_x"], rel=1e-12)
    # Saved and loaded back.
    edited = linedrone.copy()
    edited.name, edited.mass_kg = "heavier", 25.0
    arena.power.save_vehicle(edited, tmp_path / "heavier.yaml")
    back = arena.power.load_vehicle(str(tmp_path / "heavier.yaml"))
    assert (back.name, back.mass_kg) == ("heavier", 25.0)
    np.testing.assert_allclose(back.power_model, linedrone.power_model, rtol=1e-14)
    assert back.to_yaml() == edited.to_yaml()
    assert arena.power.parse_vehicle(edited.to_yaml()).to_yaml() == edited.to_yaml()


def test_a_scenario_flies_another_vehicle(example):
    scenario = example.copy()
    scenario.vehicle = arena.power.load_vehicle("quad2650g")
    assert scenario.limits.max_speed == scenario.vehicle.max_speed
    assert scenario.limits.max_acceleration == scenario.vehicle.max_acceleration
    assert example.vehicle.name == "linedrone"


def test_power_errors_are_the_cli_messages(tmp_path, flights):
    missing = tmp_path / "none.csv"
    with pytest.raises(FileNotFoundError) as e:
        arena.power.fit(missing, mass_kg=20)
    assert str(e.value) == cli_error("power", "fit", missing, "--mass", 20)
    with pytest.raises(ValueError, match=re.escape("mass_kg = 0: the vehicle profile needs the vehicle's mass")):
        arena.power.fit(flights / "paper42.csv", mass_kg=0)
    bad = tmp_path / "bad.csv"
    bad.write_text("vx,vy,vz,power\n1,0,0,-5\n")
    with pytest.raises(ValueError) as e:
        arena.power.fit(bad, mass_kg=20)
    assert str(e.value) == cli_error("power", "fit", bad, "--mass", 20)
    with pytest.raises(ValueError, match="unknown vehicle|no_such"):
        arena.power.load_vehicle("no_such")
    with pytest.raises(FileNotFoundError):
        arena.power.load_vehicle(str(tmp_path / "none.yaml"))
