// The 3D scene of the report: occupied voxels (one instanced mesh), non-insertion zones, bounds, start and
// goal, the RRT-Rope seed path, every Pareto trajectory (thin, in its objective colour) and the selected one
// (a thick tube coloured by speed). Orbit / pan / zoom with OrbitControls; rendering on demand.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { heightColor, speedColor } from './colors.js';
import { visibleVoxels } from './voxels.js';

/** A polyline through given points, parametrised by point index (so that tube ring i sits at point i). */
class IndexedPath extends THREE.Curve {
  constructor(points) {
    super();
    this.points = points;
  }
  getPoint(t, target = new THREE.Vector3()) {
    const n = this.points.length - 1;
    const x = Math.min(Math.max(t, 0), 1) * n;
    const i = Math.min(Math.floor(x), n - 1);
    return target.copy(this.points[i]).lerp(this.points[i + 1], x - i);
  }
  getPointAt(u, target) { return this.getPoint(u, target); }
  getTangent(t, target = new THREE.Vector3()) {
    const n = this.points.length - 1;
    const i = Math.min(Math.round(Math.min(Math.max(t, 0), 1) * n), n);
    const a = this.points[Math.max(i - 1, 0)];
    const b = this.points[Math.min(i + 1, n)];
    target.subVectors(b, a);
    if (target.lengthSq() === 0) target.set(1, 0, 0);
    return target.normalize();
  }
  getTangentAt(u, target) { return this.getTangent(u, target); }
}

function tube(points, radius, colors) {
  const path = new IndexedPath(points);
  const radial = 8;
  const geometry = new THREE.TubeGeometry(path, points.length - 1, radius, radial, false);
  if (colors) {
    const c = new Float32Array(points.length * (radial + 1) * 3);
    for (let i = 0; i < points.length; ++i)
      for (let r = 0; r <= radial; ++r) c.set(colors[i], 3 * (i * (radial + 1) + r));
    geometry.setAttribute('color', new THREE.BufferAttribute(c, 3));
  }
  return geometry;
}

