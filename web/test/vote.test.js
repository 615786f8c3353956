// The page's selections against the C++ ones: tests/data/vote_vectors.json (written by the C++ paper vote,
// "cases", and arena selection, "arena_cases"; checked by tests/report/test_vote_vectors.cpp too) must come
// out identical, bit for bit, here.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import {
  coefficientsFromRisks, objectiveRanks, vote, arenaCoefficients, normalisedCosts, lexicographicCosts, arenaVote,
  selectMember, selectionCoefficients, parseSelection, ARENA_RISK_GAIN,
} from '../src/vote.js';

const vectors = JSON.parse(readFileSync(new URL('../../tests/data/vote_vectors.json', import.meta.url), 'utf8'));

test('the shared file has at least 100 cases, with ties and every front size from 1', () => {
  assert.ok(vectors.cases.length >= 100);
  assert.ok(vectors.cases.some((c) => c.front.length === 1));
  assert.ok(vectors.cases.some((c) => c.scores.filter((s) => s === c.scores[c.selected]).length > 1), 'a tie in R_final');
  assert.ok(vectors.cases.some((c) => new Set(c.ranks.time).size < c.front.length), 'shared ranks');
});

test('coefficients, ranks, scores and selection equal the C++ values exactly', () => {
  vectors.cases.forEach((c, n) => {
    const k = coefficientsFromRisks(c.risks, c.base_coefficients);
    assert.deepEqual(k, c.coefficients, `case ${n}: coefficients`);
    const r = vote(c.front, k);
    assert.deepEqual(r.ranks, [c.ranks.time, c.ranks.safety, c.ranks.energy], `case ${n}: ranks`);
    assert.deepEqual(r.scores, c.scores, `case ${n}: scores`);
    assert.equal(r.index, c.selected, `case ${n}: selected`);
  });
});

test('hand-worked vote (tests/select/test_vote.cpp): scores 2.3, 2.0, 1.7, the third trajectory wins', () => {
  const front = [[10, 0.9, 500], [14, 0.2, 700], [12, 0.5, 450]];
  // ranks: time 1, 3, 2; safety 3, 1, 2; energy 2, 3, 1
  assert.equal(vote(front, { time: 1, safety: 0, energy: 0 }).index, 0);
  assert.equal(vote(front, { time: 0, safety: 1, energy: 0 }).index, 1);
  assert.equal(vote(front, { time: 0, safety: 0, energy: 1 }).index, 2);
  const r = vote(front, { time: 0.2, safety: 0.5, energy: 0.3 });
  assert.deepEqual(r.ranks, [[1, 3, 2], [3, 1, 2], [2, 3, 1]]);
  r.scores.forEach((s, i) => assert.ok(Math.abs(s - [2.3, 2.0, 1.7][i]) < 1e-15, `score ${i} = ${s}`));
  assert.equal(r.index, 2);
});

test('battery risk 1 with equal bases: k = (4/7, 0, 3/7)', () => {
  // s = -1: k_S0 (1 + s) = 0, k_T0 (1 - s) = 2/3, k_E0 (1 + 0.5) = 0.5; sum 7/6: k = (4/7, 0, 3/7).
  const k = coefficientsFromRisks({ wind: 0, communication: 0, localization: 0, battery: 1 }, { time: 1 / 3, safety: 1 / 3, energy: 1 / 3 });
  assert.ok(Math.abs(k.time - 4 / 7) < 1e-15 && k.safety === 0 && Math.abs(k.energy - 3 / 7) < 1e-15);
});

test('ties: equal values share the smaller rank', () => {
  assert.deepEqual(objectiveRanks([3, 1, 3, 2, 1]), [4, 1, 4, 3, 1]);
});

test('bad risks and vanishing coefficients throw, naming the field', () => {
  const base = { time: 1, safety: 1, energy: 1 };
  assert.throws(() => coefficientsFromRisks({ wind: 1.5, communication: 0, localization: 0, battery: 0 }, base), /risks\.wind/);
  assert.throws(() => coefficientsFromRisks({ wind: 0, communication: NaN, localization: 0, battery: 0 }, base), /risks\.communication/);
  assert.throws(() => coefficientsFromRisks({ wind: 0, communication: 0, localization: 0, battery: 1 }, { time: 0, safety: 1, energy: 0 }),
    /base_coefficients/);
  assert.throws(() => vote([], { time: 1, safety: 0, energy: 0 }), /pareto/);
});

