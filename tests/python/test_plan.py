"""arena.plan against `arena plan`: the same seed gives the same result file, front and selected trajectory."""

import json

import numpy as np
import pytest

import arena
from conftest import SEED, run_cli


def without_timing(document):
    return {k: v for k, v in document.items() if k != "timing_ms"}


def test_the_front_is_the_command_lines_bit_for_bit(cli_plan, python_plan):
    _, cli = cli_plan
    assert python_plan.status == cli["status"] == "ok"
    assert len(python_plan.front) == len(cli["pareto"]) > 5
    # The whole result file but its timings: objectives, metrics, NURBS, samples, ranks, scores, selection.
    assert without_timing(json.loads(python_plan.to_json())) == without_timing(cli)
    np.testing.assert_array_equal(python_plan.objectives,
                                  [[m["objectives"][k] for k in ("time", "safety", "energy")] for m in cli["pareto"]])
    for trajectory, member in zip(python_plan.front, cli["pareto"]):
        nurbs = trajectory.nurbs
        assert nurbs.degree == member["nurbs"]["degree"]
        np.testing.assert_array_equal(nurbs.knots, member["nurbs"]["knots"])
        np.testing.assert_array_equal(nurbs.control_points, member["nurbs"]["control_points"])
        np.testing.assert_array_equal(trajectory.objectives, python_plan.objectives[python_plan.front.index(trajectory)])
        assert trajectory.metrics.to_dict() == {**member["metrics"], "collision_free": True, "within_bounds": True}
    assert python_plan.selected == cli["selected"]
    assert python_plan.selection.method == cli["selection"] == "arena"
    assert python_plan.selection.coefficients.to_dict() == cli["coefficients"]
    np.testing.assert_array_equal(python_plan.selection.scores, [m["vote_score"] for m in cli["pareto"]])
    assert python_plan.seed == cli["seed"] == SEED
    assert python_plan.generations_run == cli["generations_run"] == 1000
    assert python_plan.evaluations == cli["evaluations"]
    assert set(python_plan.timings) == set(cli["timing_ms"])


def test_save_writes_the_command_lines_file(tmp_path, cli_plan, python_plan):
    python_plan.save(tmp_path / "result.json")
    with open(tmp_path / "result.json") as f:
        saved = json.load(f)
    assert without_timing(saved) == without_timing(cli_plan[1])
    assert saved["timing_ms"] == python_plan.timings


def test_samples_are_trajectory_csv(cli_plan, python_plan, example):
    out, _ = cli_plan
    csv = np.loadtxt(out / "trajectory.csv", delimiter=",", skiprows=1)
    samples = python_plan.selected_trajectory.sample(example.planner.samples)
    assert samples.position.shape == (example.planner.samples, 3)
    # trajectory.csv holds 10 significant digits.
    columns = {"t": csv[:, 0], "position": csv[:, 1:4], "velocity": csv[:, 4:7], "acceleration": csv[:, 7:10],
               "speed": csv[:, 10]}
    for name, column in columns.items():
        np.testing.assert_allclose(getattr(samples, name), column, rtol=1e-9, atol=1e-12, err_msg=name)
    t, position, speed, velocity, acceleration = samples
    np.testing.assert_allclose(np.linalg.norm(velocity, axis=1), speed, rtol=1e-12, atol=1e-12)
    # The time rule's duration on N_nurbs samples is the time objective.
    assert t[-1] == pytest.approx(python_plan.selected_trajectory.objectives[0], rel=1e-12)


def test_read_result_gives_the_same_front(cli_plan, python_plan):
    out, cli = cli_plan
    read = arena.read_result(out / "result.json")
    assert read.source == str(out / "result.json") and read.scenario is None
    assert (read.status, read.reason, read.selected, read.seed) == ("ok", "", cli["selected"], SEED)
    np.testing.assert_array_equal(read.objectives, python_plan.objectives)
    for a, b in zip(read.front, python_plan.front):
        np.testing.assert_array_equal(a.control_points, b.control_points)
        sa, sb = a.sample(300), b.sample(300)
        for name in sa._fields:
            np.testing.assert_array_equal(getattr(sa, name), getattr(sb, name))
        assert a.metrics.to_dict() == b.metrics.to_dict()
    assert read.timings == cli["timing_ms"]
    assert read.to_json() == (out / "result.json").read_text()


