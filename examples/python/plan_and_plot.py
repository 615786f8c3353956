#!/usr/bin/python3
"""Plans the bundled example and plots its Pareto front and the selected trajectory's speed profile.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/plan_and_plot.py [--out out/python] [--seed 1]

Writes front.png (the front's time, energy and safety, the selected member marked) and speed.png (speed and
acceleration of the selected trajectory against time) in --out.
"""

import argparse
import os
import pathlib

import matplotlib

matplotlib.use("Agg")  # files, no window
import matplotlib.pyplot as plt
import numpy as np

import arena

HERE = pathlib.Path(__file__).resolve().parent


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default=HERE.parent / "powerline.yaml")
    parser.add_argument("--out", default="out/python")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--generations", type=int, help="N_gen (default: the scenario's)")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)

    scenario = arena.load_scenario(args.scenario)
    if args.generations:
        scenario.planner.generations = args.generations

    def progress(generation, best):
        if best is not None:
            print(f"generation {generation:5d}: best time {best[0]:.2f} s, energy {best[2]:.0f} J")

    result = arena.plan(scenario, seed=args.seed, progress=progress)
    print(result, f"in {result.timings['total'] / 1000:.2f} s")
    if not result.front:
        raise SystemExit(f"no front: {result.status} ({result.reason})")

    objectives = result.objectives  # (n, 3): time s, safety, energy J
    chosen = result.selected
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.5))
    points = left.scatter(objectives[:, 0], objectives[:, 2] / 1000, c=objectives[:, 1], cmap="viridis", s=25)
    left.scatter(objectives[chosen, 0], objectives[chosen, 2] / 1000, s=160, facecolors="none", edgecolors="red",
                 label=f"selected ({result.selection.method})")
    left.set(xlabel="time (s)", ylabel="energy (kJ)", title=f"Pareto front: {len(result.front)} trajectories")
    left.legend()
    fig.colorbar(points, ax=left, label="safety cost")
    clearance = [t.metrics.min_clearance_m for t in result.front]
    right.scatter(objectives[:, 0], clearance, c=objectives[:, 1], cmap="viridis", s=25)
    right.scatter(objectives[chosen, 0], clearance[chosen], s=160, facecolors="none", edgecolors="red")
    right.axhline(scenario.robot_radius, color="grey", linestyle="--", label="robot radius")
    right.set(xlabel="time (s)", ylabel="min clearance (m)", title="clearance to the voxels (dense check)")
    right.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "front.png"), dpi=120)

    samples = result.selected_trajectory.sample(400)
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    top.plot(samples.t, samples.speed)
    top.axhline(scenario.limits.max_speed, color="grey", linestyle="--", label="v_max")
    top.set(ylabel="speed (m/s)", title=f"selected trajectory {chosen}: {samples.t[-1]:.1f} s")
    top.legend()
    bottom.plot(samples.t, np.linalg.norm(samples.acceleration, axis=1))
    bottom.axhline(scenario.limits.max_acceleration, color="grey", linestyle="--", label="a_max")
    bottom.set(xlabel="time (s)", ylabel="|a| (m/s²)")
    bottom.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "speed.png"), dpi=120)
    print(f"wrote {args.out}/front.png and {args.out}/speed.png")


if __name__ == "__main__":
    main()
