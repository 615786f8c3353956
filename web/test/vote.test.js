// The page's vote against the C++ one: tests/data/vote_vectors.json (written by the C++ vote, checked by
// tests/report/test_vote_vectors.cpp too) must come out identical, bit for bit, here.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { coefficientsFromRisks, objectiveRanks, vote } from '../src/vote.js';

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
