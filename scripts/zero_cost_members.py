#!/usr/bin/env python3
"""The safe end of a risk sweep: at one risk level, how many selections cost zero safety, and how long the
fronts' fastest zero-cost members take.

usage: scripts/zero_cost_members.py RUNS.jsonl [RISK [LEVEL]]

RUNS.jsonl is a sweep's records (`arena study risks ... --out DIR` writes DIR/runs.jsonl; risk_campaign.sh's
OUT/<scenario>/risks-shared-base/runs.jsonl). RISK defaults to wind, LEVEL to 1. Python 3 standard library only.
"""
import json
import statistics
import sys

if len(sys.argv) < 2:
    sys.exit(__doc__)
risk = sys.argv[2] if len(sys.argv) > 2 else 'wind'
level = float(sys.argv[3]) if len(sys.argv) > 3 else 1.0
selections, fastest_zero = [], []
for line in open(sys.argv[1]):
    r = json.loads(line)
    if r['risk'] != risk or abs(r['level'] - level) > 1e-9 or r['selected'] < 0:
        continue
    columns = r['front_columns']
    safety, duration = columns.index('safety'), columns.index('duration_s')
    selections.append(r['front'][r['selected']][safety] == 0.0)
    zero = [m[duration] for m in r['front'] if m[safety] == 0.0]
    if zero:
        fastest_zero.append(min(zero))
print(f'{risk} = {level:g}: {sum(selections)} of {len(selections)} selections cost zero safety; '
      f'{len(fastest_zero)} fronts have zero-cost members, their fastest taking '
      + (f'{min(fastest_zero):.1f}-{max(fastest_zero):.1f} s (median {statistics.median(fastest_zero):.1f} s)'
         if fastest_zero else 'nothing'))
