// The arena report page: reads the embedded data (<script id="arena-data">: {result, report}), builds the
// 3D scene, the front panel, the risk panel with the live selection (the result's rule, arena or paper, with a
// toggle between them), the profiles and the trajectory table.
import {
  coefficientsFromRisks, vote, arenaCoefficients, arenaVote, selectMember, selectionCoefficients, parseSelection, RISK_NAMES,
  OBJECTIVE_NAMES, SELECTION_METHODS,
} from './vote.js';
import { paretoColors, css, speedColor } from './colors.js';
import { trajectoryProfile, nearestSample } from './profiles.js';
import { el, frame, range, polyline } from './plots.js';
import { ReportScene } from './scene.js';
import { FrontPanel } from './front.js';

const $ = (id) => document.getElementById(id);
const fmt = (v, d = 2) => (Number.isFinite(v) ? v.toFixed(d) : '–');
const fmtEnergy = (j) => `${fmt(j / 1000, 1)} kJ`;

// What each selection is, as the page names it.
const SELECTION_TEXT = {
  arena: 'risk response monotone by construction',
  paper: "the paper's rank vote",
};
// The name of a member's score under each selection.
const SCORE_NAME = { arena: 'score', paper: 'R_final' };
// The weights the page shows, with their colours: the arena selection's carries a clearance weight.
const WEIGHTS = [['time', 'T', '#d62728'], ['safety', 'S', '#2ca02c'], ['energy', 'E', '#1f5fd6'], ['clearance', 'C', '#9467bd']];

function html(tag, attrs = {}, text = '') {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text) e.textContent = text;
  return e;
}

class Report {
  constructor(data) {
    this.result = data.result;
    this.report = data.report;
    const r = this.result;
    this.pareto = r.pareto;
    this.objectives = this.pareto.map((p) => [p.objectives.time, p.objectives.safety, p.objectives.energy]);
    // What the selections read of each member (src/select/vote.cpp, VoteCandidate).
    this.members = this.pareto.map((p, i) => ({
      objectives: this.objectives[i],
      duration_s: p.metrics.duration_s,
      energy_J: p.metrics.energy_J,
      min_clearance_m: p.metrics.min_clearance_m,
      mean_clearance_m: p.metrics.mean_clearance_m,
    }));
    // The result's rule (absent in results written before the arena selection: the paper's vote).
    this.resultSelection = parseSelection(r.selection);
    this.selection = this.resultSelection;
    this.colors = paretoColors(this.objectives);
    const floor = r.parameters.limits.min_speed;
    this.profiles = this.pareto.map((p, i) => trajectoryProfile(p.nurbs, this.report.profile_samples, floor, this.report.clearance[i]));
    this.risks = { ...r.risks };
    this.base = { ...r.base_coefficients };
    this.highlighted = -1;
    this.selected = -1;
    this.scores = [];
  }

  start() {
    this.header();
    this.selectionToggle();
    this.riskPanel();
    this.recompute();
    this.checkAgainstResult();
    try {
      this.scene = new ReportScene($('scene'), { result: this.result, report: this.report, profiles: this.profiles, colors: this.colors }, (i) => this.highlight(i));
      $('voxel-note').textContent = this.voxelNote();
    } catch (e) {
      $('scene').classList.add('unavailable');
      $('scene').textContent = `The 3D view needs WebGL, which this browser does not offer (${e.message}). The panels below still work.`;
    }
    this.layerToggles();
    this.legend();
    if (this.pareto.length > 0) {
      this.front = new FrontPanel($('front3d'), $('projections'), { objectives: this.objectives, colors: this.colors }, {
        tooltip: (i, e) => this.tooltip(i, e),
        hideTooltip: () => { $('tooltip').hidden = true; },
        pick: (i) => this.highlight(i),
      });
    } else {
      $('front-panel').append(html('p', { class: 'empty' }, `No trajectory: ${r0(this.result)}`));
    }
    this.table();
    this.missionPanel();
    this.refresh();
    document.body.dataset.ready = 'true';
  }

