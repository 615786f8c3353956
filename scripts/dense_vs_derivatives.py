#!/usr/bin/env python3
"""Compare each front member's dense-check acceleration maximum (result.json's metrics.max_accel_mps2) with the one
`arena check` computes from the curve's own derivatives, over many result files.

usage: scripts/dense_vs_derivatives.py ARENA RESULT.json [RESULT.json ...]

Prints the members compared (those whose dense maximum is at least 0.7 a_max, where the planner locates peaks
precisely), the largest amount by which the derivatives' maximum exceeds the dense one, relative to a_max
(`arena check` prints it to 9 decimals), and how many members exceed a_max by the derivatives.
"""
import json, re, subprocess, sys

if len(sys.argv) < 3:
    sys.exit(__doc__)
arena, files = sys.argv[1], sys.argv[2:]
compared = above = 0
worst = 0.0
for path in files:
    result = json.load(open(path))
    a_max = result['parameters']['limits']['max_acceleration']
    out = subprocess.run([arena, 'check', path], capture_output=True, text=True).stdout
    ratios = [float(x) for x in re.findall(r'\(([\d.]+) from the curve', out)]
    if len(ratios) != len(result['pareto']):
        sys.exit(f'{path}: arena check printed {len(ratios)} trajectories, the file has {len(result["pareto"])}')
    for member, derivatives in zip(result['pareto'], ratios):
        dense = member['metrics']['max_accel_mps2'] / a_max
        above += derivatives > 1.0
        if dense >= 0.7:
            compared += 1
            worst = max(worst, derivatives - dense)
print(f'{len(files)} results, {compared} members from 0.7 a_max up: the derivatives exceed the dense maximum by at '
      f'most {worst:.2g} a_max; {above} members above a_max by the derivatives')
