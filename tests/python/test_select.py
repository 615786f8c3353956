"""arena.vote against `arena vote`, and arena.coefficients against the selection rules' formulas."""

import json

import numpy as np
import pytest

import arena
from conftest import run_cli

RISKS = ["wind=0.8,battery=0.3", "battery=1", "wind=0.2,communication=0.9,localization=0.4", ""]


@pytest.mark.parametrize("risks", RISKS)
@pytest.mark.parametrize("selection", ["arena", "paper"])
def test_vote_is_arena_vote(tmp_path, cli_plan, python_plan, risks, selection):
    out, _ = cli_plan
    voted = tmp_path / "voted.json"
    args = ["vote", out / "result.json", "--selection", selection, "-o", voted] + (["--risks", risks] if risks else [])
    run_cli(*args)
    cli = json.loads(voted.read_text())
    read = arena.read_result(out / "result.json")
    for result in (python_plan, read):
        choice = arena.vote(result, risks or None, selection=selection)
        assert choice.index == cli["selected"]
        assert choice.method == cli["selection"] == selection
        assert {k: v for k, v in choice.coefficients.to_dict().items() if k in cli["coefficients"]} == cli["coefficients"]
        np.testing.assert_array_equal(choice.scores, [m["vote_score"] for m in cli["pareto"]])
        assert choice.risks.to_dict() == cli["risks"]
    # The result with the new selection, as `arena vote -o` writes it: byte for byte from the same file.
    read.save(tmp_path / "mine.json", arena.vote(read, risks or None, selection=selection))
    assert (tmp_path / "mine.json").read_bytes() == voted.read_bytes()


def test_risks_as_objects_dicts_and_text_are_the_same(python_plan):
    by_text = arena.vote(python_plan, "wind=0.6,localization=0.2")
    by_dict = arena.vote(python_plan, {"wind": 0.6, "localization": 0.2})
    by_object = arena.vote(python_plan, arena.Risks(wind=0.6, localization=0.2))
    for choice in (by_dict, by_object):
        assert choice.index == by_text.index
        np.testing.assert_array_equal(choice.scores, by_text.scores)


def test_base_coefficients_replace_the_results(cli_plan, python_plan, tmp_path):
    out, _ = cli_plan
    voted = tmp_path / "voted.json"
    run_cli("vote", out / "result.json", "--risks", "wind=0.5", "--base", "time=0.6,safety=0.2,energy=0.2",
            "--selection", "paper", "-o", voted)
    cli = json.loads(voted.read_text())
    choice = arena.vote(python_plan, "wind=0.5", base={"time": 0.6, "safety": 0.2, "energy": 0.2}, selection="paper")
    assert choice.index == cli["selected"]
    np.testing.assert_array_equal(choice.scores, [m["vote_score"] for m in cli["pareto"]])
    assert choice.base.to_dict() == {"time": 0.6, "safety": 0.2, "energy": 0.2, "clearance": 0.0}


def paper_coefficients(r, base):
    # eq. coefficient_adjustment_functions: s = WR/2 + CR/4 + LR/4 - BR, normalised to sum 1.
    s = r["wind"] / 2 + r["communication"] / 4 + r["localization"] / 4 - r["battery"]
    k = np.array([base[0] * (1 - s), base[1] * (1 + s), base[2] * (1 + r["wind"] / 2 + r["battery"] / 2)])
    return k / k.sum()


def arena_coefficients(r, base):
    # docs/algorithms.md, "Selection": time ∝ k_T0 + G BR, safety ∝ k_S0, energy ∝ k_E0, clearance ∝ G d with
    # d = WR/2 + CR/4 + LR/4, G = 8, the base normalised.
    b = np.asarray(base) / sum(base)
    g, d = 8.0, r["wind"] / 2 + r["communication"] / 4 + r["localization"] / 4
    k = np.array([b[0] + g * r["battery"], b[1], b[2], g * d])
    return k / k.sum()


@pytest.mark.parametrize("risks", [
    {"wind": 0.8, "communication": 0.0, "localization": 0.0, "battery": 0.3},
    {"wind": 0.0, "communication": 1.0, "localization": 0.5, "battery": 0.0},
    {"wind": 0.0, "communication": 0.0, "localization": 0.0, "battery": 1.0},
    {"wind": 0.25, "communication": 0.5, "localization": 0.75, "battery": 0.125},
])
@pytest.mark.parametrize("base", [(1 / 3, 1 / 3, 1 / 3), (0.2, 0.5, 0.3)])
def test_coefficients_follow_the_rules_formulas(risks, base):
    b = dict(zip(("time", "safety", "energy"), base))
    paper = arena.coefficients(risks, b, selection="paper")
    np.testing.assert_allclose([paper.time, paper.safety, paper.energy], paper_coefficients(risks, base), rtol=1e-12)
    assert paper.clearance == 0
    mine = arena.coefficients(risks, b)
    np.testing.assert_allclose([mine.time, mine.safety, mine.energy, mine.clearance], arena_coefficients(risks, base),
                               rtol=1e-12)


def test_a_front_less_result_cannot_be_voted_on(tmp_path, cli_plan):
    _, document = cli_plan
    empty = dict(document, status="no_path", pareto=[], selected=-1)
    path = tmp_path / "empty.json"
    path.write_text(json.dumps(empty))
    result = arena.read_result(path)
    assert (result.selected, result.selection, result.selected_trajectory, len(result)) == (-1, None, None, 0)
    assert result.objectives.shape == (0, 3)
    with pytest.raises(ValueError, match="pareto: empty, there is nothing to vote on"):
        arena.vote(result, "wind=1")