  // -------------------------------------------------------------------------------------------- header
  header() {
    const r = this.result;
    $('title').textContent = r.scenario.name || 'arena report';
    const status = $('status');
    status.textContent = r.status;
    status.className = `status ${r.status}`;
    const facts = [
      ['scenario', r.scenario.file],
      ['map', `${this.report.map_file} (${r.map.occupied_voxels} voxels at ${r.map.resolution} m)`],
      ['start → goal', `(${r.start.position.map((v) => fmt(v, 1)).join(', ')}) → (${r.goal.position.map((v) => fmt(v, 1)).join(', ')})`],
      ['vehicle', `${r.vehicle.name}, ${r.vehicle.mass_kg} kg, v_max ${r.parameters.limits.max_speed} m/s, a_max ${r.parameters.limits.max_acceleration} m/s²`],
      ['run', `seed ${r.seed}, ${r.generations_run} generations, ${r.evaluations} evaluations, ${fmt((r.timing_ms.total ?? NaN) / 1000, 2)} s, ${r.pareto.length} Pareto trajectories${r.rejected_by_dense_check ? `, ${r.rejected_by_dense_check} rejected by the dense check` : ''}`],
      ['arena', r.arena_version],
    ];
    const dl = $('facts');
    for (const [k, v] of facts) {
      dl.append(html('dt', {}, k), html('dd', {}, v));
    }
    if (r.reason) $('reason').textContent = r.reason;
  }

  voxelNote() {
    const v = this.report.voxels;
    let note = `${this.scene.voxelCount.drawn} of ${v.count} voxels drawn (interior ones hidden)`;
    if (v.count < v.near_bounds) note += `; the map has ${v.near_bounds} near the bounds, thinned for the page`;
    return note;
  }

  // ---------------------------------------------------------------------------------------------- risks
  riskPanel() {
    const box = $('sliders');
    const add = (group, name, value, label) => {
      const row = html('label', { class: 'slider' });
      const input = html('input', { type: 'range', min: '0', max: '1', step: 'any', name, 'data-group': group });
      input.value = String(value);
      const out = html('output', { for: name }, fmt(value));
      input.addEventListener('input', () => {
        const v = Number(input.value);
        (group === 'risk' ? this.risks : this.base)[name] = v;
        out.textContent = fmt(v);
        this.recompute();
        this.refresh();
      });
      row.append(html('span', {}, label), input, out);
      box.append(row);
      return { input, out };
    };
    box.append(html('h3', {}, 'Mission risks'));
    this.inputs = {};
    for (const name of RISK_NAMES) this.inputs[name] = add('risk', name, this.risks[name], name);
    box.append(html('h3', {}, 'Base coefficients k_T0, k_S0, k_E0'));
    for (const name of OBJECTIVE_NAMES) this.inputs[`base_${name}`] = add('base', name, this.base[name], name);
    $('reset').addEventListener('click', () => {
      this.risks = { ...this.result.risks };
      this.base = { ...this.result.base_coefficients };
      for (const name of RISK_NAMES) this.setInput(name, this.risks[name]);
      for (const name of OBJECTIVE_NAMES) this.setInput(`base_${name}`, this.base[name]);
      this.setSelection(this.resultSelection);
    });
  }

  /** The active selection and the toggle between the two rules. */
  selectionToggle() {
    const box = $('selection');
    const toggle = html('div', { class: 'toggle', role: 'radiogroup', 'aria-label': 'selection rule' });
    this.selectionInputs = {};
    for (const method of SELECTION_METHODS) {
      const label = html('label', { title: `${method}: ${SELECTION_TEXT[method]}` });
      const input = html('input', { type: 'radio', name: 'selection', value: method });
      input.checked = method === this.selection;
      input.addEventListener('change', () => { if (input.checked) this.setSelection(method); });
      label.append(input, html('span', {}, method));
      toggle.append(label);
      this.selectionInputs[method] = input;
    }
    box.append(html('p', { id: 'selection-active' }), toggle);
    const started = this.report.selection;
    if (started && started.result !== started.method) {
      box.append(html('p', { class: 'note' }, `The result file was selected with ${started.result}; arena report --selection ${started.method} re-selected it at the same risks.`));
    }
  }

  setSelection(method) {
    this.selection = method;
    for (const [m, input] of Object.entries(this.selectionInputs)) input.checked = m === method;
    this.recompute();
    this.refresh();
  }

  setInput(key, value) {
    this.inputs[key].input.value = String(value);
    this.inputs[key].out.textContent = fmt(value);
  }

