// The page's pure helpers: the colour mapping of the Pareto trajectories (documented in docs/report.md),
// the speed colour map, the front normalisation, the voxel culling and the profile sampling.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { css, influenceColor, normalisedObjectives, objectiveInfluence, paretoColors, speedColor, viridis } from '../src/colors.js';
import { visibleVoxels } from '../src/voxels.js';
import { nearestSample, trajectoryProfile } from '../src/profiles.js';

const fixture = JSON.parse(readFileSync(new URL('../../tests/data/report/fixture_result.json', import.meta.url), 'utf8'));

test('Pareto colours: red = fastest, green = safest, blue = most frugal, mixes in between', () => {
  // time, safety, energy
  const front = [[10, 0.9, 500], [14, 0.2, 700], [12, 0.5, 450], [14, 0.9, 700]];
  assert.deepEqual(objectiveInfluence(front), [[1, 0, 0.8], [0, 1, 0], [0.5, 4 / 7, 1], [0, 0, 0]]);
  const c = paretoColors(front);
  assert.deepEqual(c[0], [1, 0, 0.8]);          // fast and frugal: magenta-ish
  assert.deepEqual(c[1], [0, 1, 0]);            // the safest: green
  assert.deepEqual(c[2], [0.5, 4 / 7, 1]);      // the most frugal, middling on the others
  assert.deepEqual(c[3], [0.55, 0.55, 0.55]);   // worst on all three: grey
  assert.deepEqual(influenceColor([0.2, 0.1, 0.4]), [0.5, 0.25, 1]);
  assert.deepEqual(paretoColors([[1, 2, 3]]), [[1, 1, 1]]);  // one trajectory: best on every objective
});

test('normalised objectives: 0 = best, 1 = worst on each axis; constant axes sit at 0.5', () => {
  assert.deepEqual(normalisedObjectives([[10, 1, 5], [20, 1, 7], [15, 1, 6]]), [[0, 0.5, 0], [1, 0.5, 1], [0.5, 0.5, 0.5]]);
});

test('speed colours follow viridis from 0 to v_max and clamp outside', () => {
  assert.equal(css(viridis(0)), '#440154');
  assert.equal(css(viridis(1)), '#fde725');
  assert.deepEqual(speedColor(3, 2), viridis(1));
  assert.deepEqual(speedColor(-1, 2), viridis(0));
  assert.deepEqual(speedColor(1, 2), viridis(0.5));
  assert.equal(css([1, 0.5, 0]), '#ff8000');
});

test('voxel culling keeps every voxel with a free face and drops the hidden ones', () => {
  // A 3 x 3 x 3 block: only the centre (1, 1, 1) is hidden.
  const idx = [];
  for (let k = 0; k < 3; ++k) for (let j = 0; j < 3; ++j) for (let i = 0; i < 3; ++i) idx.push(i, j, k);
  const keep = visibleVoxels(idx);
  assert.equal(keep.length, 26);
  assert.ok(!keep.includes(13));
  assert.deepEqual(visibleVoxels([0, 0, 0]), [0]);
  assert.deepEqual(visibleVoxels([]), []);
});

test('profiles: times ascend from 0, speeds within [0, v_max], clearance taken as given', () => {
  const member = fixture.pareto[0];
  const floor = fixture.parameters.limits.min_speed;
  const clearance = new Array(300).fill(2.5);
  const p = trajectoryProfile(member.nurbs, 300, floor, clearance);
  assert.equal(p.t[0], 0);
  for (let j = 1; j < p.t.length; ++j) assert.ok(p.t[j] > p.t[j - 1]);
  assert.ok(Math.abs(p.t[299] - member.metrics.duration_s) < 0.01 * member.metrics.duration_s);
  assert.ok(p.speed.every((v) => v >= 0 && v <= fixture.parameters.limits.max_speed + 1e-12));
  assert.equal(p.clearance, clearance);
  assert.ok(trajectoryProfile(member.nurbs, 10, floor, [1, 2]).clearance.every(Number.isNaN));  // wrong length: none
  assert.equal(nearestSample([0, 1, 2, 3], 1.4), 1);
  assert.equal(nearestSample([0, 1, 2, 3], 1.6), 2);
  assert.equal(nearestSample([0, 1, 2, 3], 9), 3);
  assert.equal(nearestSample([0, 1, 2, 3], -1), 0);
});
