"""The examples of examples/python run as a user runs them (fewer generations) and write their pictures."""

import os
import subprocess
import sys

import matplotlib.image
import pytest

from conftest import SOURCE

EXAMPLES = SOURCE / "examples" / "python"


def run(script, *args):
    done = subprocess.run([sys.executable, EXAMPLES / script, *map(str, args)], capture_output=True, text=True,
                          env=dict(os.environ))
    assert done.returncode == 0, done.stderr
    return done.stdout


def picture(path):
    image = matplotlib.image.imread(path)  # decodes the PNG
    assert image.ndim == 3 and image.shape[0] > 300 and image.shape[1] > 500
    return image


def test_plan_and_plot(tmp_path):
    out = run("plan_and_plot.py", "--out", tmp_path, "--generations", 60, "--seed", 2)
    assert "PlanResult(status='ok'" in out and "generation    60:" in out
    picture(tmp_path / "front.png")
    picture(tmp_path / "speed.png")


@pytest.mark.parametrize("selection", ["arena", "paper"])
def test_risks_grid(tmp_path, cli_plan, selection):
    out_dir, document = cli_plan
    out = run("risks_grid.py", "--result", out_dir / "result.json", "--out", tmp_path, "--steps", 6,
              "--selection", selection)
    assert f"of {len(document['pareto'])} members win somewhere on the 6 x 6 grid" in out
    picture(tmp_path / "risks_grid.png")


def test_own_trajectory():
    out = run("own_trajectory.py", "--generations", 40)
    assert out.startswith("hand-made: time ")
    assert "hard limits met: " in out and "the planner's front (" in out
