#!/usr/bin/env python3
"""The tables of a study campaign (benchmarks, sensitivity, risk sweeps, plan times) from a study results folder.

usage: scripts/study_tables.py RESULTS_DIR [all]

RESULTS_DIR holds one folder per scenario (powerline, env1..env7) with benchmark/ (the paper's benchmark budget),
benchmark-d5/ (time and energy at δ_rope 5 m), sensitivity/, risks/, final/ and final-paper/ (the merges of
`arena study merge` against all benchmarks and against the paper-budget ones), and time.txt (/usr/bin/time lines).
Prints the tables as Markdown rows, with row keys for the headline figures: tg / eg the fastest / most efficient selected trajectory's gap
to the time / energy benchmark (best over the sensitivity study); tm / em the same for the median front's
fastest / most efficient member; sx the median front's safest member's excess over the safety benchmark; ss the
best selected safety's excess; cd / ce / cc the risk sweeps' coverage of the duration / energy / mean obstacle
distance range; span the span ratios; hv the median hypervolume; nf the plans without a front; tp the time
per plan (wall median / CPU mean). Python 3 standard library only.
"""
import json, re, sys, statistics as st, os
ROOT = sys.argv[1]
SC = ['powerline'] + ['env%d' % i for i in range(1, 8)]
def J(p): return json.load(open(os.path.join(ROOT, p)))
def L(p):
    f = os.path.join(ROOT, p)
    return [json.loads(l) for l in open(f)] if os.path.exists(f) else []
def times(s):
    out = []
    for l in open(os.path.join(ROOT, s, 'time.txt')):
        m = re.match(r'([\d.]+)_wall_([\d.]+)_user_([\d.]+)_sys', l.strip())
        if m: out.append(tuple(float(x) for x in m.groups()))
    return out  # bench, d5, sens, risks
def pct(x): return '–' if x is None else '%.1f %%' % x
def f4(x): return '–' if x is None else '%.4f' % x
def f3(x): return '–' if x is None else '%.3f' % x
mode = sys.argv[2] if len(sys.argv) > 2 else 'all'

print('## What was run')
print('| scenario | bench R (runs) | d5 R (criteria) | sens plans | risk plans | CPU min bench/d5/sens/risks | wall min | CPU per plan s,r | wall median s,r | s per bench run T/S/E (paper) | d5 s per run T/E |')
allcpu = 0; allwall = 0
for s in SC:
    b = L(s + '/benchmark/runs.jsonl'); d5 = L(s + '/benchmark-d5/runs.jsonl')
    sen = L(s + '/sensitivity/runs.jsonl'); rk = L(s + '/risks/runs.jsonl')
    R = max(r['run'] for r in b) + 1
    R5 = max(r['run'] for r in d5) + 1
    objs5 = sorted(set(r['objective'] for r in d5))
    t = times(s)
    cpu = [u + y for (_, u, y) in t]
    allcpu += sum(cpu); allwall += sum(w for (w, _, _) in t)
    sj = J(s + '/final/sensitivity/sensitivity.json'); rj = J(s + '/final/risks/risks.json')
    bp = J(s + '/final-paper/benchmark/benchmark.json')
    b5 = J(s + '/benchmark-d5/benchmark.json') if os.path.exists(os.path.join(ROOT, s, 'benchmark-d5/benchmark.json')) else None
    med = lambda o: bp['objectives'][o]['run_ms']['median'] / 1000
    d5med = {}
    for o in ('time', 'energy'):
        v = [r['total_ms'] for r in d5 if r['objective'] == o]
        d5med[o] = st.median(v) / 1000 if v else None
    print('| %s | %d (%d) | %d (%s) | %d (%d) | %d (%d) | %s | %s | %.2f s, %.2f s | %.2f s, %.2f s | %.0f / %.0f / %.0f | %.0f / %.0f |' % (
        s, R, len(b), R5, ', '.join(objs5), len(sen) // len(set(r['key'].split('/')[0] for r in sen)), len(sen),
        len(rk) // len(set(r['key'].split('/')[0] for r in rk)), len(rk),
        ' / '.join('%.1f' % (c / 60) for c in cpu), ' / '.join('%.1f' % (w / 60) for (w, _, _) in t),
        cpu[2] / len(sen), cpu[3] / len(rk), sj['run_ms']['median'] / 1000, rj['run_ms']['median'] / 1000,
        med('time'), med('safety'), med('energy'), d5med['time'], d5med['energy']))
