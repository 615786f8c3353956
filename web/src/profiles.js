// Profiles of a trajectory over time (pure; tested in web/test/scene.test.js): at the report's dense
// samples u_j = j / (N - 1), the time t_j by arena's time rule, the speed v(u_j) (the curve's 4th
// coordinate), |a| with a = v dv/ds T + v² κ N, and the clearance that the C++ report computed at the same
// samples (exact distance to the nearest occupied voxel, capped).
import { Trajectory } from './nurbs.js';

export function trajectoryProfile(nurbs, count, speedFloor, clearance) {
  const samples = new Trajectory(nurbs).sample(count, speedFloor);
  return {
    samples,
    t: samples.map((s) => s.t),
    speed: samples.map((s) => s.speed),
    accel: samples.map((s) => Math.hypot(...s.acceleration)),
    clearance: clearance && clearance.length === count ? clearance : samples.map(() => NaN),
  };
}

/** Index of the sample whose time is nearest `t` (times ascending). */
export function nearestSample(times, t) {
  let lo = 0;
  let hi = times.length - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (times[mid] <= t) lo = mid;
    else hi = mid;
  }
  return Math.abs(times[hi] - t) < Math.abs(times[lo] - t) ? hi : lo;
}
