// The front panel: the Pareto front as a 3D scatter in the normalised objective cube (time, safety,
// energy; each axis from the front's best to its worst value) with its shadows on the three back walls,
// and the three 2D projections as SVG scatter plots in the objectives' units. Hover shows a trajectory's
// metrics; a click highlights it (in the scene too).
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { el, frame, range } from './plots.js';
import { css, normalisedObjectives } from './colors.js';

const AXES = [
  { key: 'time', label: 'time (s)', scale: 1 },
  { key: 'safety', label: 'safety', scale: 1 },
  { key: 'energy', label: 'energy (kJ)', scale: 1e-3 },
];

export class FrontPanel {
  /** `model`: {objectives, colors}; `hooks`: {tooltip(i, event), hideTooltip(), pick(i)}. */
  constructor(scatterEl, projectionsEl, model, hooks) {
    this.model = model;
    this.hooks = hooks;
    this.selected = -1;
    this.highlighted = -1;
    this.svgs = [[0, 1], [0, 2], [1, 2]].map(([a, b]) => {
      const svg = el('svg', { class: 'projection', 'data-axes': `${AXES[a].key}-${AXES[b].key}` });
      projectionsEl.appendChild(svg);
      return { svg, a, b };
    });
    this.drawProjections();
    try {
      this.build3d(scatterEl);
    } catch (e) {
      scatterEl.textContent = `3D scatter unavailable (${e.message})`;
    }
  }

  build3d(container) {
    const n = this.model.objectives.length;
    this.container = container;
    this.renderer = new THREE.WebGLRenderer({ antialias: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.setClearColor(0xffffff);
    container.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(35, 1, 0.01, 20);
    this.camera.up.set(0, 0, 1);
    this.camera.position.set(2.3, -1.6, 1.5);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.target.set(0.5, 0.5, 0.45);
    this.controls.addEventListener('change', () => this.render());
    this.controls.update();
    // The unit cube, its three back walls and the axes (origin = best on every objective).
    const cube = new THREE.LineSegments(new THREE.EdgesGeometry(new THREE.BoxGeometry(1, 1, 1)), new THREE.LineBasicMaterial({ color: 0xc5cad3 }));
    cube.position.set(0.5, 0.5, 0.5);
    this.scene.add(cube);
    const axisColors = [0xd62728, 0x2ca02c, 0x1f5fd6];
    [[1, 0, 0], [0, 1, 0], [0, 0, 1]].forEach((d, i) => {
      const g = new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(0, 0, 0), new THREE.Vector3(...d).multiplyScalar(1.08)]);
      this.scene.add(new THREE.Line(g, new THREE.LineBasicMaterial({ color: axisColors[i] })));
    });
    this.labels = AXES.map((a, i) => {
      const div = document.createElement('div');
      div.className = 'axis-label';
      div.style.color = css(new THREE.Color(axisColors[i]).toArray());
      div.textContent = a.label;
      container.appendChild(div);
      return { div, at: new THREE.Vector3(...[[1.15, 0, 0], [0, 1.15, 0], [0, 0, 1.12]][i]) };
    });
    const norm = normalisedObjectives(this.model.objectives);
    this.positions = norm.map((f) => new THREE.Vector3(f[0], f[1], f[2]));
    const sphere = new THREE.SphereGeometry(0.028, 16, 12);
    this.points = new THREE.InstancedMesh(sphere, new THREE.MeshBasicMaterial(), n);
    const shadows = new THREE.InstancedMesh(new THREE.SphereGeometry(0.012, 8, 6), new THREE.MeshBasicMaterial({ color: 0xb8bec9 }), 3 * n);
    const m = new THREE.Matrix4();
    this.positions.forEach((p, i) => {
      this.points.setMatrixAt(i, m.makeTranslation(p.x, p.y, p.z));
      this.points.setColorAt(i, new THREE.Color(...this.model.colors[i]));
      // shadows on the walls x = 1 (safety-energy), y = 1 (time-energy), z = 0 (time-safety)
      shadows.setMatrixAt(3 * i, m.makeTranslation(1, p.y, p.z));
      shadows.setMatrixAt(3 * i + 1, m.makeTranslation(p.x, 1, p.z));
      shadows.setMatrixAt(3 * i + 2, m.makeTranslation(p.x, p.y, 0));
    });
    this.points.instanceColor.needsUpdate = true;
    this.scene.add(this.points, shadows);
    this.ring = new THREE.LineSegments(new THREE.EdgesGeometry(new THREE.OctahedronGeometry(0.06)), new THREE.LineBasicMaterial({ color: 0x111111 }));
    this.halo = new THREE.Mesh(new THREE.SphereGeometry(0.045, 16, 12), new THREE.MeshBasicMaterial({ color: 0xe0a800, transparent: true, opacity: 0.55 }));
    this.ring.visible = this.halo.visible = false;
    this.scene.add(this.ring, this.halo);

    const raycaster = new THREE.Raycaster();
    const canvas = this.renderer.domElement;
    const pickAt = (e) => {
      const rect = canvas.getBoundingClientRect();
      raycaster.setFromCamera(new THREE.Vector2(((e.clientX - rect.left) / rect.width) * 2 - 1, -((e.clientY - rect.top) / rect.height) * 2 + 1), this.camera);
      const hit = raycaster.intersectObject(this.points, false)[0];
      return hit ? hit.instanceId : -1;
    };
    canvas.addEventListener('pointermove', (e) => {
      const i = pickAt(e);
      if (i >= 0) this.hooks.tooltip(i, e);
      else this.hooks.hideTooltip();
    });
    canvas.addEventListener('pointerleave', () => this.hooks.hideTooltip());
    let down = null;
    canvas.addEventListener('pointerdown', (e) => { down = [e.clientX, e.clientY]; });
    canvas.addEventListener('pointerup', (e) => {
      if (down && Math.hypot(e.clientX - down[0], e.clientY - down[1]) <= 4) this.hooks.pick(pickAt(e));
    });
    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
  }

