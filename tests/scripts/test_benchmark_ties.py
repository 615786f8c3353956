"""scripts/benchmark_ties.py on runs whose near-ties are known by construction (python3 -m unittest)."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

SCRIPT = os.path.join(os.path.dirname(__file__), '..', '..', 'scripts', 'benchmark_ties.py')
COLUMNS = ['time', 'safety', 'energy', 'duration_s', 'energy_J', 'length_m', 'mean_clearance_m', 'min_clearance_m']


def run(objective, key, time, energy, duration, energy_j, clearance, status='ok'):
    member = [time, 0.5, energy, duration, energy_j, 80.0, clearance, 0.4]
    return {'objective': objective, 'key': key, 'status': status, 'front_columns': COLUMNS,
            'front': [member] if status == 'ok' else []}


class BenchmarkTies(unittest.TestCase):
    def table(self, runs, *options):
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, 'runs.jsonl')
            with open(path, 'w') as f:
                f.writelines(json.dumps(r) + '\n' for r in runs)
            out = subprocess.run([sys.executable, SCRIPT, *options, 'S=' + path], capture_output=True, text=True)
        self.assertEqual(out.returncode, 0, out.stderr)
        return out.stdout.splitlines()[2:]

    def test_near_ties_and_their_spread(self):
        runs = [
            run('time', 'time/run=0', 10.00, 1000, 10.5, 1000, 2.00),
            run('time', 'time/run=1', 10.01, 995, 10.2, 990, 2.50),   # 0.1 % above the best: a near-tie
            run('time', 'time/run=2', 10.10, 980, 10.1, 970, 1.00),   # 1 % above: not one
            run('time', 's10/time/run=0', 10.00, 1000, 10.5, 1000, 2.00),  # the same run again: counted once
            run('time', 'time/run=3', 0, 0, 0, 0, 0, status='no_feasible_trajectory'),  # no front: ignored
            run('energy', 'energy/run=0', 11.0, 1000, 11.2, 1010, 3.00),
            run('energy', 'energy/run=1', 11.5, 1001, 11.9, 1020, 3.40),
        ]
        self.assertEqual(self.table(runs), [
            '| S | time | 3 | 2 | 2.00 / 10.5 / 1000 | 2.00 – 2.50 | 10.2 – 10.5 | 990 – 1000 |',
            '| S | energy | 2 | 2 | 3.00 / 11.2 / 1010 | 3.00 – 3.40 | 11.2 – 11.9 | 1010 – 1020 |',
        ])
        # Within 0.05 %, each benchmark's best stands alone.
        self.assertEqual(self.table(runs, '--within', '0.05'), [
            '| S | time | 3 | 1 | 2.00 / 10.5 / 1000 | 2.00 – 2.00 | 10.5 – 10.5 | 1000 – 1000 |',
            '| S | energy | 2 | 1 | 3.00 / 11.2 / 1010 | 3.00 – 3.00 | 11.2 – 11.2 | 1010 – 1010 |',
        ])

    def test_usage(self):
        out = subprocess.run([sys.executable, SCRIPT, 'no-equals-sign'], capture_output=True, text=True)
        self.assertNotEqual(out.returncode, 0)
        self.assertIn('usage: scripts/benchmark_ties.py', out.stderr)


if __name__ == '__main__':
    unittest.main()