  /**
   * The active selection at the sliders' risks and base coefficients, as src/select/vote.cpp (selectMember):
   * the paper's eq. coefficient_adjustment_functions and eq. voting_equation, or the arena selection.
   */
  recompute() {
    const s = this.select(this.selection, this.risks, this.base);
    this.coefficients = s.coefficients;
    this.voteError = s.error;
    this.selected = s.index;
    this.scores = s.scores;
  }

  /** {coefficients (null on bad input), error, index (-1 without a front), scores} of `method`. */
  select(method, risks, base) {
    try {
      if (this.members.length === 0) return { coefficients: selectionCoefficients(method, risks, base), error: '', index: -1, scores: [] };
      const v = selectMember(method, this.members, risks, base);
      return { coefficients: v.coefficients, error: '', index: v.index, scores: v.scores };
    } catch (e) {
      return { coefficients: null, error: e.message, index: -1, scores: [] };
    }
  }

  /** The page's selection for the result's own risks, base coefficients and rule must be the result's. */
  checkAgainstResult() {
    const r = this.result;
    const method = this.resultSelection;
    const own = this.select(method, r.risks, r.base_coefficients);
    const k = own.coefficients;
    const names = method === 'arena' ? [...OBJECTIVE_NAMES, 'clearance'] : OBJECTIVE_NAMES;
    const same = k && names.every((o) => k[o] === r.coefficients[o]);
    if (own.index !== r.selected || (this.members.length > 0 && !same)) {
      const msg = `The page's ${method} selection (trajectory ${own.index}) differs from the result's (trajectory ${r.selected}) for the result's own risks: the result was written by another version of the selection.`;
      $('warning').textContent = msg;
      $('warning').hidden = false;
      console.warn(msg);
    }
  }

  // ----------------------------------------------------------------------------------------- refresh
  highlight(i) {
    this.highlighted = i === this.highlighted ? -1 : i;
    this.refresh();
  }

  refresh() {
    const k = this.coefficients;
    const method = this.selection;
    const active = $('selection-active');
    active.dataset.method = method;
    active.textContent = `Selection: ${method} (${SELECTION_TEXT[method]})`;
    document.body.dataset.selection = method;
    const kbox = $('coefficients');
    kbox.replaceChildren();
    if (k) {
      const weights = WEIGHTS.filter(([o]) => method === 'arena' || o !== 'clearance');
      const bar = html('div', { class: 'kbar' });
      for (const [o, letter, color] of weights) {
        const seg = html('span', { style: `width:${(100 * k[o]).toFixed(3)}%;background:${color}`, title: `k_${letter} (${o}) = ${k[o]}`, 'data-weight': o });
        bar.append(seg);
      }
      kbox.append(bar, html('div', { class: 'kvalues' }, weights.map(([o, letter]) => `k_${letter} = ${fmt(k[o], 3)}`).join('   ')));
    } else {
      kbox.append(html('div', { class: 'error' }, this.voteError));
    }
    const sel = $('vote-selected');
    sel.dataset.index = String(this.selected);
    document.body.dataset.selected = String(this.selected);
    if (this.selected >= 0) {
      const p = this.pareto[this.selected];
      sel.textContent = `Selected: trajectory ${this.selected}, ${SCORE_NAME[method]} = ${fmt(this.scores[this.selected], 3)} — ${fmt(p.metrics.duration_s, 1)} s, ${fmtEnergy(p.metrics.energy_J)}, min clearance ${fmt(p.metrics.min_clearance_m)} m`;
      sel.style.borderColor = css(this.colors[this.selected]);
    } else {
      sel.textContent = this.pareto.length ? 'No selection' : `No trajectory (${this.result.status})`;
    }
    if (this.scene) {
      this.scene.selected = this.selected;
      this.scene.setHighlighted(this.highlighted);
    }
    if (this.front) this.front.update(this.selected, this.highlighted);
    this.updateTable();
    this.drawProfiles();
  }

