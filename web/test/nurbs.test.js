// The page's NURBS evaluation against hand-worked values (The NURBS Book, Ex. 2.3) and against arena's C++
// samples and dense-check metrics stored in the result fixture (tests/data/report/fixture_result.json).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { basisFunctionDerivatives, findSpan, NurbsCurve, Trajectory } from '../src/nurbs.js';

const fixture = JSON.parse(readFileSync(new URL('../../tests/data/report/fixture_result.json', import.meta.url), 'utf8'));
const close = (a, b, tol, what) => assert.ok(Math.abs(a - b) <= tol, `${what}: ${a} vs ${b}`);

test('The NURBS Book Ex. 2.3: span and basis derivatives at u = 5/2', () => {
  const U = [0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5];
  const span = findSpan(7, 2, 2.5, U);
  assert.equal(span, 4);
  const d = basisFunctionDerivatives(span, 2.5, 2, 2, U);
  [1 / 8, 6 / 8, 1 / 8].forEach((v, j) => close(d[0][j], v, 1e-15, `N${j}`));
  [-0.5, 0, 0.5].forEach((v, j) => close(d[1][j], v, 1e-15, `N'${j}`));
  [1, -2, 1].forEach((v, j) => close(d[2][j], v, 1e-15, `N''${j}`));
  assert.equal(findSpan(7, 2, 5, U), 7);  // the end: last non-empty span
  assert.equal(findSpan(7, 2, 0, U), 2);
});

test('a quarter circle as a rational quadratic: every point at radius 1', () => {
  const w = Math.SQRT1_2;
  const c = new NurbsCurve({ degree: 2, knots: [0, 0, 0, 1, 1, 1], control_points: [[1, 0, 1], [1, 1, w], [0, 1, 1]] });
  for (let u = 0; u <= 1; u += 0.125) {
    const [p] = c.derivatives(u, 0);
    close(Math.hypot(p[0], p[1]), 1, 1e-15, `radius at ${u}`);
  }
});

test('a straight segment with linear speed: a = v dv/ds, timed by the mean-speed rule', () => {
  // From (0,0,0) at 1 m/s to (10,0,0) at 3 m/s: v(s) = 1 + s/5, a = v / 5 along x; Δt of one segment of
  // 10 m at mean speed 2 m/s = 5 s.
  const t = new Trajectory({ degree: 1, knots: [0, 0, 1, 1], control_points: [[0, 0, 0, 1, 1], [10, 0, 0, 3, 1]] });
  const s = t.state(0.5);
  close(s.speed, 2, 1e-15, 'speed');
  close(s.acceleration[0], 2 / 5, 1e-15, 'a_x');
  close(s.velocity[0], 2, 1e-15, 'v_x');
  const two = t.sample(2, 0.1);
  close(two[1].t, 5, 1e-15, 'duration');
  assert.throws(() => t.sample(1, 0.1), /count/);
});

test('the fixture samples (C++ Trajectory::sample) are reproduced from the nurbs blocks', () => {
  const floor = fixture.parameters.limits.min_speed;
  for (const [n, member] of fixture.pareto.entries()) {
    const samples = new Trajectory(member.nurbs).sample(member.samples.length, floor);
    member.samples.forEach((ref, j) => {
      const s = samples[j];
      close(s.t, ref[0], 1e-9 * (1 + ref[0]), `trajectory ${n} sample ${j} t`);
      for (let c = 0; c < 3; ++c) close(s.position[c], ref[1 + c], 1e-9, `trajectory ${n} sample ${j} position ${c}`);
      close(s.speed, ref[4], 1e-12, `trajectory ${n} sample ${j} speed`);
    });
  }
});

test("dense profiles agree with the C++ dense check's duration, length, max speed and max acceleration", () => {
  const floor = fixture.parameters.limits.min_speed;
  for (const [n, member] of fixture.pareto.entries()) {
    const dense = new Trajectory(member.nurbs).sample(2000, floor);
    let length = 0;
    let maxSpeed = 0;
    let maxAccel = 0;
    for (let j = 0; j < dense.length; ++j) {
      if (j > 0) length += Math.hypot(...[0, 1, 2].map((c) => dense[j].position[c] - dense[j - 1].position[c]));
      maxSpeed = Math.max(maxSpeed, dense[j].speed);
      maxAccel = Math.max(maxAccel, Math.hypot(...dense[j].acceleration));
    }
    const m = member.metrics;
    close(dense[dense.length - 1].t, m.duration_s, 1e-9 * m.duration_s, `trajectory ${n} duration`);
    close(length, m.length_m, 1e-9 * m.length_m, `trajectory ${n} length`);
    close(maxSpeed, m.max_speed_mps, 1e-3 * m.max_speed_mps, `trajectory ${n} max speed`);
    // The dense check also refines peaks between samples: its maximum is at least ours, and close.
    assert.ok(maxAccel <= m.max_accel_mps2 * (1 + 1e-9), `trajectory ${n}: ${maxAccel} > ${m.max_accel_mps2}`);
    close(maxAccel, m.max_accel_mps2, 0.02 * m.max_accel_mps2, `trajectory ${n} max accel`);
  }
});

test('bad blocks are refused with the field named', () => {
  assert.throws(() => new NurbsCurve({ degree: 3, knots: [0, 0, 1, 1], control_points: [[0, 0, 1], [1, 1, 1]] }), /control_points/);
  assert.throws(() => new NurbsCurve({ degree: 1, knots: [0, 1], control_points: [[0, 0, 1], [1, 1, 1]] }), /knots/);
  assert.throws(() => new Trajectory({ degree: 1, knots: [0, 0, 1, 1], control_points: [[0, 0, 1], [1, 1, 1]] }), /4D/);
});
