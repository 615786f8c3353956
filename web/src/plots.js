// Small SVG plots (line plots and scatter plots with hover and click), no dependency.
const NS = 'http://www.w3.org/2000/svg';

export function el(name, attrs = {}, parent = null) {
  const e = document.createElementNS(NS, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (parent) parent.appendChild(e);
  return e;
}

/** "Nice" ticks (1, 2, 2.5, 5 x 10^k) covering [lo, hi]. */
export function niceTicks(lo, hi, target = 5) {
  if (!(hi > lo)) {
    const d = Math.abs(lo) > 0 ? Math.abs(lo) * 0.05 : 1;
    lo -= d;
    hi += d;
  }
  const raw = (hi - lo) / target;
  const mag = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 2.5, 5, 10].map((m) => m * mag).find((s) => s >= raw) ?? 10 * mag;
  const first = Math.ceil(lo / step - 1e-9) * step;
  const ticks = [];
  for (let v = first; v <= hi + step * 1e-9; v += step) ticks.push(Math.abs(v) < step * 1e-9 ? 0 : v);
  return { lo, hi, ticks, step };
}

export function formatTick(v, step) {
  const decimals = Math.max(0, Math.min(6, -Math.floor(Math.log10(step) + 1e-9)));
  if (Math.abs(v) >= 1e5) return v.toExponential(2);
  return v.toFixed(step >= 1 ? 0 : decimals + (step * 10 ** decimals % 1 > 1e-6 ? 1 : 0));
}

/**
 * A plot frame in `svg` (cleared): returns {sx, sy, g} with the scales and the group to draw into.
 * `x`, `y`: [lo, hi] data ranges.
 */
export function frame(svg, { x, y, xLabel, yLabel, title, width = 360, height = 200, pad = 6 }) {
  while (svg.firstChild) svg.removeChild(svg.firstChild);
  svg.setAttribute('viewBox', `0 0 ${width} ${height}`);
  const m = { l: 52, r: 10, t: title ? 20 : 8, b: 34 };
  const X = niceTicks(x[0], x[1]);
  const Y = niceTicks(y[0], y[1]);
  const xlo = Math.min(X.lo, X.ticks[0] ?? X.lo);
  const xhi = Math.max(X.hi, X.ticks[X.ticks.length - 1] ?? X.hi);
  const ylo = Math.min(Y.lo, Y.ticks[0] ?? Y.lo);
  const yhi = Math.max(Y.hi, Y.ticks[Y.ticks.length - 1] ?? Y.hi);
  const sx = (v) => m.l + pad + ((v - xlo) / (xhi - xlo)) * (width - m.l - m.r - 2 * pad);
  const sy = (v) => height - m.b - pad - ((v - ylo) / (yhi - ylo)) * (height - m.t - m.b - 2 * pad);
  const axes = el('g', { class: 'axes' }, svg);
  el('rect', { x: m.l, y: m.t, width: width - m.l - m.r, height: height - m.t - m.b, class: 'plot-area' }, axes);
  for (const v of X.ticks) {
    el('line', { x1: sx(v), x2: sx(v), y1: m.t, y2: height - m.b, class: 'grid' }, axes);
    el('text', { x: sx(v), y: height - m.b + 12, class: 'tick', 'text-anchor': 'middle' }, axes).textContent = formatTick(v, X.step);
  }
  for (const v of Y.ticks) {
    el('line', { x1: m.l, x2: width - m.r, y1: sy(v), y2: sy(v), class: 'grid' }, axes);
    el('text', { x: m.l - 4, y: sy(v) + 3, class: 'tick', 'text-anchor': 'end' }, axes).textContent = formatTick(v, Y.step);
  }
  if (xLabel) el('text', { x: (m.l + width - m.r) / 2, y: height - 4, class: 'label', 'text-anchor': 'middle' }, axes).textContent = xLabel;
  if (yLabel)
    el('text', { x: 12, y: (m.t + height - m.b) / 2, class: 'label', 'text-anchor': 'middle', transform: `rotate(-90 12 ${(m.t + height - m.b) / 2})` }, axes).textContent = yLabel;
  if (title) el('text', { x: m.l, y: 13, class: 'title' }, axes).textContent = title;
  const g = el('g', {}, svg);
  return { sx, sy, g, m, width, height };
}

export function range(values, extra = []) {
  const all = values.concat(extra).filter(Number.isFinite);
  return all.length ? [Math.min(...all), Math.max(...all)] : [0, 1];
}

export function polyline(g, xs, ys, sx, sy, attrs) {
  let d = '';
  for (let i = 0; i < xs.length; ++i) {
    if (!Number.isFinite(xs[i]) || !Number.isFinite(ys[i])) continue;
    d += `${d ? 'L' : 'M'}${sx(xs[i]).toFixed(1)},${sy(ys[i]).toFixed(1)}`;
  }
  return el('path', { d, fill: 'none', ...attrs }, g);
}
