#!/usr/bin/env python3
"""Plan one scenario over seeds 1..N and report the fronts' fastest, most economical and safest members.

usage: scripts/front_extremes.py ARENA SCENARIO.yaml TAG N [planner_key=value ...]

Each planner_key=value overrides the scenario's `planner` block (e.g. seed_speed_levels=0). The plans run two at
a time into $FRONT_EXTREMES_DIR/TAG (default /tmp/front-extremes/TAG). Prints, over the N fronts, the best and the
median of the smallest F_Time and of the smallest F_Energy, the median and the best of the smallest F_Safety, how many
fronts come within 0.0001 of that best and how many reach F_Safety = 0, the median optimisation time, and in how many plans the rope individual collided and
was cleared, with the largest node shift that cleared it (result.json's seed_clearing; docs/seeding.md,
"Clearing the rope").
"""
import json, os, statistics, subprocess, sys
from concurrent.futures import ThreadPoolExecutor

import yaml

if len(sys.argv) < 5:
    sys.exit(__doc__)
arena, scenario, tag, count = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
overrides = dict(a.split('=', 1) for a in sys.argv[5:])
doc = yaml.safe_load(open(scenario))
doc['map']['file'] = os.path.join(os.path.dirname(os.path.abspath(scenario)), doc['map']['file'])
doc.setdefault('planner', {})
for key, value in overrides.items():
    doc['planner'][key] = yaml.safe_load(value)
out = os.path.join(os.environ.get('FRONT_EXTREMES_DIR', '/tmp/front-extremes'), tag)
os.makedirs(out, exist_ok=True)
path = os.path.join(out, 'scenario.yaml')
yaml.safe_dump(doc, open(path, 'w'))


def plan(seed):
    folder = os.path.join(out, f's{seed}')
    subprocess.run([arena, 'plan', path, '--seed', str(seed), '--out', folder, '-q', '--no-report'], capture_output=True)
    try:
        result = json.load(open(os.path.join(folder, 'result.json')))
    except (OSError, ValueError):
        return None
    if not result['pareto']:
        return None
    objectives = [p['objectives'] for p in result['pareto']]
    clearing = result.get('seed_clearing', {'rounds': 0, 'collision_free': True})
    return (min(o['time'] for o in objectives), min(o['energy'] for o in objectives),
            result['timing_ms']['optimisation'], min(o['safety'] for o in objectives),
            clearing['rounds'] > 0, clearing['collision_free'], clearing.get('max_shift_m', 0.0))


with ThreadPoolExecutor(2) as pool:
    fronts = [f for f in pool.map(plan, range(1, count + 1)) if f]
if not fronts:
    sys.exit(f'{tag}: no front in {count} plans')
times, energies = sorted(f[0] for f in fronts), sorted(f[1] for f in fronts)
safest = sorted(f[3] for f in fronts)
print(f'{tag}: {len(fronts)}/{count} fronts; fastest member: best {times[0]:.2f} s, median {statistics.median(times):.2f} s; '
      f'most economical: best {energies[0]:.0f} J, median {statistics.median(energies):.0f} J; '
      f'safest: median {statistics.median(safest):.4f}, best {safest[0]:.4f}, {sum(s <= safest[0] + 1e-4 for s in safest)} within 0.0001 of it, {sum(s == 0 for s in safest)} at 0; '
      f'optimisation {statistics.median(f[2] for f in fronts):.0f} ms (median); '
      f'rope individual collided in {sum(f[4] for f in fronts)}, left colliding in {sum(not f[5] for f in fronts)}'
      + (f'; largest node shift to clear it: median {statistics.median(shifts):.2f} m, max {max(shifts):.2f} m'
         if (shifts := [f[6] for f in fronts if f[4] and f[5]]) else ''))
