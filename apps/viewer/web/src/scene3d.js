// The 3D view: bodies as meshes (shapes and link poses from the server), Mightability cell clouds
// as point layers (one THREE.Points per map and effort level, so toggling is a visibility flip and
// 200k cells cost one draw call per layer), highlights of picked objects and their blockers.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { colourFor } from './dom.js';

export const LEVEL_COLOURS = {
  see: ['#16a34a', '#84cc16', '#facc15', '#f97316'],
  reach: ['#2563eb', '#06b6d4', '#a855f7', '#ec4899'],
};

const KIND_COLOURS = { furniture: '#b89572', human: '#d9a77c', robot: '#7d8799' };
const HIGHLIGHT = { picked: 0x2255ff, occluder: 0xff8800, obstructor: 0xdd0033 };

function geometryOf(shape, meshes) {
  switch (shape.type) {
    case 'box':
      return new THREE.BoxGeometry(shape.size[0], shape.size[1], shape.size[2]);
    case 'cylinder':
      return new THREE.CylinderGeometry(shape.radius, shape.radius, shape.height, 24).rotateX(Math.PI / 2);
    case 'sphere':
      return new THREE.SphereGeometry(shape.radius, 20, 14);
    case 'mesh': {
      const m = meshes[shape.mesh];
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.Float32BufferAttribute(m.vertices, 3));
      g.setIndex(m.triangles);
      g.computeVertexNormals();
      return g;
    }
    default:
      throw new Error(`unknown shape type ${shape.type}`);
  }
}

export class Scene3D {
  constructor(container, view) {
    this.container = container;
    this.view = view;
    this.entities = new Map(); // name -> { kind, meshes[], colour }
    this.pickables = [];
    this.layers = new Map(); // "agent/see" | "agent/reach/right" -> THREE.Points[level]
    this.enabled = new Set();
    this.maxLevel = 1; // Head / Arm: reach has no No_Effort cells; the panel changes it
    this.onlyLevel = false;
    this.onPick = null;
    this.highlights = new Map();

    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.setClearColor(0xf7f8fb);
    container.append(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(45, 1, 0.05, 200);
    this.camera.up.set(0, 0, 1);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.enableDamping = false;
    this.controls.addEventListener('change', () => this.render());
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8899aa, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.4);
    sun.position.set(3, -4, 6);
    this.scene.add(sun);

    this.buildBodies();
    this.buildFloor();
    if (view.perspective) this.buildClouds(view.perspective);
    this.frameCamera();
    this.installPicking();
    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
  }

  buildBodies() {
    const { bodies, meshes, agents = [] } = this.view.scene;
    const agentKind = new Map(agents.map((a) => [a.id, a.kind]));
    for (const b of bodies) {
      let entry = this.entities.get(b.entity);
      if (!entry) {
        const kind = b.kind === 'agent' ? agentKind.get(b.entity) || 'robot' : b.kind;
        const colour = KIND_COLOURS[kind] || colourFor(b.entity);
        entry = { kind, colour, meshes: [] };
        this.entities.set(b.entity, entry);
      }
      const mat = new THREE.MeshStandardMaterial({ color: entry.colour, roughness: 0.75, metalness: 0.05 });
      const mesh = new THREE.Mesh(geometryOf(b.shape, meshes), mat);
      mesh.position.set(b.p[0], b.p[1], b.p[2]);
      mesh.quaternion.set(b.q[0], b.q[1], b.q[2], b.q[3]);
      mesh.userData.entity = b.entity;
      mesh.userData.link = b.link;
      entry.meshes.push(mesh);
      this.pickables.push(mesh);
      this.scene.add(mesh);
    }
  }

