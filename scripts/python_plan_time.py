#!/usr/bin/python3
"""The Python module's plan of an example against the command line's: the same seed, one thread, alternating runs.

    PYTHONPATH=build/python /usr/bin/python3 scripts/python_plan_time.py --arena build/arena [--runs 5]
        [--scenario examples/powerline.yaml] [--seed 1] [--busy]

Each run plans the scenario from its file: `arena plan SCENARIO --seed S --threads 1 --no-report -q` as a process,
then, in this process, arena.load_scenario + arena.plan + PlanResult.save (the result.json the command writes).
Printed: the medians of plan() alone (result.json's timing_ms.total, both sides, wall clock), of the whole run (the
process's wall time; load, plan and save in Python, the module already imported) and of the whole run's CPU time
(the process's user + system time; in Python this process's during the run), which a busy machine disturbs less
than wall time; the ratios Python / command line; and whether the fronts were the same bit for bit in every run.
With --busy, also the CPU time of a plan in a thread, alone and beside a Python thread that never sleeps (the
planner takes the GIL only for the progress callback and, in the main thread, to look at signals).
"""

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import threading
import time

import arena


def front(document):
    return [(m["objectives"], m["nurbs"]) for m in document["pareto"]]


def thread_cpu(scenario, environment, seed, busy):
    """The CPU time (s) of arena.plan in a thread of its own, with this thread spinning meanwhile when `busy`."""
    box = {}

    def run():
        start = time.thread_time()
        arena.plan(scenario, seed=seed, threads=1, environment=environment)
        box["cpu"] = time.thread_time() - start

    worker = threading.Thread(target=run)
    worker.start()
    spins = 0
    while busy and worker.is_alive():
        spins += 1
    worker.join()
    return box["cpu"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--arena", required=True, help="the arena executable")
    parser.add_argument("--scenario", default=os.path.join(os.path.dirname(__file__), "..", "examples", "powerline.yaml"))
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--busy", action="store_true", help="also a plan beside a busy Python thread")
    args = parser.parse_args()

    cli_plan, cli_wall, cli_cpu, py_plan, py_wall, py_cpu = [], [], [], [], [], []
    same = True
    with tempfile.TemporaryDirectory() as work:
        for run in range(args.runs):
            out = os.path.join(work, "cli")
            before = resource.getrusage(resource.RUSAGE_CHILDREN)
            t0 = time.perf_counter()
            subprocess.run([args.arena, "plan", args.scenario, "--seed", str(args.seed), "--threads", "1",
                            "--no-report", "-q", "--out", out], check=True, stdout=subprocess.DEVNULL)
            cli_wall.append(time.perf_counter() - t0)
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
            cli_cpu.append(after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime)
            with open(os.path.join(out, "result.json")) as f:
                cli = json.load(f)
            cli_plan.append(cli["timing_ms"]["total"] / 1000)

            path = os.path.join(work, "python.json")
            t0, c0 = time.perf_counter(), time.process_time()
            result = arena.plan(arena.load_scenario(args.scenario), seed=args.seed, threads=1)
            result.save(path)
            py_wall.append(time.perf_counter() - t0)
            py_cpu.append(time.process_time() - c0)
            py_plan.append(result.timings["total"] / 1000)
            with open(path) as f:
                same = same and front(json.load(f)) == front(cli)
            print(f"run {run + 1}: plan() command line {cli_plan[-1]:.3f} s, Python {py_plan[-1]:.3f} s; "
                  f"whole run {cli_wall[-1]:.3f} s, {py_wall[-1]:.3f} s; CPU {cli_cpu[-1]:.3f} s, {py_cpu[-1]:.3f} s",
                  file=sys.stderr)

    def line(name, cli, py):
        c, p = statistics.median(cli), statistics.median(py)
        print(f"{name:<12} command line {c:.3f} s   Python {p:.3f} s   Python / command line {p / c:.3f}")

    print(f"{args.scenario}, seed {args.seed}, 1 thread, {args.runs} alternating runs, medians:")
    line("plan()", cli_plan, py_plan)
    line("whole run", cli_wall, py_wall)
    line("CPU time", cli_cpu, py_cpu)
    print("fronts bit-identical in every run" if same else "the fronts differ")
    if args.busy:
        scenario = arena.load_scenario(args.scenario)
        environment = arena.build_environment(scenario)
        alone, beside = [], []
        for _ in range(args.runs):
            alone.append(thread_cpu(scenario, environment, args.seed, False))
            beside.append(thread_cpu(scenario, environment, args.seed, True))
        print(f"plan() in a thread, its CPU time: alone {statistics.median(alone):.3f} s, beside a busy Python "
              f"thread {statistics.median(beside):.3f} s")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
