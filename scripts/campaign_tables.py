#!/usr/bin/env python3
"""Two campaigns of scripts/risk_campaign.sh side by side: the sensitivity studies' gaps and the shared-front
risk sweeps' coverage, with how far each end of each benchmark range is missed.

usage: scripts/campaign_tables.py OLD NEW

OLD and NEW hold one folder per scenario (powerline, env1..env7) with sensitivity/sensitivity.md and
risks-shared-base/risks.md, as risk_campaign.sh (or `arena study merge` against other benchmarks) writes them and
docs/data/campaign/ keeps them. Prints two Markdown
tables; in the first, OLD's values are in brackets. In the second, "low −x" is the share of the benchmark range
(in %) below the lowest selected value, "high −x" the share above the highest. Python 3 standard library only.
"""
import os
import re
import sys

SCENARIOS = ['powerline', 'env1', 'env2', 'env3', 'env4', 'env5', 'env6', 'env7']


def sensitivity(folder, scenario):
    text = open(os.path.join(folder, scenario, 'sensitivity', 'sensitivity.md')).read()

    def cells(label):
        m = re.search(r'\| ' + re.escape(label) + r' \| ([^|]+) \| ([^|]+) \| ([^|]+) \|', text)
        return [x.strip() for x in m.groups()]

    time_gap = re.search(r'\| time F_Time \(s\) \| [^|]+ \| ([^|]+) \|', text).group(1).strip()
    energy_gap = re.search(r'\| energy F_Energy \(J\) \| [^|]+ \| ([^|]+) \|', text).group(1).strip()
    fastest = cells('fastest: gap to the time benchmark')
    efficient = cells('most efficient: gap to the energy benchmark')
    safest = cells('safest: excess over the safety benchmark (absolute)')
    return time_gap, energy_gap, fastest[0], efficient[0], fastest[2], safest[0]


def coverage(folder, scenario):
    rows = {}
    for line in open(os.path.join(folder, scenario, 'risks-shared-base', 'risks.md')):
        m = re.match(r'\| (mean obstacle distance|duration|energy) \([^)]*\) \| ([\d.]+) – ([\d.]+) \| '
                     r'([\d.]+) – ([\d.]+) \| ([\d.]+) % \| ([\d.]+) % \|', line)
        if m:
            rows[m.group(1)] = [float(x) for x in m.groups()[1:]]
    out = []
    for metric in ('mean obstacle distance', 'duration', 'energy'):
        low, high, b_low, b_high, covered, _ = rows[metric]
        width = b_high - b_low
        out.append(f'{covered:.1f} % (low −{100 * max(0, low - b_low) / width:.1f}, '
                   f'high −{100 * max(0, b_high - high) / width:.1f})')
    return ' / '.join(out)


old, new = sys.argv[1:3] if len(sys.argv) == 3 else sys.exit(__doc__)
print('| scenario | fastest selected: gap | most efficient selected: gap | median front: fastest / most efficient '
      "member's gap | worst front: fastest member's gap | median front: safest member's excess |")
print('|---|---|---|---|---|---|')
for s in SCENARIOS:
    a, b = sensitivity(old, s), sensitivity(new, s)
    print(f'| {s} | {b[0]} ({a[0]}) | {b[1]} ({a[1]}) | {b[2]} / {b[3]} ({a[2]} / {a[3]}) | {b[4]} ({a[4]}) | '
          f'{b[5]} ({a[5]}) |')
print()
print('| scenario | OLD: distance / duration / energy | NEW: distance / duration / energy |')
print('|---|---|---|')
for s in SCENARIOS:
    print(f'| {s} | {coverage(old, s)} | {coverage(new, s)} |')
