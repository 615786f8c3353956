#!/usr/bin/env python3
"""Set every field of a scenario in turn to bad values and plan it; report what breaks the bad-input rule.

usage: scripts/fuzz_scenario_fields.py ARENA SCENARIO.yaml [--vehicle] [TOP_KEY ...]

The scenario gets every optional planner and limits key at its documented default (docs/scenario-schema.md),
a zone written with `rotation`, and a short budget (3 generations of 8). With --vehicle the vehicle is the inline
profile of share/vehicles/zeng2019_synthetic.yaml (speed-dependent, 3 cruise speeds) instead of `limits`. TOP_KEY
restricts the fuzzing to those top-level keys (e.g. planner vehicle). Each leaf takes in turn: a string, -1, 0,
NaN, -inf, 1e300, a list, a mapping, null, true, 1.5, 123456789, -0.0 and 1e-300. Printed: the number of plans,
then one line per case that exits other than 0, 2 or 3 (a crash), exits 2 with other than one line naming the
file and the key, runs over 60 s, or exits 3 (a result with a reason: listed for reading, not a failure).
docs/RESULTS.md ("Bad input") runs it on examples/env7/scenario.yaml, without and with --vehicle vehicle
(1,063 and 476 plans).
"""
import copy, json, os, subprocess, sys, tempfile

import yaml

args = [a for a in sys.argv[1:] if a != '--vehicle']
if len(args) < 2:
    sys.exit(__doc__)
arena, scenario, only = args[0], args[1], args[2:]
root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
base = yaml.safe_load(open(scenario))
base['map']['file'] = os.path.join(os.path.dirname(os.path.abspath(scenario)), base['map']['file'])
base['limits'] = {'max_speed': 2.0, 'max_acceleration': 2.2, 'min_speed': 0.1}
base.setdefault('objectives', {})['zone_aggregation'] = 'nearest'
if len(base.get('zones', [])) > 1:
    z = base['zones'][1]
    base['zones'][1] = {'label': z['label'], 'center': z['center'], 'half_extents': z['half_extents'],
                        'rotation': [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}
base['planner'].update(dict(
    position_sigma=15.0, speed_sigma=1.0, seed_speed_levels=4, seed_speed_generation=10, seed_clearing_rounds=8,
    seed_clearing_step=0.25, seed_other_ropes=1, seed_other_rope_levels=3, seed_other_rope_step=1.0,
    refinement_offspring=4, refinement_start=0.25, weight_bounds=[0.5, 2.0], crossover_probability=0.95,
    crossover_distribution=10, mutation_probability=0.01, mutation_distribution=50, optimizer='nsga2',
    constraint_handling='constrained_domination', seeding_time_limit=2.0, rrt_attempts=16, rope_candidates=2,
    lattice_spacing=1.5, time_limit=0, threads=1, dense_samples=2000, generations=3, population=8))
base['base_coefficients'] = {'time': 0.3, 'safety': 0.3, 'energy': 0.4}
if '--vehicle' in sys.argv:
    base['vehicle'] = yaml.safe_load(open(os.path.join(root, 'share/vehicles/zeng2019_synthetic.yaml')))
    base['vehicle']['speed_dependent']['cruise'] = base['vehicle']['speed_dependent']['cruise'][:3]
    del base['limits']

BAD = ['abc', -1, 0, float('nan'), float('-inf'), 1e300, [1, 2], {'a': 1}, None, True, 1.5, 123456789, -0.0, 1e-300]


def leaves(d, path=()):
    if isinstance(d, dict):
        for k, v in d.items():
            yield from leaves(v, path + (k,))
    elif isinstance(d, list) and d and isinstance(d[0], (dict, list)):
        for i, v in enumerate(d):
            yield from leaves(v, path + (i,))
    else:
        yield path


work = tempfile.mkdtemp(prefix='fuzz-scenario-')
case, out = os.path.join(work, 'case.yaml'), os.path.join(work, 'out')
runs, found = 0, []
for path in leaves(base):
    if only and path[0] not in only:
        continue
    for value in BAD:
        doc = copy.deepcopy(base)
        node = doc
        for key in path[:-1]:
            node = node[key]
        node[path[-1]] = value
        yaml.safe_dump(doc, open(case, 'w'))
        try:
            r = subprocess.run([arena, 'plan', case, '--out', out, '-q', '--no-report'], capture_output=True,
                               text=True, timeout=60)
        except subprocess.TimeoutExpired:
            found.append((path, value, 'over 60 s', ''))
            continue
        runs += 1
        name = str(path[-1]) if not isinstance(path[-1], int) else str(path[-2])
        if r.returncode not in (0, 2, 3):
            found.append((path, value, f'exit {r.returncode}', (r.stdout + r.stderr)[-300:]))
        elif r.returncode == 2:
            lines = r.stderr.strip().splitlines()
            if len(lines) != 1 or 'case.yaml' not in lines[0] or name not in lines[0]:
                found.append((path, value, 'message', r.stderr.strip()[:300]))
        elif r.returncode == 3:
            result = json.load(open(os.path.join(out, 'result.json')))
            found.append((path, value, 'exit 3, ' + result['status'], result['reason'][:200]))
print(runs, 'plans')
for f in found:
    print(f)