// ------------------------------------------------------------------------------------ arena selection
// A stored member as the selections read it (result.json's pareto entries have the same fields).
const candidate = (m) => ({
  objectives: [m.objectives.time, m.objectives.safety, m.objectives.energy],
  duration_s: m.metrics.duration_s,
  energy_J: m.metrics.energy_J,
  min_clearance_m: m.metrics.min_clearance_m,
  mean_clearance_m: m.metrics.mean_clearance_m,
});

test('the shared file has at least 100 arena cases of every kind', () => {
  const cases = vectors.arena_cases;
  assert.ok(cases.length >= 100);
  for (const kind of ['random', 'quantised', 'min_clearance_ties', 'duration_ties', 'time_energy_together', 'all_equal', 'single', 'risk_extremes'])
    assert.ok(cases.some((c) => c.kind === kind), kind);
  assert.ok(cases.some((c) => c.members.length === 1), 'a single member');
  assert.ok(cases.some((c) => c.scores.filter((s) => s === c.scores[c.selected]).length > 1), 'a tie in the score');
  const mins = (c) => c.members.map((m) => m.metrics.min_clearance_m);
  assert.ok(cases.some((c) => new Set(mins(c)).size < c.members.length), 'shared minimum clearances');
  assert.ok(cases.some((c) => Object.values(c.risks).every((r) => r === 0)), 'all risks 0');
  assert.ok(cases.some((c) => Object.values(c.risks).every((r) => r === 1)), 'all risks 1');
});

test('arena coefficients, costs, scores and selection equal the C++ values exactly', () => {
  vectors.arena_cases.forEach((c, n) => {
    const where = `arena case ${n} (${c.kind})`;
    const k = arenaCoefficients(c.risks, c.base_coefficients);
    assert.deepEqual(k, c.coefficients, `${where}: coefficients`);
    const members = c.members.map(candidate);
    const column = (f) => members.map(f);
    const energy = normalisedCosts(column((m) => m.energy_J), false);
    assert.deepEqual(energy, c.costs.energy, `${where}: energy costs`);
    assert.deepEqual(lexicographicCosts(normalisedCosts(column((m) => m.duration_s), false), energy), c.costs.time, `${where}: time costs`);
    assert.deepEqual(normalisedCosts(column((m) => m.objectives[1]), false), c.costs.safety, `${where}: safety costs`);
    assert.deepEqual(lexicographicCosts(normalisedCosts(column((m) => m.min_clearance_m), true), normalisedCosts(column((m) => m.mean_clearance_m), true)),
      c.costs.clearance, `${where}: clearance costs`);
    const v = arenaVote(members, k);
    assert.deepEqual(v.scores, c.scores, `${where}: scores`);
    assert.equal(v.index, c.selected, `${where}: selected`);
    assert.deepEqual(v.costs, c.costs, `${where}: costs of arenaVote`);
    const s = selectMember('arena', members, c.risks, c.base_coefficients);
    assert.deepEqual([s.index, s.scores, s.coefficients], [c.selected, c.scores, c.coefficients], `${where}: selectMember`);
  });
});

test('the paper cases through the dispatch give the stored answers', () => {
  vectors.cases.forEach((c, n) => {
    const members = c.front.map((row) => ({ objectives: row, duration_s: 0, energy_J: 0, min_clearance_m: 0, mean_clearance_m: 0 }));
    const s = selectMember('paper', members, c.risks, c.base_coefficients);
    assert.deepEqual([s.index, s.scores, s.coefficients], [c.selected, c.scores, c.coefficients], `case ${n}`);
  });
});

test('the result fixture: the page selects what the result records, under its own rule', () => {
  const fixture = JSON.parse(readFileSync(new URL('../../tests/data/report/fixture_result.json', import.meta.url), 'utf8'));
  const method = parseSelection(fixture.selection);
  assert.equal(method, 'arena');
  const s = selectMember(method, fixture.pareto.map(candidate), fixture.risks, fixture.base_coefficients);
  assert.equal(s.index, fixture.selected);
  assert.deepEqual(s.coefficients, fixture.coefficients);
  assert.deepEqual(s.scores, fixture.pareto.map((p) => p.vote_score));
});