  // -------------------------------------------------------------------------------------- scene chrome
  layerToggles() {
    const layers = [
      ['voxels', 'occupied voxels'], ['zones', 'zones'], ['endpoints', 'start / goal'], ['front', 'Pareto trajectories'],
      ['selected', 'selected (thick)'], ['seed', 'seed path'], ['bounds', 'bounds'],
    ];
    if (this.result.mission) layers.push(['mission', 'flown path and replans']);
    const box = $('layers');
    for (const [name, label] of layers) {
      const input = html('input', { type: 'checkbox', name: `layer-${name}` });
      input.checked = name !== 'seed';
      input.addEventListener('change', () => this.scene && this.scene.setLayer(name, input.checked));
      if (this.scene) this.scene.setLayer(name, input.checked);
      const row = html('label');
      row.append(input, document.createTextNode(` ${label}`));
      box.append(row);
    }
    const reset = html('button', { type: 'button', id: 'reset-view' }, 'reset view');
    reset.addEventListener('click', () => this.scene && this.scene.resetView());
    box.append(reset);
  }

  legend() {
    const vmax = this.result.parameters.limits.max_speed;
    const stops = [0, 0.25, 0.5, 0.75, 1].map((x) => `${css(speedColor(x * vmax, vmax))} ${x * 100}%`).join(',');
    $('legend').innerHTML = '';
    const a = html('div', { class: 'legend-row' });
    a.append(html('span', {}, 'Pareto:'), html('span', { class: 'swatch', style: 'background:#ff0000' }), html('span', {}, 'fast'),
      html('span', { class: 'swatch', style: 'background:#00ff00' }), html('span', {}, 'safe'),
      html('span', { class: 'swatch', style: 'background:#0000ff' }), html('span', {}, 'frugal (mixes: trade-offs)'));
    const b = html('div', { class: 'legend-row' });
    const bar = html('span', { class: 'speedbar', style: `background:linear-gradient(90deg,${stops})` });
    b.append(html('span', {}, 'selected, speed 0'), bar, html('span', {}, `${vmax} m/s`));
    const c = html('div', { class: 'legend-row' });
    c.append(html('span', { class: 'dot start' }), html('span', {}, 'start'), html('span', { class: 'dot goal' }), html('span', {}, 'goal'),
      html('span', { class: 'swatch zone' }), html('span', {}, 'non-insertion zone'));
    $('legend').append(a, b, c);
  }

  // -------------------------------------------------------------------------------------------- tooltip
  tooltip(i, e) {
    const p = this.pareto[i];
    const m = p.metrics;
    const tip = $('tooltip');
    tip.replaceChildren();
    tip.append(html('b', {}, `trajectory ${i}${i === this.selected ? ' (selected)' : ''}`));
    const lines = [
      `time ${fmt(p.objectives.time, 2)} s · safety ${fmt(p.objectives.safety, 4)} · energy ${fmtEnergy(p.objectives.energy)}`,
      `ranks T ${p.ranks.time} · S ${p.ranks.safety} · E ${p.ranks.energy} · ${SCORE_NAME[this.selection]} ${fmt(this.scores[i], 3)}`,
      `duration ${fmt(m.duration_s, 1)} s · length ${fmt(m.length_m, 1)} m · energy ${fmtEnergy(m.energy_J)}`,
      `clearance min ${fmt(m.min_clearance_m)} m, mean ${fmt(m.mean_clearance_m)} m`,
      `max speed ${fmt(m.max_speed_mps)} m/s · max accel ${fmt(m.max_accel_mps2)} m/s²`,
    ];
    for (const l of lines) tip.append(html('div', {}, l));
    tip.hidden = false;
    const x = Math.min(e.clientX + 14, window.innerWidth - tip.offsetWidth - 8);
    const y = Math.min(e.clientY + 14, window.innerHeight - tip.offsetHeight - 8);
    tip.style.left = `${x}px`;
    tip.style.top = `${y}px`;
  }