  buildFloor() {
    const ws = this.view.scene.workspace;
    const sx = ws.max[0] - ws.min[0];
    const sy = ws.max[1] - ws.min[1];
    const size = Math.ceil(Math.max(sx, sy) + 2);
    const grid = new THREE.GridHelper(size, size * 2, 0xb8bfcc, 0xdde1e8);
    grid.rotateX(Math.PI / 2);
    grid.position.set((ws.max[0] + ws.min[0]) / 2, (ws.max[1] + ws.min[1]) / 2, 0);
    this.scene.add(grid);
    const box = new THREE.Box3(new THREE.Vector3(...ws.min), new THREE.Vector3(...ws.max));
    this.workspaceBox = new THREE.Box3Helper(box, 0x99a3b5);
    this.workspaceBox.visible = false;
    this.scene.add(this.workspaceBox);
  }

  cellPositions(grid, cells) {
    const [nx, ny] = grid.dims;
    const c = grid.cell;
    const pos = new Float32Array(cells.length * 3);
    for (let n = 0; n < cells.length; ++n) {
      const idx = cells[n];
      const i = idx % nx;
      const r = (idx - i) / nx;
      const j = r % ny;
      const k = (r - j) / ny;
      pos[3 * n] = grid.min[0] + (i + 0.5) * c;
      pos[3 * n + 1] = grid.min[1] + (j + 0.5) * c;
      pos[3 * n + 2] = grid.min[2] + (k + 0.5) * c;
    }
    return pos;
  }

