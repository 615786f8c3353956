#!/usr/bin/env python3
"""How incidental a benchmark range's ends are: for each single-objective benchmark, the runs whose objective is
within WITHIN % of the best run's, and the spread of the metrics it does not optimise among them.

usage: scripts/benchmark_ties.py [--within PERCENT] NAME=RUNS.jsonl [NAME=RUNS.jsonl ...]

RUNS.jsonl: benchmark runs (JSON lines of `arena study benchmark`, several sets concatenated, as
docs/data/benchmarks/SCENARIO.jsonl holds them and scripts/coverage_sweep.sh merges them). Runs with the same objective and the same best member are counted once.
Prints a Markdown table, one row per NAME and objective: distinct runs, runs within WITHIN % of the best, the best
run's mean clearance, duration and energy, and their ranges over the near-ties. Python 3 standard library only.
"""
import json
import sys

COST = {'time': 0, 'safety': 1, 'energy': 2}


def main(argv):
    within = 0.2
    if len(argv) >= 2 and argv[0] == '--within':
        within = float(argv[1])
        argv = argv[2:]
    if not argv or any('=' not in a for a in argv):
        sys.exit(__doc__)
    print(f'| scenario | benchmark | distinct runs | within {within:g} % of the best | best run: mean clearance (m) / '
          'duration (s) / energy (J) | near-ties: mean clearance (m) | near-ties: duration (s) | near-ties: energy (J) |')
    print('|---|---|---|---|---|---|---|---|')
    for arg in argv:
        name, path = arg.split('=', 1)
        runs = {}
        with open(path) as f:
            for line in f:
                r = json.loads(line)
                if r.get('front'):
                    runs[(r['objective'], tuple(r['front'][0]))] = r
        columns = next(iter(runs.values()))['front_columns']
        at = {c: columns.index(c) for c in ('mean_clearance_m', 'duration_s', 'energy_J')}
        for objective in ('time', 'energy'):
            members = sorted((r['front'][0] for (o, _), r in runs.items() if o == objective),
                             key=lambda m: m[COST[objective]])
            if not members:
                continue
            best = members[0]
            ties = [m for m in members if m[COST[objective]] <= best[COST[objective]] * (1 + within / 100)]

            def span(column, digits):
                values = [m[at[column]] for m in ties]
                return f'{min(values):.{digits}f} – {max(values):.{digits}f}'

            print(f'| {name} | {objective} | {len(members)} | {len(ties)} | {best[at["mean_clearance_m"]]:.2f} / '
                  f'{best[at["duration_s"]]:.1f} / {best[at["energy_J"]]:.0f} | {span("mean_clearance_m", 2)} | '
                  f'{span("duration_s", 1)} | {span("energy_J", 0)} |')


if __name__ == '__main__':
    main(sys.argv[1:])