def test_a_result_read_and_saved_is_the_same_file(tmp_path, cli_plan):
    out, _ = cli_plan
    arena.read_result(out / "result.json").save(tmp_path / "copy.json")
    assert (tmp_path / "copy.json").read_bytes() == (out / "result.json").read_bytes()


def test_check_passes_as_arena_check_does(cli_plan, python_plan):
    out, _ = cli_plan
    report = arena.check(python_plan, samples=2000)
    assert report and report.passed and report.failures == []
    assert report.expected_selection == python_plan.selected
    assert len(report.trajectories) == len(python_plan.front)
    printed = arena.check(arena.read_result(out / "result.json"), samples=2000)
    cli = run_cli("check", out / "result.json", "--samples", 2000).stdout
    assert "all checks passed" in cli
    for i, t in enumerate(printed.trajectories):
        assert f"pareto[{i}]: clearance" in cli
        assert t["well_formed"] and t["within_bounds"]
        # `arena check` prints the clearance to 3 decimals and the duration to 2.
        assert f"clearance {'>= ' if t['min_clearance_m'] >= 1.5 else ''}{t['min_clearance_m']:.3f} m" in cli
        assert f"{t['duration_s']:.2f} s" in cli


def test_check_fails_a_tampered_result_with_arena_checks_lines(tmp_path, cli_plan):
    out, cli = cli_plan
    tampered = json.loads((out / "result.json").read_text())
    # The first member's middle control point pulled down to the ground (z = the bounds' floor).
    points = tampered["pareto"][0]["nurbs"]["control_points"]
    points[len(points) // 2][2] = tampered["bounds"]["min"][2]
    path = tmp_path / "tampered.json"
    path.write_text(json.dumps(tampered, indent=1) + "\n")
    report = arena.check(arena.read_result(path), samples=2000)
    assert not report.passed
    printed = run_cli("check", path, "--samples", 2000, check=False)
    assert printed.returncode == 1
    failed = [line[len("FAILED "):] for line in printed.stdout.splitlines() if line.startswith("FAILED ")]
    assert report.failures == failed and failed


def test_the_seed_threads_and_scenario_edits_shape_the_plan(example, environment):
    scenario = example.copy()
    scenario.planner.generations = 40
    scenario.risks = arena.Risks(wind=0.8)
    a = arena.plan(scenario, seed=3, environment=environment)
    b = arena.plan(scenario, seed=3, threads=2, environment=environment)
    c = arena.plan(scenario, seed=4, environment=environment)
    assert a.generations_run == 40 and a.seed == 3
    assert a.scenario.planner.generations == 40 and a.scenario.risks.wind == 0.8
    assert a.scenario.planner.threads == 1 and b.scenario.planner.threads == 2
    np.testing.assert_array_equal(a.objectives, b.objectives)  # the same front on any thread count
    assert not np.array_equal(a.objectives, c.objectives)
    assert example.planner.generations == 1000  # plan() planned a copy
    # The wind moves the arena selection's weight onto clearance.
    assert a.selection.coefficients.clearance > 0 and a.selection.risks.wind == 0.8


def test_a_time_limit_returns_the_front_so_far(example, environment):
    scenario = example.copy()
    scenario.planner.generations = 200000
    result = arena.plan(scenario, time_limit=1.5, environment=environment)
    assert result.status == "time_limit"
    assert result.reason.startswith("time limit of 1.5 s reached after ")
    assert 0 < result.generations_run < 200000 and len(result.front) > 0


def test_the_papers_method_is_arena_plan_method_paper(tmp_path, example, environment):
    run_cli("plan", example.file, "--method", "paper", "--generations", 80, "--seed", 2, "--threads", 1,
            "--no-report", "-q", "--out", tmp_path)
    cli = json.loads((tmp_path / "result.json").read_text())
    scenario = example.copy()
    scenario.planner.method = "paper"
    scenario.planner.generations = 80
    result = arena.plan(scenario, seed=2, environment=environment)
    mine = json.loads(result.to_json())
    assert mine["parameters"]["planner"]["method"] == cli["parameters"]["planner"]["method"] == "paper"
    assert mine["pareto"] == cli["pareto"]
    with pytest.raises(ValueError, match="planner.method = 'papers'"):
        scenario.planner.method = "papers"