  pointsOf(grid, cells, colour, sizeFactor = 0.55) {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(this.cellPositions(grid, cells), 3));
    const m = new THREE.PointsMaterial({
      color: colour,
      size: grid.cell * sizeFactor,
      sizeAttenuation: true,
      transparent: true,
      opacity: 0.7,
      depthWrite: false,
    });
    const p = new THREE.Points(g, m);
    p.visible = false;
    p.userData.count = cells.length;
    this.scene.add(p);
    return p;
  }

  buildClouds(persp) {
    const grid = persp.grid;
    for (const agent of persp.agents) {
      const clouds = agent.clouds || {};
      const maps = [];
      if (clouds.see) maps.push([`${agent.id}/see`, clouds.see, LEVEL_COLOURS.see]);
      for (const [side, c] of Object.entries(clouds.reach || {})) maps.push([`${agent.id}/reach/${side}`, c, LEVEL_COLOURS.reach]);
      for (const [key, c, palette] of maps) {
        const perLevel = [[], [], [], []];
        for (let n = 0; n < c.cells.length; ++n) perLevel[c.level[n]].push(c.cells[n]);
        this.layers.set(key, perLevel.map((cells, l) => this.pointsOf(grid, cells, palette[l])));
      }
    }
    this.support = this.pointsOf(grid, persp.support_cells || [], '#0f766e', 0.8);
    this.openSide = this.pointsOf(grid, persp.open_side_cells || [], '#be123c', 0.8);
  }

  /// Shows or hides one map ("agent/see", "agent/reach/right").
  setLayer(key, on) {
    if (on) this.enabled.add(key);
    else this.enabled.delete(key);
    this.applyLayers();
  }

  setLevel(maxLevel, onlyLevel) {
    this.maxLevel = maxLevel;
    this.onlyLevel = onlyLevel;
    this.applyLayers();
  }

  applyLayers() {
    for (const [key, levels] of this.layers) {
      levels.forEach((p, l) => {
        p.visible = this.enabled.has(key) && (this.onlyLevel ? l === this.maxLevel : l <= this.maxLevel);
      });
    }
    this.render();
  }

  /// Cells drawn now (for the panel and the tests).
  visibleCells() {
    let n = 0;
    for (const levels of this.layers.values()) for (const p of levels) if (p.visible) n += p.userData.count;
    return n;
  }

  setSupport(on) {
    this.support.visible = on;
    this.render();
  }
  setOpenSide(on) {
    this.openSide.visible = on;
    this.render();
  }

  clearHighlights() {
    for (const name of this.highlights.keys()) this.paint(name, null);
    this.highlights.clear();
  }

  highlight(name, role) {
    if (!this.entities.has(name)) return;
    this.highlights.set(name, role);
    this.paint(name, role);
  }

  paint(name, role) {
    const e = this.entities.get(name);
    if (!e) return;
    for (const m of e.meshes) {
      m.material.emissive.setHex(role ? HIGHLIGHT[role] : 0x000000);
      m.material.emissiveIntensity = role ? 0.65 : 0;
    }
    this.render();
  }

  setAffordances(candidates) {
    if (this.affordanceMesh) this.scene.remove(this.affordanceMesh);
    this.affordanceMesh = null;
    if (!candidates || !candidates.length) return;
    const geo = new THREE.SphereGeometry(0.018, 10, 8);
    const mat = new THREE.MeshStandardMaterial({ roughness: 0.5 });
    const inst = new THREE.InstancedMesh(geo, mat, candidates.length);
    const weights = candidates.map((c) => c.weight ?? 0);
    const lo = Math.min(...weights);
    const hi = Math.max(...weights);
    const m = new THREE.Matrix4();
    const col = new THREE.Color();
    candidates.forEach((c, n) => {
      m.makeTranslation(c.xyz[0], c.xyz[1], c.xyz[2]);
      inst.setMatrixAt(n, m);
      const w = hi > lo ? (weights[n] - lo) / (hi - lo) : 1;
      inst.setColorAt(n, col.setHSL(0.33 * w, 0.85, 0.45)); // red (low) .. green (high)
    });
    this.affordanceMesh = inst;
    this.scene.add(inst);
    this.render();
  }

  /// Moves bodies to the given poses: [{entity, link, p, q}] (plan animation).
  poseBodies(poses) {
    const byKey = new Map();
    for (const mesh of this.pickables) byKey.set(`${mesh.userData.entity}/${mesh.userData.link ?? ''}`, mesh);
    for (const b of poses) {
      const mesh = byKey.get(`${b.entity}/${b.link ?? ''}`);
      if (!mesh) continue;
      mesh.position.set(b.p[0], b.p[1], b.p[2]);
      mesh.quaternion.set(b.q[0], b.q[1], b.q[2], b.q[3]);
    }
    this.render();
  }

  frameCamera() {
    const ws = this.view.scene.workspace;
    const c = new THREE.Vector3((ws.min[0] + ws.max[0]) / 2, (ws.min[1] + ws.max[1]) / 2, 0.7);
    const r = Math.max(ws.max[0] - ws.min[0], ws.max[1] - ws.min[1]);
    this.controls.target.copy(c);
    this.camera.position.set(c.x - 0.55 * r, c.y - 0.8 * r, c.z + 0.7 * r);
    this.controls.update();
  }

  installPicking() {
    const dom = this.renderer.domElement;
    let down = null;
    dom.addEventListener('pointerdown', (e) => (down = [e.clientX, e.clientY]));
    dom.addEventListener('pointerup', (e) => {
      if (!down || Math.hypot(e.clientX - down[0], e.clientY - down[1]) > 4) return;
      const name = this.pick(e.clientX, e.clientY);
      if (this.onPick) this.onPick(name);
    });
  }

  /// The entity under a client point, or null.
  pick(clientX, clientY) {
    const r = this.renderer.domElement.getBoundingClientRect();
    const ndc = new THREE.Vector2(((clientX - r.left) / r.width) * 2 - 1, -((clientY - r.top) / r.height) * 2 + 1);
    const ray = new THREE.Raycaster();
    ray.setFromCamera(ndc, this.camera);
    const hit = ray.intersectObjects(this.pickables, false)[0];
    return hit ? hit.object.userData.entity : null;
  }

  /// Client coordinates of an entity's visible centre (tests click there).
  projectEntity(name) {
    const e = this.entities.get(name);
    if (!e) return null;
    const box = new THREE.Box3();
    for (const m of e.meshes) box.expandByObject(m);
    const p = box.getCenter(new THREE.Vector3()).project(this.camera);
    const r = this.renderer.domElement.getBoundingClientRect();
    return { x: r.left + ((p.x + 1) / 2) * r.width, y: r.top + ((1 - p.y) / 2) * r.height };
  }

  resize() {
    const w = this.container.clientWidth || 640;
    const h = this.container.clientHeight || 480;
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  render() {
    this.renderer.render(this.scene, this.camera);
  }
}
