#!/usr/bin/python3
"""Evaluates a hand-made trajectory in the bundled example as the planner scores its own.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/own_trajectory.py [--climb 52]

The trajectory climbs from the start to --climb metres, crosses above the conductors and descends to the goal
(control points [x, y, z, v, w]). Printed: its objectives, whether it meets the hard limits, its clearance, and,
after a short plan, whether a member of the planner's front dominates it.
"""

import argparse
import pathlib

import numpy as np

import arena

HERE = pathlib.Path(__file__).resolve().parent


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--climb", type=float, default=52.0, help="cruise height (m)")
    parser.add_argument("--speed", type=float, default=1.5, help="cruise speed (m/s)")
    parser.add_argument("--generations", type=int, default=300, help="N_gen of the plan it is compared with")
    args = parser.parse_args()

    scenario = arena.load_scenario(HERE.parent / "powerline.yaml")
    environment = arena.build_environment(scenario)  # built once, used by evaluate and plan
    start, goal = scenario.start.position, scenario.goal.position
    v = args.speed
    # Up above the start, across at the cruise height, down onto the goal; the ends at rest.
    waypoints = [
        (start, 0.0),
        (start + [0, 0, 8], 0.6 * v),
        ([start[0], start[1], args.climb], v),
        ([(start[0] + goal[0]) / 2, (start[1] + goal[1]) / 2, args.climb], v),
        ([goal[0], goal[1], args.climb], v),
        (goal + [0, 0, 3], 0.6 * v),
        (goal, 0.0),
    ]
    points = np.array([[*p, speed, 1.0] for p, speed in waypoints])
    mine = arena.evaluate(scenario, points, environment=environment)
    time, safety, energy = mine.objectives
    print(f"hand-made: time {time:.1f} s, safety {safety:.4f}, energy {energy:.0f} J")
    print(f"  hard limits met: {mine.feasible} (acceleration violation {mine.acceleration_violation:.3g}, "
          f"collision violation {mine.collision_violation:.3g}); max |a| {mine.metrics.max_accel_mps2:.2f} m/s²")
    print(f"  clearance: min {mine.min_clearance:.2f} m, mean {mine.mean_clearance:.2f} m; "
          f"length {mine.metrics.length_m:.1f} m")

    scenario.planner.generations = args.generations
    result = arena.plan(scenario, environment=environment)
    dominating = [i for i, o in enumerate(result.objectives)
                  if np.all(o <= mine.objectives) and np.any(o < mine.objectives)]
    print(f"the planner's front ({len(result.front)} members after {args.generations} generations): "
          + (f"{len(dominating)} dominate it, e.g. member {dominating[0]} with objectives "
             f"{np.array2string(result.objectives[dominating[0]], precision=3)}" if dominating else "none dominates it"))


if __name__ == "__main__":
    main()