export class ReportScene {
  /**
   * `container`: the element to fill. `model`: {result, report, profiles, colors}. `onPick(i)`: a trajectory
   * was clicked in the scene.
   */
  constructor(container, model, onPick) {
    this.container = container;
    this.model = model;
    this.onPick = onPick;
    this.selected = -1;
    this.highlighted = -1;
    const { result } = model;
    const min = new THREE.Vector3(...result.bounds.min);
    const max = new THREE.Vector3(...result.bounds.max);
    this.center = min.clone().add(max).multiplyScalar(0.5);
    this.diagonal = min.distanceTo(max);

    this.renderer = new THREE.WebGLRenderer({ antialias: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.setClearColor(0x161a22);
    container.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(40, 1, this.diagonal * 1e-3, this.diagonal * 20);
    this.camera.up.set(0, 0, 1);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.enableDamping = true;
    this.resetView();
    this.controls.addEventListener('change', () => this.requestRender());

    this.scene.add(new THREE.AmbientLight(0xffffff, 1.2));
    const sun = new THREE.DirectionalLight(0xffffff, 2.0);
    sun.position.set(0.6, -0.4, 1.0);
    this.scene.add(sun);

    this.layers = {};
    this.layers.voxels = this.buildVoxels();
    this.layers.zones = this.buildZones();
    this.layers.bounds = new THREE.Box3Helper(new THREE.Box3(min, max), 0x58627a);
    this.layers.endpoints = this.buildEndpoints();
    this.layers.seed = this.buildSeedPath();
    this.layers.front = this.buildFront();
    this.layers.selected = new THREE.Group();
    this.layers.mission = this.buildMission();
    for (const layer of Object.values(this.layers)) this.scene.add(layer);
    this.marker = new THREE.Mesh(new THREE.SphereGeometry(this.tubeRadius() * 2.2, 16, 12), new THREE.MeshBasicMaterial({ color: 0xffffff }));
    this.marker.visible = false;
    this.scene.add(this.marker);

    this.installPicking();
    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
  }

  /**
   * The initial view: the box around start, goal and every trajectory, seen from the side of the
   * start-goal line, 35 degrees above the horizon, filling the view.
   */
  resetView() {
    const { result } = this.model;
    const box = new THREE.Box3();
    box.expandByPoint(new THREE.Vector3(...result.start.position));
    box.expandByPoint(new THREE.Vector3(...result.goal.position));
    for (const p of this.model.profiles) for (const s of p.samples) box.expandByPoint(new THREE.Vector3(...s.position));
    const target = box.getCenter(new THREE.Vector3());
    const radius = Math.max(box.getSize(new THREE.Vector3()).length() * 0.5 * 1.3, 10);
    const along = new THREE.Vector3(...result.goal.position).sub(new THREE.Vector3(...result.start.position));
    along.z = 0;
    if (along.lengthSq() === 0) along.set(1, 0, 0);
    along.normalize();
    const side = new THREE.Vector3(along.y, -along.x, 0);
    const elevation = (35 * Math.PI) / 180;
    const view = side.multiplyScalar(Math.cos(elevation)).addScaledVector(along, -0.35).add(new THREE.Vector3(0, 0, Math.sin(elevation))).normalize();
    const distance = radius / Math.sin(((this.camera.fov / 2) * Math.PI) / 180);
    this.camera.position.copy(target).addScaledVector(view, distance);
    this.controls.target.copy(target);
    this.controls.update();
    this.requestRender();
  }

  tubeRadius() { return Math.max(0.12, this.diagonal * 0.0022); }

  buildVoxels() {
    const { voxels } = this.model.report;
    const group = new THREE.Group();
    const idx = voxels.indices;
    const keep = visibleVoxels(idx);
    this.voxelCount = { drawn: keep.length, embedded: voxels.count };
    if (keep.length === 0) return group;
    const r = voxels.resolution;
    const [oi, oj, ok] = voxels.origin;
    let zlo = Infinity;
    let zhi = -Infinity;
    for (const v of keep) {
      zlo = Math.min(zlo, idx[3 * v + 2]);
      zhi = Math.max(zhi, idx[3 * v + 2]);
    }
    const mesh = new THREE.InstancedMesh(new THREE.BoxGeometry(r, r, r), new THREE.MeshLambertMaterial(), keep.length);
    const m = new THREE.Matrix4();
    const color = new THREE.Color();
    keep.forEach((v, n) => {
      const i = idx[3 * v];
      const j = idx[3 * v + 1];
      const k = idx[3 * v + 2];
      m.makeTranslation((oi + i + 0.5) * r, (oj + j + 0.5) * r, (ok + k + 0.5) * r);
      mesh.setMatrixAt(n, m);
      mesh.setColorAt(n, color.setRGB(...heightColor(zhi > zlo ? (k - zlo) / (zhi - zlo) : 0.5)));
    });
    mesh.instanceMatrix.needsUpdate = true;
    mesh.instanceColor.needsUpdate = true;
    mesh.computeBoundingSphere();
    group.add(mesh);
    return group;
  }

  buildZones() {
    const group = new THREE.Group();
    for (const z of this.model.result.zones) {
      const h = z.half_extents;
      const geometry = new THREE.BoxGeometry(2 * h[0], 2 * h[1], 2 * h[2]);
      const R = z.rotation;
      const matrix = new THREE.Matrix4().set(
        R[0][0], R[0][1], R[0][2], z.center[0],
        R[1][0], R[1][1], R[1][2], z.center[1],
        R[2][0], R[2][1], R[2][2], z.center[2],
        0, 0, 0, 1);
      const box = new THREE.Mesh(geometry, new THREE.MeshBasicMaterial({ color: 0xff9f1c, transparent: true, opacity: 0.16, depthWrite: false, side: THREE.DoubleSide }));
      const edges = new THREE.LineSegments(new THREE.EdgesGeometry(geometry), new THREE.LineBasicMaterial({ color: 0xffb347 }));
      for (const o of [box, edges]) {
        o.matrixAutoUpdate = false;
        o.matrix.copy(matrix);
        group.add(o);
      }
    }
    return group;
  }

  buildEndpoints() {
    const group = new THREE.Group();
    const radius = this.tubeRadius() * 4;
    for (const [end, color] of [['start', 0x2ecc71], ['goal', 0xff4d4d]]) {
      const s = new THREE.Mesh(new THREE.SphereGeometry(radius, 24, 16), new THREE.MeshLambertMaterial({ color, emissive: color, emissiveIntensity: 0.35 }));
      s.position.set(...this.model.result[end].position);
      group.add(s);
    }
    return group;
  }

  buildSeedPath() {
    const group = new THREE.Group();
    const pts = this.model.result.seed_path.map((p) => new THREE.Vector3(...p));
    if (pts.length < 2) return group;
    const line = new THREE.Line(new THREE.BufferGeometry().setFromPoints(pts),
      new THREE.LineDashedMaterial({ color: 0xc8d0e0, dashSize: this.diagonal * 0.01, gapSize: this.diagonal * 0.006 }));
    line.computeLineDistances();
    group.add(line);
    return group;
  }

  /**
   * A simulated mission (result.mission, `arena mission`, docs/mission.md), when present: the flown path as an
   * orange tube, each adopted replan's chosen trajectory as a thin yellow line from a small sphere where it
   * started.
   */
  buildMission() {
    const group = new THREE.Group();
    const mission = this.model.result.mission;
    if (!mission || !mission.flown || mission.flown.rows.length < 2) return group;
    const cols = mission.flown.columns;
    const [ix, iy, iz] = ['x', 'y', 'z'].map((c) => cols.indexOf(c));
    const flown = mission.flown.rows.map((r) => new THREE.Vector3(r[ix], r[iy], r[iz]));
    group.add(new THREE.Mesh(tube(flown, this.tubeRadius() * 1.4),
      new THREE.MeshLambertMaterial({ color: 0xff8c1a, emissive: 0xff8c1a, emissiveIntensity: 0.3, transparent: true, opacity: 0.75 })));
    const dot = new THREE.SphereGeometry(this.tubeRadius() * 1.8, 12, 8);
    const dotMaterial = new THREE.MeshBasicMaterial({ color: 0xffd166 });
    for (const replan of mission.replans) {
      if (!replan.adopted || !replan.chosen) continue;
      const pts = replan.chosen.samples.map((r) => new THREE.Vector3(r[1], r[2], r[3]));
      group.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(pts),
        new THREE.LineBasicMaterial({ color: 0xffd166, transparent: true, opacity: 0.7 })));
      const m = new THREE.Mesh(dot, dotMaterial);
      m.position.set(...replan.start.position);
      group.add(m);
    }
    return group;
  }

