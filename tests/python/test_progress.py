"""The progress callback, stopping a plan from it, Ctrl-C, and plans in several Python threads at once."""

import json
import os
import signal
import threading
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

import arena


def short(example, generations):
    scenario = example.copy()
    scenario.planner.generations = generations
    return scenario


def test_progress_is_called_every_twentieth_of_the_generations(example, environment):
    calls = []
    result = arena.plan(short(example, 200), environment=environment,
                        progress=lambda generation, best: calls.append((generation, best)))
    assert [g for g, _ in calls] == list(range(10, 201, 10))
    for _, best in calls:
        time, safety, energy = best
        assert time > 0 and safety >= 0 and energy > 0
    # The best feasible time of the last population is no worse than the front's fastest member.
    assert calls[-1][1][0] <= result.objectives[:, 0].min()
    # Returning None (or True) goes on to the end.
    assert result.status == "ok" and result.generations_run == 200


def test_progress_returning_false_stops_the_plan_with_the_front_so_far(example, environment):
    seen = []

    def progress(generation, best):
        seen.append(generation)
        return generation < 30

    result = arena.plan(short(example, 200), environment=environment, progress=progress)
    assert seen == [10, 20, 30]
    assert result.status == "time_limit"
    assert result.reason == "stopped on request after 30 of 200 generations"
    assert result.generations_run == 30 and len(result.front) > 0
    # The front so far is the front of a plan of 30 generations.
    thirty = arena.plan(short(example, 200), environment=environment, progress=lambda g, b: g < 30)
    np.testing.assert_array_equal(result.objectives, thirty.objectives)


def test_an_exception_in_progress_stops_the_plan_and_is_raised(example, environment):
    def progress(generation, best):
        if generation == 20:
            raise ZeroDivisionError("from progress")

    with pytest.raises(ZeroDivisionError, match="from progress") as raised:
        arena.plan(short(example, 200), environment=environment, progress=progress)
    assert raised.value.result.status == "time_limit"
    assert raised.value.result.generations_run == 20


def test_progress_must_be_callable(example, environment):
    with pytest.raises(TypeError, match="progress: expected a callable"):
        arena.plan(short(example, 10), environment=environment, progress=3)


def test_ctrl_c_in_progress_raises_keyboard_interrupt_with_the_front_so_far(example, environment):
    def progress(generation, best):
        if generation == 40:
            signal.raise_signal(signal.SIGINT)

    with pytest.raises(KeyboardInterrupt) as raised:
        arena.plan(short(example, 200), environment=environment, progress=progress)
    result = raised.value.result
    assert result.status == "time_limit" and result.reason.startswith("stopped on request after 40 of 200")
    assert len(result.front) > 0


def test_ctrl_c_while_the_planner_runs_stops_it(example, environment):
    # No progress callback: the planner looks at Python's signals after every generation. 200000 generations
    # would take minutes; the signal comes after a second.
    timer = threading.Timer(1.0, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt) as raised:
            arena.plan(short(example, 200000), environment=environment)
    finally:
        timer.cancel()
    result = raised.value.result
    assert result.status == "time_limit"
    assert 0 < result.generations_run < 200000 and len(result.front) > 0


def test_python_threads_plan_at_once_with_the_same_fronts(example, environment):
    scenario = short(example, 150)
    alone = arena.plan(scenario, seed=5, environment=environment)
    # Four plans at once, two of them building their own environment, two with two threads each.
    jobs = [dict(environment=environment), dict(), dict(environment=environment, threads=2), dict(threads=2)]
    with ThreadPoolExecutor(max_workers=len(jobs)) as pool:
        results = list(pool.map(lambda kw: arena.plan(scenario, seed=5, **kw), jobs))
    for r in results:
        assert r.status == "ok"
        np.testing.assert_array_equal(r.objectives, alone.objectives)
        assert json.loads(r.to_json())["pareto"] == json.loads(alone.to_json())["pareto"]


def test_the_planner_releases_the_gil(example, environment):
    # While a plan runs in a thread, this thread runs Python. The progress callback notes this thread's counter as
    # it starts and as it ends: had the planner held the GIL between two calls, the counter could not have moved
    # from the end of one call to the start of the next.
    counter = [0]
    starts, ends = [], []
    done = threading.Event()

    def progress(generation, best):
        starts.append(counter[0])
        ends.append(counter[0])

    def plan():
        try:
            arena.plan(short(example, 400), environment=environment, progress=progress)
        finally:
            done.set()

    worker = threading.Thread(target=plan)
    worker.start()
    while not done.is_set():
        counter[0] += 1
    worker.join()
    assert len(starts) == 20
    moved = sum(start > end for end, start in zip(ends, starts[1:]))
    assert moved >= 1, (starts, ends)