print('total CPU min %.1f, wall min %.1f' % (allcpu / 60, allwall / 60))
# benchmark runs info
nb = 0; nrej = 0; maxrej = 0; pb = 0; nofeas = []; allrej = []
brt = []
for s in SC:
    b = L(s + '/benchmark/runs.jsonl'); d5 = L(s + '/benchmark-d5/runs.jsonl')
    for r in b + d5:
        nb += 1
        brt.append(r['total_ms'] / 1000)
        if r['rejected_by_dense_check'] > 0: nrej += 1; maxrej = max(maxrej, r['rejected_by_dense_check'])
        if r['status'] != 'ok':
            m = re.search(r'\((\d+) candidates rejected', r['reason'])
            nofeas.append((s, 'd5' if r['budget']['node_spacing'] == 5 else 'paper', r['key'], m.group(1) if m else r['reason']))
    pb += len(b)
print('benchmark runs %d (paper %d), with rejected %d, max rejected %d, run s min %.1f max %.1f' % (nb, pb, nrej, maxrej, min(brt), max(brt)))
print('benchmark runs not ok:')
for x in nofeas: print('  ', x)

print('\n## Headline')
rows = {k: [] for k in ['tg', 'eg', 'tm', 'em', 'sx', 'ss', 'cd', 'ce', 'cc', 'span', 'hv', 'nf', 'tp', 'tp2']}
for s in SC:
    sj = J(s + '/final/sensitivity/sensitivity.json'); rj = J(s + '/final/risks/risks.json')
    o = sj['objectives']; fq = sj['front_quality']
    rows['tg'].append(pct(o['time'].get('best_selected_gap_percent')))
    rows['eg'].append(pct(o['energy'].get('best_selected_gap_percent')))
    rows['tm'].append(pct(fq['gap_percent']['time']['median']))
    rows['em'].append(pct(fq['gap_percent']['energy']['median']))
    rows['sx'].append('%+.4f' % fq['excess']['safety']['median'])
    bs = sj['benchmarks']['objectives']['safety']['value']
    rows['ss'].append('%+.4f (%.3g)' % (o['safety']['best_selected'] - bs, o['safety']['best_selected'] - bs))
    m = rj['metrics']
    rows['cd'].append(pct(m['duration_s']['coverage_percent']))
    rows['ce'].append(pct(m['energy_J']['coverage_percent']))
    rows['cc'].append(pct(m['mean_clearance_m']['coverage_percent']))
    rows['span'].append('%.0f / %.0f / %.0f %%' % (m['duration_s']['span_ratio_percent'], m['energy_J']['span_ratio_percent'], m['mean_clearance_m']['span_ratio_percent']))
    rows['hv'].append(f3(fq['hypervolume']['median']))
    rows['nf'].append('%d of %d' % (sj['runs_without_front'] + rj['runs_without_front'], sj['runs'] + rj['runs']))
    t = times(s); cpu = t[2][1] + t[2][2] + t[3][1] + t[3][2]
    sen = L(s + '/sensitivity/runs.jsonl'); rk = L(s + '/risks/runs.jsonl')
    allms = [r['total_ms'] for r in sen + rk]
    rows['tp'].append('%.2f / %.2f s' % (sj['run_ms']['median'] / 1000, cpu / (sj['runs'] + rj['runs'])))
    rows['tp2'].append('comb-median %.3f sens %.3f risks %.3f' % (st.median(allms) / 1000, sj['run_ms']['median'] / 1000, rj['run_ms']['median'] / 1000))
for k, v in rows.items(): print('| %s | %s |' % (k, ' | '.join(v)))

def benchtable(sub):
    print('| scenario | runs (feasible) T/S/E | time benchmark F_Time (s) | median run | safety benchmark | its duration (s) | its F_Time (s) | energy benchmark F_Energy (J) | median run |')
    print('|---|---|---|---|---|---|---|---|---|')
    for s in SC:
        bj = J(s + '/%s/benchmark/benchmark.json' % sub)
        ob = bj['objectives'] if 'objectives' in bj else bj['benchmarks']['objectives']
        def v(o, k):
            x = ob[o]
            if not x.get('feasible_runs'): return '–'
            return x
        T, S, E = ob['time'], ob['safety'], ob['energy']
        def val(x, fmt):
            return fmt % x['value'] if x.get('feasible_runs') else '–'
        def medv(x, fmt):
            return fmt % x['values']['median'] if x.get('feasible_runs') else '–'
        print('| %s | %d (%d) / %d (%d) / %d (%d) | %s | %s | %s | %s | %s | %s | %s |' % (
            s, T['runs'], T['feasible_runs'], S['runs'], S['feasible_runs'], E['runs'], E['feasible_runs'],
            val(T, '%.2f'), medv(T, '%.2f'), val(S, '%.4f'),
            '%.1f' % S['best']['duration_s'] if S.get('feasible_runs') else '–',
            '%.2f' % S['best']['time'] if S.get('feasible_runs') else '–',
            val(E, '%.0f'), medv(E, '%.0f')))
