// Colours of the report. Pure functions (tested in web/test/scene.test.js).
//
// Pareto trajectories, as the paper's Fig. 1 ("an RGB model depicts the various objectives' influence"):
// for objective o (time, safety, energy) with values f over the front, n_o = (f - min) / (max - min)
// (0 when all are equal) and the influence q_o = 1 - n_o is 1 on the front's best value and 0 on its worst.
// The colour is (R, G, B) = (q_time, q_safety, q_energy) / max(q): red = fast, green = safe, blue = frugal
// (the paper's Fig. path_comparison: red for battery risk, i.e. fast; green for localization, i.e. safe;
// blue for wind, i.e. energy-saving); the division keeps the brightest channel at 1, and a trajectory
// worst on all three (q = 0) is grey.

export function objectiveInfluence(objectives) {
  const lo = [0, 1, 2].map((o) => Math.min(...objectives.map((f) => f[o])));
  const hi = [0, 1, 2].map((o) => Math.max(...objectives.map((f) => f[o])));
  return objectives.map((f) => [0, 1, 2].map((o) => (hi[o] > lo[o] ? 1 - (f[o] - lo[o]) / (hi[o] - lo[o]) : 1)));
}

export function influenceColor(q) {
  const m = Math.max(q[0], q[1], q[2]);
  if (!(m > 0)) return [0.55, 0.55, 0.55];
  return [q[0] / m, q[1] / m, q[2] / m];
}

export function paretoColors(objectives) {
  return objectiveInfluence(objectives).map(influenceColor);
}

// Viridis (matplotlib), 9 stops, linearly interpolated: the selected trajectory's speed from 0 to v_max.
const VIRIDIS = [
  [0.267, 0.005, 0.329], [0.278, 0.175, 0.483], [0.229, 0.322, 0.546], [0.173, 0.449, 0.558],
  [0.128, 0.567, 0.551], [0.153, 0.680, 0.504], [0.369, 0.789, 0.383], [0.678, 0.864, 0.190],
  [0.993, 0.906, 0.144],
];

export function viridis(x) {
  const t = Math.min(Math.max(Number.isFinite(x) ? x : 0, 0), 1) * (VIRIDIS.length - 1);
  const i = Math.min(Math.floor(t), VIRIDIS.length - 2);
  const f = t - i;
  return [0, 1, 2].map((c) => VIRIDIS[i][c] + f * (VIRIDIS[i + 1][c] - VIRIDIS[i][c]));
}

export function speedColor(speed, maxSpeed) {
  return viridis(maxSpeed > 0 ? speed / maxSpeed : 0);
}

export function css(rgb) {
  const h = (v) => Math.round(Math.min(Math.max(v, 0), 1) * 255).toString(16).padStart(2, '0');
  return `#${h(rgb[0])}${h(rgb[1])}${h(rgb[2])}`;
}

// Voxels: by height between the map's lowest and highest occupied voxel, grey-brown to light sand.
export function heightColor(x) {
  const t = Math.min(Math.max(x, 0), 1);
  return [0.36 + 0.5 * t, 0.33 + 0.45 * t, 0.30 + 0.35 * t];
}

/** Each objective mapped to [0, 1] over the front (0 = best). */
export function normalisedObjectives(objectives) {
  const lo = [0, 1, 2].map((o) => Math.min(...objectives.map((f) => f[o])));
  const hi = [0, 1, 2].map((o) => Math.max(...objectives.map((f) => f[o])));
  return objectives.map((f) => f.map((v, o) => (hi[o] > lo[o] ? (v - lo[o]) / (hi[o] - lo[o]) : 0.5)));
}