test('normalised and lexicographic costs by hand', () => {
  assert.deepEqual(normalisedCosts([3, 1, 2], false), [1, 0, 0.5]);
  assert.deepEqual(normalisedCosts([3, 1, 2], true), [0, 1, 0.5]);
  assert.deepEqual(normalisedCosts([2, 2], false), [0, 0]);
  assert.deepEqual(normalisedCosts([], false), []);
  // gap 0.5 between the distinct primaries 0, 0.5, 1: epsilon 0.25
  assert.deepEqual(lexicographicCosts([0, 1, 0.5, 0], [1, 0, 0, 0]), [0.25, 1, 0.5, 0]);
  // no two distinct primaries: epsilon 1, the secondary alone decides
  assert.deepEqual(lexicographicCosts([0, 0], [1, 0]), [1, 0]);
});

test('the page\'s arena gain is the one the C++ vectors were written with', () => {
  assert.equal(ARENA_RISK_GAIN, vectors.arena_risk_gain);
});

test('arena coefficients by hand: G = 8, wind 1 gives clearance 4 / 5 with equal bases', () => {
  assert.equal(ARENA_RISK_GAIN, 8);
  const third = { time: 1 / 3, safety: 1 / 3, energy: 1 / 3 };
  const zero = { wind: 0, communication: 0, localization: 0, battery: 0 };
  const k0 = arenaCoefficients(zero, third);
  assert.equal(k0.clearance, 0);
  assert.ok(Math.abs(k0.time - 1 / 3) < 1e-15);
  const k = arenaCoefficients({ ...zero, wind: 1 }, third); // d = 0.5: clearance G d = 4 of a total 5
  assert.ok(Math.abs(k.clearance - 4 / 5) < 1e-15 && Math.abs(k.time - 1 / 15) < 1e-15);
  const b = arenaCoefficients({ ...zero, battery: 1 }, third); // time 1/3 + 8 of a total 9
  assert.ok(Math.abs(b.time - 25 / 27) < 1e-15 && b.clearance === 0);
});

test('arena selection: the safest member wins under wind, the fastest under battery risk', () => {
  const third = { time: 1 / 3, safety: 1 / 3, energy: 1 / 3 };
  const zero = { wind: 0, communication: 0, localization: 0, battery: 0 };
  const members = [
    { objectives: [40, 0.3, 2e5], duration_s: 40, energy_J: 2e5, min_clearance_m: 1.0, mean_clearance_m: 3 },
    { objectives: [60, 0.2, 2.5e5], duration_s: 60, energy_J: 2.5e5, min_clearance_m: 3.0, mean_clearance_m: 4 },
    { objectives: [60, 0.2, 2.5e5], duration_s: 60, energy_J: 2.5e5, min_clearance_m: 3.0, mean_clearance_m: 5 },
  ];
  assert.equal(selectMember('arena', members, { ...zero, battery: 1 }, third).index, 0);
  // min clearance tied between 1 and 2: the larger mean clearance decides
  assert.equal(selectMember('arena', members, { ...zero, wind: 1, communication: 1, localization: 1 }, third).index, 2);
  assert.throws(() => arenaVote([], selectionCoefficients('arena', zero, third)), /pareto/);
  assert.throws(() => arenaCoefficients({ ...zero, wind: 2 }, third), /risks\.wind/);
  assert.throws(() => arenaCoefficients(zero, { time: 0, safety: 0, energy: 0 }), /base_coefficients/);
  assert.throws(() => arenaCoefficients(zero, { time: -1, safety: 1, energy: 1 }), /base_coefficients\.time/);
});

test('selection names: absent is paper (older results), anything else but arena or paper throws', () => {
  assert.equal(parseSelection(undefined), 'paper');
  assert.equal(parseSelection('arena'), 'arena');
  assert.equal(parseSelection('paper'), 'paper');
  assert.throws(() => parseSelection('fast'), /selection/);
});