  // ------------------------------------------------------------------------------------------- profiles
  drawProfiles() {
    const r = this.result;
    const lim = r.parameters.limits;
    const obj = r.parameters.objectives;
    const i = this.selected;
    const h = this.highlighted >= 0 && this.highlighted !== i ? this.highlighted : -1;
    const plots = [
      ['profile-speed', 'speed', 'speed (m/s)', [[lim.max_speed, 'v_max', 'limit']]],
      ['profile-accel', 'accel', '|acceleration| (m/s²)', [[lim.max_acceleration, 'a_max', 'limit']]],
      ['profile-clearance', 'clearance', 'clearance (m)', [[obj.sdf_radius_min, 'r_sdf_min', 'limit'], [r.robot_radius, 'robot radius', 'radius']]],
    ];
    for (const [id, key, label, refs] of plots) {
      const svg = $(id);
      const shown = [i, h].filter((j) => j >= 0);
      if (shown.length === 0) {
        frame(svg, { x: [0, 1], y: [0, 1], xLabel: 't (s)', yLabel: label, width: 400, height: 200 });
        continue;
      }
      const xs = shown.flatMap((j) => this.profiles[j].t);
      const ys = shown.flatMap((j) => this.profiles[j][key]);
      const { sx, sy, g, m, width } = frame(svg, { x: range(xs), y: range(ys, refs.map((rf) => rf[0]).concat([0])), xLabel: 't (s)', yLabel: label, width: 400, height: 200 });
      for (const [v, name, cls] of refs) {
        el('line', { x1: m.l, x2: width - m.r, y1: sy(v), y2: sy(v), class: `ref ${cls}` }, g);
        const right = cls === 'limit';
        el('text', { x: right ? width - m.r - 3 : m.l + 4, y: sy(v) - 3, class: `ref-label ${cls}`, 'text-anchor': right ? 'end' : 'start' }, g).textContent = `${name} = ${v}`;
      }
      if (key === 'clearance') {
        const cap = this.report.clearance_cap;
        if (ys.some((y) => y >= cap)) el('text', { x: m.l + 4, y: sy(cap) - 3, class: 'ref-label' }, g).textContent = `capped at ${cap} m`;
      }
      if (h >= 0) polyline(g, this.profiles[h].t, this.profiles[h][key], sx, sy, { class: 'series highlighted', 'data-index': h });
      if (i >= 0) polyline(g, this.profiles[i].t, this.profiles[i][key], sx, sy, { class: 'series selected', 'data-index': i });
      const cursor = el('line', { class: 'cursor', y1: m.t, y2: 200 - m.b, visibility: 'hidden' }, g);
      const readout = el('text', { class: 'readout', x: m.l + 4, y: m.t + 12 }, g);
      svg.onpointermove = (e) => {
        if (i < 0) return;
        const rect = svg.getBoundingClientRect();
        const px = ((e.clientX - rect.left) / rect.width) * width;
        const p = this.profiles[i];
        const lo = p.t[0];
        const hi = p.t[p.t.length - 1];
        const t = lo + ((px - sx(lo)) / (sx(hi) - sx(lo))) * (hi - lo);
        const j = nearestSample(p.t, t);
        cursor.setAttribute('x1', sx(p.t[j]));
        cursor.setAttribute('x2', sx(p.t[j]));
        cursor.setAttribute('visibility', 'visible');
        readout.textContent = `t = ${fmt(p.t[j], 1)} s: ${fmt(p[key][j], 2)}`;
        if (this.scene) this.scene.setMarker(p.samples[j].position);
      };
      svg.onpointerleave = () => {
        cursor.setAttribute('visibility', 'hidden');
        readout.textContent = '';
        if (this.scene) this.scene.setMarker(null);
      };
    }
  }

  // ---------------------------------------------------------------------------------------------- table
  table() {
    const t = $('trajectories');
    const head = html('tr');
    for (const c of ['#', 'time (s)', 'safety', 'energy (kJ)', 'ranks T/S/E', 'R_final', 'duration (s)', 'length (m)', 'min clear. (m)', 'max accel (m/s²)'])
      head.append(html('th', {}, c));
    this.scoreHeader = head.children[5];
    t.append(html('thead'));
    t.tHead.append(head);
    const body = html('tbody');
    t.append(body);
    this.rows = this.pareto.map((p, i) => {
      const tr = html('tr', { 'data-index': i });
      const swatch = html('span', { class: 'swatch', style: `background:${css(this.colors[i])}` });
      const first = html('td');
      first.append(swatch, document.createTextNode(` ${i}`));
      tr.append(first);
      const cells = [fmt(p.objectives.time, 2), fmt(p.objectives.safety, 4), fmt(p.objectives.energy / 1000, 1),
        `${p.ranks.time}/${p.ranks.safety}/${p.ranks.energy}`, '', fmt(p.metrics.duration_s, 1), fmt(p.metrics.length_m, 1),
        fmt(p.metrics.min_clearance_m), fmt(p.metrics.max_accel_mps2)];
      const tds = cells.map((c) => html('td', {}, c));
      tr.append(...tds);
      tr.addEventListener('click', () => this.highlight(i));
      body.append(tr);
      return { tr, score: tds[4] };
    });
  }

