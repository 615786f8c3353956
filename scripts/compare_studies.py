#!/usr/bin/env python3
"""Compare two study runs of the same plans (same seeds), e.g. a planner setting's A/B over whole studies.

usage: scripts/compare_studies.py RESULTS_A RESULTS_B

Each RESULTS folder holds one folder per scenario (powerline, env1..env7) with sensitivity/runs.jsonl,
risks/runs.jsonl and final/sensitivity/sensitivity.json (`arena study merge` of the sensitivity runs against the
benchmarks). Prints one Markdown row per scenario, A -> B: plans whose front differs, the best selected time / energy gap, the median
front's fastest-member gap and safest-member excess, sensitivity fronts with a zero-cost member, plans without a
front. Python 3 standard library only.
"""
import json, os, sys

if len(sys.argv) != 3:
    sys.exit(__doc__)


def lines(path):
    return [json.loads(l) for l in open(path)]


def summary(root, scenario):
    base = os.path.join(root, scenario)
    sj = json.load(open(os.path.join(base, 'final', 'sensitivity', 'sensitivity.json')))
    sensitivity = lines(os.path.join(base, 'sensitivity', 'runs.jsonl'))
    risks = lines(os.path.join(base, 'risks', 'runs.jsonl'))
    zero_cost = sum(1 for r in sensitivity
                    if r['front'] and min(x[r['front_columns'].index('safety')] for x in r['front']) == 0)
    return {
        'fronts': {r['study'] + r['key']: r['front'] for r in sensitivity + risks},
        'gaps': (sj['objectives']['time']['best_selected_gap_percent'],
                 sj['objectives']['energy']['best_selected_gap_percent']),
        'median_gap': sj['front_quality']['gap_percent']['time']['median'],
        'median_excess': sj['front_quality']['excess']['safety']['median'],
        'zero_cost': zero_cost, 'sensitivity': len(sensitivity), 'plans': len(sensitivity) + len(risks),
        'no_front': sum(not r['front'] for r in sensitivity + risks),
    }


print('| scenario | plans changed | best selected time / energy gap | median front: fastest member\'s gap | '
      'median front: safest member\'s excess | sensitivity fronts with a zero-cost member | plans without a front |')
print('|---|---|---|---|---|---|---|')
for s in ['powerline'] + ['env%d' % i for i in range(1, 8)]:
    a, b = summary(sys.argv[1], s), summary(sys.argv[2], s)
    changed = sum(1 for k, front in a['fronts'].items() if b['fronts'].get(k) != front)
    print('| %s | %d of %d | %.2f / %.2f → %.2f / %.2f %% | %.1f → %.1f %% | %+.2f → %+.2f | %d → %d of %d | %d → %d |' % (
        s, changed, a['plans'], *a['gaps'], *b['gaps'], a['median_gap'], b['median_gap'], a['median_excess'],
        b['median_excess'], a['zero_cost'], b['zero_cost'], a['sensitivity'], a['no_front'], b['no_front']))
