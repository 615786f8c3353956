// The 4D NURBS trajectory (x, y, z, v) of a result's `nurbs` block, evaluated as arena does it:
// a port of src/trajectory/basis.cpp (The NURBS Book A2.1, A2.3), src/trajectory/nurbs_curve.cpp (A4.2,
// rational derivatives from the homogeneous ones), src/trajectory/trajectory.cpp (state, sample) and
// include/arena/trajectory/time_parametrisation.hpp (the time rule and the path acceleration).

/** A2.1: the span index i with U[i] <= u < U[i+1] (the last non-empty span at the end). `last` = n. */
export function findSpan(last, degree, u, U) {
  if (u >= U[last + 1]) return last;
  if (u <= U[degree]) {
    let span = degree;
    while (U[span + 1] <= u) ++span;
    return span;
  }
  let low = degree;
  let high = last + 1;
  let mid = Math.floor((low + high) / 2);
  while (u < U[mid] || u >= U[mid + 1]) {
    if (u < U[mid]) high = mid;
    else low = mid;
    mid = Math.floor((low + high) / 2);
  }
  return mid;
}

/** A2.3: ders[k][j] = k-th derivative of N_{span-p+j, p}(u), k = 0..n (n <= p). */
export function basisFunctionDerivatives(span, u, p, n, U) {
  const ndu = Array.from({ length: p + 1 }, () => new Float64Array(p + 1));
  const a = [new Float64Array(p + 1), new Float64Array(p + 1)];
  const left = new Float64Array(p + 1);
  const right = new Float64Array(p + 1);
  ndu[0][0] = 1.0;
  for (let j = 1; j <= p; ++j) {
    left[j] = u - U[span + 1 - j];
    right[j] = U[span + j] - u;
    let saved = 0.0;
    for (let r = 0; r < j; ++r) {
      ndu[j][r] = right[r + 1] + left[j - r];
      const temp = ndu[r][j - 1] / ndu[j][r];
      ndu[r][j] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    ndu[j][j] = saved;
  }
  const ders = Array.from({ length: n + 1 }, () => new Float64Array(p + 1));
  for (let j = 0; j <= p; ++j) ders[0][j] = ndu[j][p];
  for (let r = 0; r <= p; ++r) {
    let s1 = 0;
    let s2 = 1;
    a[0][0] = 1.0;
    for (let k = 1; k <= n; ++k) {
      let d = 0.0;
      const rk = r - k;
      const pk = p - k;
      if (r >= k) {
        a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
        d = a[s2][0] * ndu[rk][pk];
      }
      const j1 = rk >= -1 ? 1 : -rk;
      const j2 = r - 1 <= pk ? k - 1 : p - r;
      for (let j = j1; j <= j2; ++j) {
        a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
        d += a[s2][j] * ndu[rk + j][pk];
      }
      if (r <= pk) {
        a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
        d += a[s2][k] * ndu[r][pk];
      }
      ders[k][r] = d;
      const t = s1;
      s1 = s2;
      s2 = t;
    }
  }
  let factor = p;
  for (let k = 1; k <= n; ++k) {
    for (let j = 0; j <= p; ++j) ders[k][j] *= factor;
    factor *= p - k;
  }
  return ders;
}

/**
 * A NURBS curve of any dimension from a result's `nurbs` block: {degree, knots, control_points: [[x, y, z, v, w]]}
 * (the last column of each control point is its weight; the others are plain, not weight-multiplied).
 */
export class NurbsCurve {
  constructor(block) {
    const { degree, knots, control_points: cps } = block;
    if (!Number.isInteger(degree) || degree < 1 || degree > 7) throw new RangeError(`nurbs.degree = ${degree}: must be 1..7`);
    if (!Array.isArray(cps) || cps.length <= degree) throw new RangeError('nurbs.control_points: must exceed the degree');
    if (!Array.isArray(knots) || knots.length !== cps.length + degree + 1)
      throw new RangeError(`nurbs.knots: ${cps.length} control points of degree ${degree} need ${cps.length + degree + 1} knots`);
    this.degree = degree;
    this.knots = Float64Array.from(knots);
    this.dimension = cps[0].length - 1;
    this.points = cps.map((row) => Float64Array.from(row.slice(0, this.dimension)));
    this.weights = Float64Array.from(cps.map((row) => row[row.length - 1]));
  }

  get firstParameter() { return this.knots[0]; }
  get lastParameter() { return this.knots[this.knots.length - 1]; }

  /** Rows 0..order: C(u), C'(u), ..., C^(order)(u) (A4.2). u is clamped to the knot range. */
  derivatives(u, order) {
    u = Math.min(Math.max(u, this.firstParameter), this.lastParameter);
    const p = this.degree;
    const last = this.points.length - 1;
    const dim = this.dimension;
    const basisOrder = Math.min(order, p);
    const span = findSpan(last, p, u, this.knots);
    const ders = basisFunctionDerivatives(span, u, p, basisOrder, this.knots);
    const A = Array.from({ length: order + 1 }, () => new Float64Array(dim));
    const W = new Float64Array(order + 1);
    for (let k = 0; k <= basisOrder; ++k) {
      for (let j = 0; j <= p; ++j) {
        const i = span - p + j;
        const nw = ders[k][j] * this.weights[i];
        for (let d = 0; d < dim; ++d) A[k][d] += nw * this.points[i][d];
        W[k] += nw;
      }
    }
    const C = Array.from({ length: order + 1 }, () => new Float64Array(dim));
    for (let k = 0; k <= order; ++k) {
      const v = Float64Array.from(A[k]);
      let binom = 1.0;
      for (let i = 1; i <= k; ++i) {
        binom = (binom * (k - i + 1)) / i;
        const factor = binom * W[i];
        for (let d = 0; d < dim; ++d) v[d] -= factor * C[k - i][d];
      }
      for (let d = 0; d < dim; ++d) C[k][d] = v[d] / W[0];
    }
    return C;
  }
}

const dot3 = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const norm3 = (a) => Math.sqrt(dot3(a, a));

/** The time rule of arena: Δt = d / max((v_a + v_b) / 2, v_floor). */
export function segmentDuration(length, speedA, speedB, speedFloor) {
  return length / Math.max(0.5 * (speedA + speedB), speedFloor);
}

/** a = v dv/ds T + v² κ N with dv/ds = v'(u) / |P'(u)|; zero where |P'| = 0. */
export function pathAcceleration(dP, ddP, v, dv) {
  const sigma2 = dot3(dP, dP);
  if (!(sigma2 > 0)) return [0, 0, 0];
  const inv = 1.0 / sigma2;
  const along = dot3(ddP, dP) * inv;
  const a = v * dv * inv;
  const b = v * v * inv;
  return [0, 1, 2].map((i) => a * dP[i] + b * (ddP[i] - along * dP[i]));
}

/** The 4D trajectory: position, speed, velocity and acceleration along u; timed samples. */
export class Trajectory {
  constructor(block) {
    this.curve = new NurbsCurve(block);
    if (this.curve.dimension !== 4) throw new RangeError(`nurbs: a trajectory is a 4D curve, got ${this.curve.dimension}D`);
  }

  /** {u, position, speed, velocity, acceleration} at u. */
  state(u) {
    const d = this.curve.derivatives(u, 2);
    const position = [d[0][0], d[0][1], d[0][2]];
    const speed = d[0][3];
    const dP = [d[1][0], d[1][1], d[1][2]];
    const ddP = [d[2][0], d[2][1], d[2][2]];
    const n = norm3(dP);
    const velocity = n > 0 ? dP.map((c) => c * (speed / n)) : [0, 0, 0];
    return { u, t: 0, position, speed, velocity, acceleration: pathAcceleration(dP, ddP, speed, d[1][3]) };
  }

  /** `count` >= 2 samples at u_j = j / (count - 1), timed by the time rule with `speedFloor`. */
  sample(count, speedFloor) {
    if (!(count >= 2)) throw new RangeError(`sample count = ${count}: need at least 2 samples`);
    if (!(speedFloor > 0)) throw new RangeError(`speed floor = ${speedFloor}: must be positive`);
    const u0 = this.curve.firstParameter;
    const u1 = this.curve.lastParameter;
    const out = new Array(count);
    for (let j = 0; j < count; ++j) {
      const u = j + 1 === count ? u1 : u0 + ((u1 - u0) * j) / (count - 1);
      const s = this.state(u);
      if (j > 0) {
        const a = out[j - 1];
        const chord = norm3([0, 1, 2].map((i) => s.position[i] - a.position[i]));
        s.t = a.t + segmentDuration(chord, a.speed, s.speed, speedFloor);
      }
      out[j] = s;
    }
    return out;
  }
}