  /** The replans of a simulated mission (result.mission, docs/mission.md), when present. */
  missionPanel() {
    const mission = this.result.mission;
    if (!mission) return;
    const section = html('section', { id: 'mission-panel', class: 'panel', style: 'grid-column: 1 / -1' });
    const s = mission.summary;
    section.append(html('h2', {}, 'Simulated mission'),
      html('p', {}, `${s.arrived ? 'Arrived' : 'Not arrived'} after ${fmt(s.duration_s, 1)} s: ${fmt(s.length_m, 1)} m, ` +
        `${fmtEnergy(s.energy_J)} flown; ${s.replans} replans (${s.adopted} adopted), median replan ${fmt(s.median_replan_ms, 1)} ms; ` +
        `largest step ${fmt(s.max_step_m, 3)} m, largest turn between steps ${fmt(s.max_direction_change_deg, 1)}°. ` +
        `Telemetry: ${mission.telemetry}. In the 3D view: the flown path (orange), each replan's choice (yellow).`));
    const t = html('table', { id: 'replans' });
    const head = html('tr');
    for (const c of ['t (s)', 'trigger', 'risks W/C/L/B', 'k T/S/E', 'status', 'front', 'chosen', 'duration (s)', 'energy (kJ)', 'mean clear. (m)', 'planning (ms)', 'generations', 'warm'])
      head.append(html('th', {}, c));
    t.append(html('thead'));
    t.tHead.append(head);
    const body = html('tbody');
    for (const r of mission.replans) {
      const k = r.coefficients;
      const m = r.chosen ? r.chosen.metrics : {};
      const cells = [fmt(r.t, 1), r.trigger, ['wind', 'communication', 'localization', 'battery'].map((n) => fmt(r.risks[n])).join('/'),
        r.adopted ? `${fmt(k.time)}/${fmt(k.safety)}/${fmt(k.energy)}` : '–', r.adopted ? r.status : `${r.status}: ${r.reason}`,
        String(r.front_size), r.adopted ? String(r.selected) : '–', fmt(m.duration_s, 1), fmt(m.energy_J / 1000, 1),
        fmt(m.mean_clearance_m), fmt(r.planning_ms, 1), String(r.generations_run), r.warm ? String(r.warm_designs) : 'no'];
      const tr = html('tr');
      tr.append(...cells.map((c) => html('td', {}, c)));
      body.append(tr);
    }
    t.append(body);
    section.append(t);
    document.querySelector('main').append(section);
  }

  updateTable() {
    if (this.scoreHeader) this.scoreHeader.textContent = SCORE_NAME[this.selection];
    (this.rows || []).forEach(({ tr, score }, i) => {
      score.textContent = fmt(this.scores[i], 3);
      tr.classList.toggle('selected', i === this.selected);
      tr.classList.toggle('highlighted', i === this.highlighted);
    });
  }
}

function r0(result) {
  return result.reason ? `${result.status}: ${result.reason}` : result.status;
}

function main() {
  const started = performance.now();
  let data;
  try {
    data = JSON.parse($('arena-data').textContent);
  } catch (e) {
    document.body.textContent = `This report holds no readable data (${e.message}).`;
    console.error('arena report: no data', e);
    return;
  }
  const report = new Report(data);
  report.start();
  // For tests and the curious: the page's state and its vote.
  window.arenaReport = {
    report,
    vote,
    coefficientsFromRisks,
    arenaVote,
    arenaCoefficients,
    selectMember,
    selection: () => report.selection,
    setSelection: (method) => report.setSelection(parseSelection(method)),
    selected: () => report.selected,
    highlighted: () => report.highlighted,
    rendered: () => (report.scene ? report.scene.rendered || 0 : 0),
    timing: { script_start_ms: started, ready_ms: performance.now() },
  };
}

main();
