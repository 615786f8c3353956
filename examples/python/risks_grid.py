#!/usr/bin/python3
"""Re-votes one front over a grid of wind x battery risk and plots which member wins, and its clearance.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/risks_grid.py [--result out/powerline/result.json]
        [--out out/python] [--selection arena|paper] [--steps 21]

Without --result it plans the bundled example first. The vote needs no optimisation: 441 selections take
milliseconds. Writes risks_grid.png in --out.
"""

import argparse
import os
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import arena

HERE = pathlib.Path(__file__).resolve().parent


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--result", help="a result.json (default: plan the example)")
    parser.add_argument("--out", default="out/python")
    parser.add_argument("--selection", choices=["arena", "paper"], default=None, help="default: the result's rule")
    parser.add_argument("--steps", type=int, default=21)
    parser.add_argument("--generations", type=int, help="N_gen when planning the example")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)

    if args.result:
        result = arena.read_result(args.result)
    else:
        scenario = arena.load_scenario(HERE.parent / "powerline.yaml")
        if args.generations:
            scenario.planner.generations = args.generations
        result = arena.plan(scenario)
    if not result.front:
        raise SystemExit(f"no front: {result.status} ({result.reason})")

    levels = np.linspace(0, 1, args.steps)
    winner = np.zeros((args.steps, args.steps), dtype=int)
    for i, battery in enumerate(levels):
        for j, wind in enumerate(levels):
            winner[i, j] = arena.vote(result, {"wind": wind, "battery": battery}, selection=args.selection).index
    clearance = np.array([t.metrics.min_clearance_m for t in result.front])[winner]
    method = args.selection or result.selection.method

    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.5))
    members = np.unique(winner)
    # One colour per member that wins somewhere, in the front's order (by increasing time).
    shown = left.imshow(np.searchsorted(members, winner), origin="lower", extent=(0, 1, 0, 1), aspect="auto",
                        cmap=plt.get_cmap("tab20", len(members)), vmin=-0.5, vmax=len(members) - 0.5)
    bar = fig.colorbar(shown, ax=left, ticks=range(len(members)), label="selected member (index into the front)")
    bar.ax.set_yticklabels([str(m) for m in members])
    left.set(xlabel="wind risk", ylabel="battery risk", title=f"the {method} selection's choice")
    shown = right.imshow(clearance, origin="lower", extent=(0, 1, 0, 1), aspect="auto", cmap="magma")
    fig.colorbar(shown, ax=right, label="min clearance of the choice (m)")
    right.set(xlabel="wind risk", ylabel="battery risk", title="its clearance")
    fig.tight_layout()
    path = os.path.join(args.out, "risks_grid.png")
    fig.savefig(path, dpi=120)
    print(f"{len(members)} of {len(result.front)} members win somewhere on the {args.steps} x {args.steps} grid; "
          f"wrote {path}")


if __name__ == "__main__":
    main()