print('\n## Benchmarks paper budget')
benchtable('final-paper')
print('\n## Benchmarks both')
benchtable('final')
# ratios
for s in SC:
    bp = J(s + '/final-paper/benchmark/benchmark.json'); bf = J(s + '/final/benchmark/benchmark.json')
    op = bp.get('objectives') or bp['benchmarks']['objectives']; of = bf.get('objectives') or bf['benchmarks']['objectives']
    r = []
    for o in ('time', 'energy'):
        if op[o].get('feasible_runs'): r.append('%s med/best %.2f' % (o, op[o]['values']['median'] / op[o]['value']))
        pv = op[o]['value'] if op[o].get('feasible_runs') else None
        fv = of[o]['value'] if of[o].get('feasible_runs') else None
        r.append('%s d5better=%s' % (o, fv is not None and (pv is None or fv < pv - 1e-9)))
    S = of['safety']; T = of['time']
    r.append('safety dur %.1f vs time-bench dur %s' % (S['best']['duration_s'] if S.get('feasible_runs') else -1, '%.1f' % T['best']['duration_s'] if T.get('feasible_runs') else '-'))
    print(s, '; '.join(r))

def senstable(sub):
    print('| scenario | plans (no front) | best selected time: gap | best selected energy: gap | fastest member: gap best / median front | most efficient member: gap best / median | safest member: excess median (worst) | safest selected: best | hypervolume median (best) | outliers > 3σ T/S/E |')
    print('|---|---|---|---|---|---|---|---|---|---|')
    for s in SC:
        sj = J(s + '/%s/sensitivity/sensitivity.json' % sub)
        o = sj['objectives']; fq = sj.get('front_quality')
        if fq is None:
            print('| %s | %d (%d) | – | – | – / – | – / – | – (–) | %.4f | – (–) | %d/%d/%d |' % (s, sj['runs'], sj['runs_without_front'], o['safety']['best_selected'],
              len(o['time'].get('outliers_3_sigma', [])), len(o['safety'].get('outliers_3_sigma', [])), len(o['energy'].get('outliers_3_sigma', []))))
            continue
        g = fq['gap_percent']; ex = fq['excess']['safety']; hv = fq['hypervolume']
        print('| %s | %d (%d) | %s | %s | %s / %s | %s / %s | %s (%s) | %.4f | %s (%s) | %d/%d/%d |' % (
            s, sj['runs'], sj['runs_without_front'], pct(o['time'].get('best_selected_gap_percent')), pct(o['energy'].get('best_selected_gap_percent')),
            pct(g['time']['min']), pct(g['time']['median']), pct(g['energy']['min']), pct(g['energy']['median']),
            f4(ex['median']), f4(ex['max']), o['safety']['best_selected'], f3(hv['median']), f3(hv['max']),
            len(o['time'].get('outliers_3_sigma', [])), len(o['safety'].get('outliers_3_sigma', [])), len(o['energy'].get('outliers_3_sigma', []))))
print('\n## Sensitivity final'); senstable('final')
print('\n## Sensitivity final-paper'); senstable('final-paper')
print('\n## Risks')
print('| scenario | plans (no front) | mean obstacle distance: coverage (span ratio) | duration | energy | benchmark ranges: distance (m) / duration (s) |')
print('|---|---|---|---|---|---|')
for s in SC:
    rj = J(s + '/final/risks/risks.json'); m = rj['metrics']
    c = lambda k: '%.1f %% (%.1f %%)' % (m[k]['coverage_percent'], m[k]['span_ratio_percent'])
    print('| %s | %d (%d) | %s | %s | %s | %.2f–%.2f / %.1f–%.1f |' % (s, rj['runs'], rj['runs_without_front'], c('mean_clearance_m'), c('duration_s'), c('energy_J'),
          *m['mean_clearance_m']['benchmark_range'], *m['duration_s']['benchmark_range']))
for s in SC:
    rj = J(s + '/final/risks/risks.json'); m = rj['metrics']
    print(s, {k: ('sel %.2f-%.2f' % tuple(m[k]['selected_span']), 'bench %.2f-%.2f' % tuple(m[k]['benchmark_range'])) for k in m})