  buildFront() {
    const group = new THREE.Group();
    this.lines = this.model.profiles.map((p, i) => {
      const pts = p.samples.map((s) => new THREE.Vector3(...s.position));
      const line = new THREE.Line(new THREE.BufferGeometry().setFromPoints(pts),
        new THREE.LineBasicMaterial({ color: new THREE.Color(...this.model.colors[i]), transparent: true, opacity: 0.9 }));
      line.userData.index = i;
      group.add(line);
      return line;
    });
    return group;
  }

  /** The voted trajectory: a thick tube coloured by speed (0 .. v_max). */
  setSelected(index) {
    this.selected = index;
    this.rebuildTubes();
  }

  /** A trajectory picked in a panel: a thinner white tube, the other lines dimmed. */
  setHighlighted(index) {
    this.highlighted = index;
    this.rebuildTubes();
  }

  rebuildTubes() {
    const group = this.layers.selected;
    for (const child of [...group.children]) {
      group.remove(child);
      child.geometry.dispose();
      child.material.dispose();
    }
    const vmax = this.model.result.parameters.limits.max_speed;
    if (this.selected >= 0) {
      const p = this.model.profiles[this.selected];
      const pts = p.samples.map((s) => new THREE.Vector3(...s.position));
      const colors = p.samples.map((s) => speedColor(s.speed, vmax));
      group.add(new THREE.Mesh(tube(pts, this.tubeRadius(), colors), new THREE.MeshBasicMaterial({ vertexColors: true })));
    }
    if (this.highlighted >= 0 && this.highlighted !== this.selected) {
      const p = this.model.profiles[this.highlighted];
      const pts = p.samples.map((s) => new THREE.Vector3(...s.position));
      group.add(new THREE.Mesh(tube(pts, this.tubeRadius() * 0.6), new THREE.MeshBasicMaterial({ color: 0xfff3b0 })));
    }
    this.lines.forEach((line, i) => {
      line.material.opacity = this.highlighted < 0 || i === this.highlighted ? 0.9 : 0.3;
      line.visible = i !== this.selected;
    });
    this.requestRender();
  }

  setLayer(name, visible) {
    if (this.layers[name]) this.layers[name].visible = visible;
    this.requestRender();
  }

  /** A white dot on the selected trajectory (profile hover), or none. */
  setMarker(position) {
    this.marker.visible = Boolean(position);
    if (position) this.marker.position.set(...position);
    this.requestRender();
  }

  installPicking() {
    const raycaster = new THREE.Raycaster();
    raycaster.params.Line.threshold = this.diagonal * 0.006;
    let down = null;
    const canvas = this.renderer.domElement;
    canvas.addEventListener('pointerdown', (e) => { down = [e.clientX, e.clientY]; });
    canvas.addEventListener('pointerup', (e) => {
      if (!down || Math.hypot(e.clientX - down[0], e.clientY - down[1]) > 4) return;
      const rect = canvas.getBoundingClientRect();
      const ndc = new THREE.Vector2(((e.clientX - rect.left) / rect.width) * 2 - 1, -((e.clientY - rect.top) / rect.height) * 2 + 1);
      raycaster.setFromCamera(ndc, this.camera);
      const targets = this.layers.front.visible ? this.lines.filter((l) => l.visible) : [];
      const hit = raycaster.intersectObjects(targets, false)[0];
      this.onPick(hit ? hit.object.userData.index : -1);
    });
  }

  resize() {
    const w = Math.max(this.container.clientWidth, 1);
    const h = Math.max(this.container.clientHeight, 1);
    this.renderer.setSize(w, h, false);
    this.renderer.domElement.style.width = '100%';
    this.renderer.domElement.style.height = '100%';
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.requestRender();
  }

  requestRender() {
    if (this.pending) return;
    this.pending = requestAnimationFrame(() => {
      this.pending = 0;
      if (this.controls.update()) this.requestRender();  // damping still moving
      this.renderer.render(this.scene, this.camera);
      this.rendered = (this.rendered || 0) + 1;
    });
  }
}