  resize() {
    const w = Math.max(this.container.clientWidth, 1);
    const h = Math.max(this.container.clientHeight, 1);
    this.renderer.setSize(w, h, false);
    this.renderer.domElement.style.width = '100%';
    this.renderer.domElement.style.height = '100%';
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  render() {
    if (!this.renderer || this.pending) return;
    this.pending = requestAnimationFrame(() => {
      this.pending = 0;
      this.renderer.render(this.scene, this.camera);
      const w = this.container.clientWidth;
      const h = this.container.clientHeight;
      for (const { div, at } of this.labels) {
        const p = at.clone().project(this.camera);
        div.style.left = `${((p.x + 1) / 2) * w}px`;
        div.style.top = `${((1 - p.y) / 2) * h}px`;
      }
    });
  }

  update(selected, highlighted) {
    this.selected = selected;
    this.highlighted = highlighted;
    if (this.ring) {
      this.ring.visible = selected >= 0;
      if (selected >= 0) this.ring.position.copy(this.positions[selected]);
      this.halo.visible = highlighted >= 0;
      if (highlighted >= 0) this.halo.position.copy(this.positions[highlighted]);
      this.render();
    }
    this.drawProjections();
  }

  drawProjections() {
    const f = this.model.objectives;
    for (const { svg, a, b } of this.svgs) {
      const xs = f.map((o) => o[a] * AXES[a].scale);
      const ys = f.map((o) => o[b] * AXES[b].scale);
      const { sx, sy, g } = frame(svg, { x: range(xs), y: range(ys), xLabel: AXES[a].label, yLabel: AXES[b].label, width: 230, height: 200 });
      const order = f.map((_, i) => i).sort((i, j) => (i === this.selected) - (j === this.selected) || (i === this.highlighted) - (j === this.highlighted));
      for (const i of order) {
        const c = el('circle', {
          cx: sx(xs[i]), cy: sy(ys[i]), r: i === this.highlighted ? 6.5 : 4.5, fill: css(this.model.colors[i]),
          class: `pt${i === this.selected ? ' selected' : ''}${i === this.highlighted ? ' highlighted' : ''}`, 'data-index': i,
        }, g);
        c.addEventListener('pointerenter', (e) => this.hooks.tooltip(i, e));
        c.addEventListener('pointermove', (e) => this.hooks.tooltip(i, e));
        c.addEventListener('pointerleave', () => this.hooks.hideTooltip());
        c.addEventListener('click', () => this.hooks.pick(i));
      }
    }
  }
}
