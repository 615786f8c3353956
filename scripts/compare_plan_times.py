#!/usr/bin/env python3
"""Compare two runs of the same study plans (same seeds) by front and by time, e.g. two builds of the planner on
the same scenarios.

usage: scripts/compare_plan_times.py RESULTS_A RESULTS_B SCENARIO...

Each RESULTS/SCENARIO folder holds sensitivity/runs.jsonl and risks/runs.jsonl (`arena study sensitivity|risks
--out RESULTS/SCENARIO/sensitivity|risks`). Prints one Markdown row per scenario, A -> B, over the plans both
runs hold: fronts bit-identical, plans above 1 s (total_ms), the slowest plan, mean / median total_ms, the
median of the fronts' fastest members, dense-check rejections and plans without a front in B. Python 3
standard library only.
"""
import json, os, statistics, sys

if len(sys.argv) < 4:
    sys.exit(__doc__)


def plans(root, scenario):
    out = {}
    for kind in ('sensitivity', 'risks'):
        for line in open(os.path.join(root, scenario, kind, 'runs.jsonl')):
            r = json.loads(line)
            out[(kind, r['key'])] = r
    return out


def fastest(r):
    column = r['front_columns'].index('time')
    return min(x[column] for x in r['front'])


print('| | fronts bit-identical | plans > 1 s | slowest plan | mean / median total_ms | median fastest member '
      '| rejected, no front |')
print('|---|---|---|---|---|---|---|')
for scenario in sys.argv[3:]:
    a, b = plans(sys.argv[1], scenario), plans(sys.argv[2], scenario)
    keys = sorted(set(a) & set(b))
    ta = [a[k]['total_ms'] for k in keys]
    tb = [b[k]['total_ms'] for k in keys]
    same = sum(a[k]['front'] == b[k]['front'] for k in keys)
    fa = [fastest(a[k]) for k in keys if a[k]['front']]
    fb = [fastest(b[k]) for k in keys if b[k]['front']]
    rejected = sum(b[k]['rejected_by_dense_check'] for k in keys)
    no_front = sum(not b[k]['front'] for k in keys)
    print(f"| {scenario} | {same} of {len(keys)} | {sum(t > 1000 for t in ta)} → {sum(t > 1000 for t in tb)} "
          f"| {max(ta) / 1000:.2f} → {max(tb) / 1000:.2f} s "
          f"| {statistics.mean(ta):.0f} → {statistics.mean(tb):.0f} / {statistics.median(ta):.0f} → "
          f"{statistics.median(tb):.0f} ms | {statistics.median(fa):.3f} → {statistics.median(fb):.3f} s "
          f"| {rejected}, {no_front} |")
