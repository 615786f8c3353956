// Which occupied voxels the scene draws (pure; tested in web/test/scene.test.js).

/** The occupied voxels worth drawing: those with at least one free face (interior voxels are hidden). */
export function visibleVoxels(indices) {
  const n = indices.length / 3;
  let nx = 1;
  let ny = 1;
  for (let i = 0; i < n; ++i) {
    nx = Math.max(nx, indices[3 * i] + 3);
    ny = Math.max(ny, indices[3 * i + 1] + 3);
  }
  // Keys of the voxels shifted by one so that neighbours at -1 stay non-negative.
  const key = (i, j, k) => i + 1 + nx * (j + 1 + ny * (k + 1));
  const occupied = new Set();
  for (let v = 0; v < n; ++v) occupied.add(key(indices[3 * v], indices[3 * v + 1], indices[3 * v + 2]));
  const keep = [];
  const faces = [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]];
  for (let v = 0; v < n; ++v) {
    const i = indices[3 * v];
    const j = indices[3 * v + 1];
    const k = indices[3 * v + 2];
    if (faces.some(([a, b, c]) => !occupied.has(key(i + a, j + b, k + c)))) keep.push(v);
  }
  return keep;
}
