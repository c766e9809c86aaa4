// faultline view: draws the scene embedded in the page (base frame, z up).
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const T0 = performance.now();
const S = JSON.parse(document.getElementById('faultline-scene').textContent);
const timing = { parse: performance.now() - T0 };
const n = S.dof;
const $ = (id) => document.getElementById(id);

// ---------- state (also what the URL fragment sets) ----------
const state = {
  joint: S.worst_joint || 1, // 1..n
  t: 1,
  mode: 'visual', // visual | collision | objects
  ghost: true,
  paths: true,
  loopIndex: null, // which loop the arm is on (null: the start)
  loopSample: [], // per loop, the sample index
};
window.faultlineView = { scene: S, state };

// ---------- three.js set-up ----------
const canvas = $('canvas');
const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
const scene = new THREE.Scene();
scene.background = new THREE.Color(0xf4f5f7);
const camera = new THREE.PerspectiveCamera(40, 1, 0.001, 1000);
scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8f99, 1.6));
const sun = new THREE.DirectionalLight(0xffffff, 1.6);
scene.add(sun);
const fill = new THREE.DirectionalLight(0xffffff, 0.6);
scene.add(fill);

// ---------- small math on the scene's poses ----------
const V = (a) => new THREE.Vector3(a[0], a[1], a[2]);
function matOf(pose) {
  const m = new THREE.Matrix4();
  m.compose(V(pose.p), new THREE.Quaternion(pose.r[0], pose.r[1], pose.r[2], pose.r[3]), new THREE.Vector3(1, 1, 1));
  return m;
}
function matOfFlat(a, k) {
  const o = 7 * k;
  return matOf({ p: [a[o], a[o + 1], a[o + 2]], r: [a[o + 3], a[o + 4], a[o + 5], a[o + 6]] });
}

// The size of the robot: link origins and mesh bounds.
const box = new THREE.Box3();
S.links.forEach((l) => box.expandByPoint(V(l.pose.p)));
for (const l of S.links) {
  const m = matOf(l.pose);
  for (const s of [...l.visual, ...l.collision]) {
    if (s.type !== 'mesh') continue;
    const d = S.meshes[s.mesh];
    const b = new THREE.Box3(V(d.min), V(d.max)).applyMatrix4(matOf(s.pose)).applyMatrix4(m);
    box.union(b);
  }
}
for (const l of S.links) {
  if (!l.ellipsoid) continue;
  const c = V(l.ellipsoid.pose.p).applyMatrix4(matOf(l.pose));
  const r = Math.max(...l.ellipsoid.radii);
  box.expandByPoint(c.clone().addScalar(r)).expandByPoint(c.clone().addScalar(-r));
}
// the scene's bounded obstacles (not a half-space) are in the picture too
for (const o of S.obstacles || []) {
  let b = null;
  if (o.type === 'box') b = new THREE.Box3(V(o.size).multiplyScalar(-0.5), V(o.size).multiplyScalar(0.5));
  else if (o.type === 'sphere') b = new THREE.Box3().setFromCenterAndSize(new THREE.Vector3(), new THREE.Vector3(1, 1, 1).multiplyScalar(2 * o.radius));
  else if (o.type === 'cylinder' || o.type === 'capsule') b = new THREE.Box3(new THREE.Vector3(-o.radius, -o.radius, -o.length / 2 - (o.type === 'capsule' ? o.radius : 0)), new THREE.Vector3(o.radius, o.radius, o.length / 2 + (o.type === 'capsule' ? o.radius : 0)));
  else if (o.type === 'mesh' || o.type === 'triangles') b = new THREE.Box3(V(S.meshes[o.mesh].min), V(S.meshes[o.mesh].max));
  if (b) box.union(b.applyMatrix4(matOf(o.pose)));
}
if (box.isEmpty()) box.expandByPoint(new THREE.Vector3());
const centre = box.getCenter(new THREE.Vector3());
const radius = Math.max(box.getSize(new THREE.Vector3()).length() / 2, 0.05);
const thick = radius * 0.012; // drawn thickness of curves and skeletons

// ---------- meshes: 16-bit positions over the bounds, u16/u32 indices ----------
function bytesOf(b64) {
  const s = atob(b64);
  const out = new Uint8Array(s.length);
  for (let i = 0; i < s.length; i++) out[i] = s.charCodeAt(i);
  return out;
}
const geometryCache = new Map();
function meshGeometry(i) {
  if (geometryCache.has(i)) return geometryCache.get(i);
  const d = S.meshes[i];
  const raw = new Uint16Array(bytesOf(d.positions).buffer);
  const pos = new Float32Array(raw.length);
  for (let k = 0; k < raw.length; k++) {
    const a = k % 3;
    pos[k] = d.min[a] + (raw[k] / 65535) * (d.max[a] - d.min[a]);
  }
  const ib = bytesOf(d.indices).buffer;
  const idx = d.index_bits === 32 ? new Uint32Array(ib) : new Uint16Array(ib);
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(pos, 3));
  g.setIndex(new THREE.BufferAttribute(idx, 1));
  g.computeVertexNormals();
  geometryCache.set(i, g);
  return g;
}
const unitSphere = new THREE.SphereGeometry(1, 24, 16);
const unitCylinder = new THREE.CylinderGeometry(1, 1, 1, 16).rotateX(Math.PI / 2); // along z
const zAxis = new THREE.Vector3(0, 0, 1);

// The matrix of a unit cylinder (along z) stretched from a to b with radius r.
function segmentMatrix(a, b, r) {
  const d = new THREE.Vector3().subVectors(b, a);
  const len = d.length();
  const q = new THREE.Quaternion();
  if (len > 0) q.setFromUnitVectors(zAxis, d.clone().divideScalar(len));
  return new THREE.Matrix4().compose(a.clone().addScaledVector(d, 0.5), q, new THREE.Vector3(r, r, Math.max(len, 1e-9)));
}
const ballMatrix = (p, r) => new THREE.Matrix4().compose(p, new THREE.Quaternion(), new THREE.Vector3(r, r, r));

// Many small parts (link segments, curve objects, points, ellipsoids) are drawn as one
// instanced mesh per arm and mode: a long chain costs a few draw calls, not thousands.
class Layer {
  constructor(geometry, material) { this.geometry = geometry; this.material = material; this.items = []; }
  add(link, local) { this.items.push({ link, local }); }
  build() {
    this.mesh = new THREE.InstancedMesh(this.geometry, this.material, Math.max(this.items.length, 1));
    this.mesh.count = this.items.length;
    this.mesh.frustumCulled = false;
    scene.add(this.mesh);
  }
  // poses: link matrices; colour(k): a THREE.Color or null; shown(k): whether link k is drawn
  update(poses, colour, shown, visible) {
    this.mesh.visible = visible && this.items.length > 0;
    if (!this.mesh.visible) return;
    const m = new THREE.Matrix4();
    const zero = new THREE.Matrix4().makeScale(0, 0, 0);
    this.items.forEach((it, x) => {
      this.mesh.setMatrixAt(x, shown(it.link) ? m.multiplyMatrices(poses[it.link], it.local) : zero);
      const c = colour(it.link);
      if (c) this.mesh.setColorAt(x, c);
    });
    this.mesh.instanceMatrix.needsUpdate = true;
    if (this.mesh.instanceColor) this.mesh.instanceColor.needsUpdate = true;
  }
}

// A shape of link k: meshes and primitives into the link's group, curves and points into layers.
function addShape(s, k, material, group, layers) {
  const pose = matOf(s.pose);
  let o = null;
  switch (s.type) {
    case 'mesh': o = new THREE.Mesh(meshGeometry(s.mesh), material); break;
    case 'box': o = new THREE.Mesh(new THREE.BoxGeometry(s.size[0], s.size[1], s.size[2]), material); break;
    case 'sphere': o = new THREE.Mesh(unitSphere, material); o.scale.setScalar(s.radius); break;
    case 'ellipsoid': o = new THREE.Mesh(unitSphere, material); o.scale.set(s.radii[0], s.radii[1], s.radii[2]); break;
    case 'cylinder': o = new THREE.Mesh(unitCylinder, material); o.scale.set(s.radius, s.radius, s.length); break;
    case 'capsule': o = new THREE.Mesh(new THREE.CapsuleGeometry(s.radius, s.length, 6, 16).rotateX(Math.PI / 2), material); break;
    case 'polyline':
      for (let x = 0; x + 1 < s.points.length; x++) layers.cyl.add(k, pose.clone().multiply(segmentMatrix(V(s.points[x]), V(s.points[x + 1]), thick)));
      if (n <= 200) for (const p of s.points) layers.ball.add(k, pose.clone().multiply(ballMatrix(V(p), thick * 1.3)));
      return;
    case 'points':
      for (const p of s.points) layers.ball.add(k, pose.clone().multiply(ballMatrix(V(p), thick * 2.5)));
      return;
    default: return;
  }
  const wrap = new THREE.Group();
  wrap.applyMatrix4(pose);
  wrap.add(o);
  group.add(wrap);
}

// What a link shows in a mode (falling back when a robot file has none of that kind).
function shapesFor(l, mode) {
  if (mode === 'visual') return l.visual.length ? l.visual : (l.objects.length ? l.objects : l.collision);
  if (mode === 'collision') return l.collision.length ? l.collision : (l.objects.length ? l.objects : l.visual);
  return l.objects;
}
const MODES = ['visual', 'collision', 'objects'];

// ---------- the two arms: before (solid, coloured by share) and after (ghost) ----------
function makeArm(ghost) {
  const groups = [];
  const materials = [];
  const layerMaterial = ghost
    ? new THREE.MeshStandardMaterial({ color: 0x3d7be0, transparent: true, opacity: 0.3, depthWrite: false, roughness: 0.6 })
    : new THREE.MeshStandardMaterial({ color: 0xffffff, roughness: 0.55, metalness: 0.05 });
  const layers = {};
  for (const mode of MODES) layers[mode] = { cyl: new Layer(unitCylinder, layerMaterial), ball: new Layer(unitSphere, layerMaterial) };
  for (const l of S.links) {
    const material = ghost ? layerMaterial.clone() : new THREE.MeshStandardMaterial({ color: 0xb8bcc4, roughness: 0.55, metalness: 0.05 });
    const g = new THREE.Group();
    g.matrixAutoUpdate = false;
    const parts = {};
    for (const mode of MODES) {
      const p = new THREE.Group();
      for (const s of shapesFor(l, mode)) addShape(s, l.link, material, p, layers[mode]);
      if (mode === 'objects' && l.ellipsoid && l.link > 0) {
        const r = l.ellipsoid.radii.map((x) => Math.max(x, 1e-4));
        layers[mode].ball.add(l.link, matOf(l.ellipsoid.pose).multiply(new THREE.Matrix4().makeScale(r[0], r[1], r[2])));
      }
      // the link's segment where it has nothing else to show (D-H arms), and with its objects
      if (mode === 'objects' || !shapesFor(l, mode).length) layers[mode].cyl.add(l.link, segmentMatrix(V(l.segment[0]), V(l.segment[1]), thick));
      p.visible = false;
      g.add(p);
      parts[mode] = p;
    }
    g.userData.parts = parts;
    scene.add(g);
    groups.push(g);
    materials.push(material);
  }
  for (const mode of MODES) { layers[mode].cyl.build(); layers[mode].ball.build(); }
  return { groups, materials, layers, ghost };
}
const T1 = performance.now();
const solid = makeArm(false);
const ghost = makeArm(true);
timing.build = performance.now() - T1;

// Base axes, ground grid, gravity.
const axes = new THREE.AxesHelper(radius * 0.35);
scene.add(axes);
// Up is against gravity (the base's z when there is none); the grid is the ground
// plane perpendicular to it, under the robot.
const gravity = V(S.gravity);
const up = gravity.length() > 0 ? gravity.clone().normalize().negate() : new THREE.Vector3(0, 0, 1);
camera.up.copy(up);
const gridSize = Math.pow(10, Math.ceil(Math.log10(radius * 3)));
const grid = new THREE.GridHelper(gridSize, 20, 0x9aa1ab, 0xd3d7dd); // in its x-z plane, normal y
grid.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), up);
const corners = [];
for (let a = 0; a < 8; a++) corners.push(new THREE.Vector3(a & 1 ? box.max.x : box.min.x, a & 2 ? box.max.y : box.min.y, a & 4 ? box.max.z : box.min.z));
const low = Math.min(0, ...corners.map((c) => c.dot(up)));
grid.position.copy(up).multiplyScalar(low);
scene.add(grid);
if (gravity.length() > 0) {
  const dir = up.clone().negate();
  const from = centre.clone().addScaledVector(new THREE.Vector3(1, 0, 0), radius * 1.1).addScaledVector(dir, -radius * 0.3);
  scene.add(new THREE.ArrowHelper(dir, from, radius * 0.5, 0x7b1fa2, radius * 0.1, radius * 0.05));
}

// Joint axis of the selected joint, and the swept paths.
const axisLine = new THREE.Line(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: 0xc62828 }));
axisLine.frustumCulled = false;
scene.add(axisLine);
const pathLines = new THREE.LineSegments(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: 0xe65100 }));
pathLines.frustumCulled = false;
scene.add(pathLines);

// ---------- the scene's obstacles (with --scene): translucent grey-blue, base frame ----------
const obstacles = S.obstacles || [];
const obstacleMaterial = new THREE.MeshStandardMaterial({ color: 0x8296b4, transparent: true, opacity: 0.35, depthWrite: false, roughness: 0.7, side: THREE.DoubleSide });
const planeMaterial = obstacleMaterial.clone();
planeMaterial.opacity = 0.18;
const obstacleEdges = new THREE.LineBasicMaterial({ color: 0x5d6f8c, transparent: true, opacity: 0.6 });
for (const o of obstacles) {
  let g = null;
  switch (o.type) {
    case 'box': g = new THREE.BoxGeometry(o.size[0], o.size[1], o.size[2]); break;
    case 'sphere': g = new THREE.SphereGeometry(o.radius, 32, 20); break;
    case 'cylinder': g = new THREE.CylinderGeometry(o.radius, o.radius, o.length, 32).rotateX(Math.PI / 2); break;
    case 'capsule': g = new THREE.CapsuleGeometry(o.radius, o.length, 8, 24).rotateX(Math.PI / 2); break;
    case 'mesh': case 'triangles': g = meshGeometry(o.mesh); break;
    case 'half-space': {
      // a 4 m square on its plane (the solid side is behind the normal)
      g = new THREE.PlaneGeometry(4, 4);
      g.applyQuaternion(new THREE.Quaternion().setFromUnitVectors(zAxis, V(o.normal).normalize()));
      break;
    }
    default: continue;
  }
  const m = new THREE.Mesh(g, o.type === 'half-space' ? planeMaterial : obstacleMaterial);
  m.renderOrder = 1;
  const wrap = new THREE.Group();
  wrap.applyMatrix4(matOf(o.pose));
  wrap.add(m);
  if (o.type === 'box' || o.type === 'half-space') wrap.add(new THREE.LineSegments(new THREE.EdgesGeometry(g), obstacleEdges));
  wrap.userData.obstacle = o.name;
  scene.add(wrap);
}
const hasClearance = S.joints.some((j) => j.clearance);
const mm = (x) => (x === null || x === undefined ? '—' : (x * 1e3).toFixed(1));

// ---------- configuration: link poses of the start or of a loop sample ----------
function currentPoses() {
  if (state.loopIndex !== null && S.self_motion) {
    const L = S.self_motion.loops[state.loopIndex];
    const s = state.loopSample[state.loopIndex];
    const flat = L.poses[s];
    return { poses: S.links.map((_, k) => matOfFlat(flat, k)), qError: L.q_error[s], measure: L.measure[s], shares: L.link_share[s], start: false };
  }
  return { poses: S.links.map((l) => matOf(l.pose)), qError: S.joints.map((j) => j.q_error), measure: S.joints.map((j) => j.measure), shares: S.joints.map((j) => j.link_share), start: true };
}
// Joint i's axis (point, unit direction) at the given link poses.
function axisAt(cfg, i) {
  const j = S.joints[i - 1];
  if (cfg.start) return { p: V(j.axis_point), d: V(j.axis_direction).normalize() };
  const m = cfg.poses[i - 1].clone().multiply(matOf(j.before));
  const p = new THREE.Vector3().setFromMatrixPosition(m);
  const d = V(j.axis_local).transformDirection(m);
  return { p, d };
}
// The rigid motion of links i..n when joint i moves by `amount` (rad or m).
function failureMotion(ax, kind, amount) {
  const m = new THREE.Matrix4();
  if (kind === 'prismatic') return m.makeTranslation(ax.d.x * amount, ax.d.y * amount, ax.d.z * amount);
  const r = new THREE.Matrix4().makeRotationAxis(ax.d, amount);
  const a = new THREE.Matrix4().makeTranslation(ax.p.x, ax.p.y, ax.p.z);
  const b = new THREE.Matrix4().makeTranslation(-ax.p.x, -ax.p.y, -ax.p.z);
  return m.multiplyMatrices(a, r).multiply(b);
}

// Share colours: viridis-like ramp.
const ramp = [[0.267, 0.005, 0.329], [0.229, 0.322, 0.546], [0.128, 0.567, 0.551], [0.369, 0.789, 0.383], [0.993, 0.906, 0.144]];
function rampColor(f) {
  const x = Math.min(Math.max(f, 0), 1) * (ramp.length - 1);
  const k = Math.min(Math.floor(x), ramp.length - 2);
  const u = x - k;
  const c = ramp[k].map((v, a) => v + u * (ramp[k + 1][a] - v));
  return new THREE.Color(c[0], c[1], c[2]);
}
function fmt(x) {
  if (x === 0) return '0';
  const a = Math.abs(x);
  return a >= 1e-3 && a < 1e4 ? x.toPrecision(4) : x.toExponential(3);
}

function update() {
  const i = Math.min(Math.max(state.joint, 1), n);
  const joint = S.joints[i - 1];
  const cfg = currentPoses();
  const clear = joint.clearance;
  // with a scene, the motion the clearance reports (a calibration bound: its worse sign)
  const qe = clear && cfg.start ? clear.q_error : cfg.qError[i - 1];
  const hit = clear && cfg.start && clear.contact && clear.first_contact_fraction !== null && state.t >= clear.first_contact_fraction - 1e-12 ? clear.link_index : -1;
  const ax = axisAt(cfg, i);
  const motion = failureMotion(ax, joint.kind, state.t * qe);
  const shares = cfg.shares[i - 1]; // links i..n, fractions of the measure at this configuration
  const measureHere = cfg.measure[i - 1];
  let maxShare = 0;
  for (const f of shares) maxShare = Math.max(maxShare, f);
  const solidPoses = [], ghostPoses = [], colours = [];
  for (let k = 0; k < S.links.length; k++) {
    const base = cfg.poses[k];
    const moved = k >= i ? motion.clone().multiply(base) : base;
    solidPoses.push(base);
    ghostPoses.push(moved);
    for (const [arm, m] of [[solid, base], [ghost, moved]]) {
      const gk = arm.groups[k];
      gk.matrix.copy(m);
      gk.matrixWorldNeedsUpdate = true;
      for (const mode of MODES) gk.userData.parts[mode].visible = state.mode === mode;
    }
    ghost.groups[k].visible = state.ghost && k >= i;
    ghost.materials[k].color.set(k === hit ? 0xe53935 : 0x3d7be0);
    ghost.materials[k].opacity = k === hit ? 0.55 : 0.3;
    // grey: links the joint does not move, and with a link K the links not measured
    const measured = k >= i && (S.link === null || S.link === undefined || S.link === k);
    const f = measured ? shares[k - i] : -1;
    colours.push(f < 0 ? new THREE.Color(0xb8bcc4) : rampColor(maxShare > 0 ? f / maxShare : 0));
    solid.materials[k].color.copy(colours[k]);
  }
  for (const mode of MODES) {
    for (const layer of Object.values(solid.layers[mode])) layer.update(solidPoses, (k) => colours[k], () => true, state.mode === mode);
    for (const layer of Object.values(ghost.layers[mode])) layer.update(ghostPoses, () => null, (k) => k >= i, state.ghost && state.mode === mode);
  }
  // the axis line through the link range
  axisLine.geometry.setFromPoints([ax.p.clone().addScaledVector(ax.d, -radius * 0.4), ax.p.clone().addScaledVector(ax.d, radius * 0.4)]);
  // swept paths: arcs for path-length phi (what it integrates), chords for the Euclidean one
  const pts = [];
  if (state.paths) {
    const steps = S.phi === 'path-length' && joint.kind === 'revolute' ? 24 : 1;
    for (let k = i; k < S.links.length; k++) {
      for (const p of S.links[k].points) {
        const x0 = V(p).applyMatrix4(cfg.poses[k]);
        let prev = x0;
        for (let s = 1; s <= steps; s++) {
          const x = x0.clone().applyMatrix4(failureMotion(ax, joint.kind, (s / steps) * state.t * qe));
          pts.push(prev, x);
          prev = x;
        }
      }
    }
  }
  pathLines.geometry.setFromPoints(pts);
  // panel
  $('t-value').textContent = state.t.toFixed(2);
  $('t').value = state.t;
  for (const row of document.querySelectorAll('#joints tbody tr')) row.classList.toggle('selected', Number(row.dataset.joint) === i);
  $('failure-text').textContent = `joint ${i} (${joint.name}) moves by t·q̃ = ${fmt(state.t * qe)} ${joint.kind === 'revolute' ? 'rad' : 'm'}; ` +
    `${S.measure_name.replace('_i', '_' + i)} = ${fmt(measureHere)} ${S.units}` + (cfg.start ? '' : ' here on the loop (the table: at the start)');
  const ct = $('clearance-text');
  ct.textContent = '';
  ct.classList.remove('contact');
  $('t-marks').innerHTML = '';
  if (clear && cfg.start) {
    if (clear.contact) {
      ct.textContent = `first contact with ${clear.obstacle} by ${clear.link} at t = ${clear.first_contact_fraction.toFixed(4)}`;
      ct.classList.add('contact');
      const tick = document.createElement('span');
      tick.className = 'tick';
      tick.style.left = `calc(8px + ${clear.first_contact_fraction} * (100% - 16px))`;
      tick.title = `first contact, t = ${clear.first_contact_fraction.toFixed(4)}`;
      $('t-marks').appendChild(tick);
    } else if (clear.min_clearance !== null) {
      ct.textContent = `smallest clearance ${mm(clear.min_clearance)} mm at t = ${clear.at_fraction.toFixed(2)} (${clear.link} to ${clear.obstacle})`;
    } else {
      ct.textContent = 'no clearance: nothing outboard has geometry';
    }
  } else if (clear) {
    ct.textContent = 'clearance: at the start only (the table)';
  }
  $('legend').innerHTML = `<b>share of ${S.measure_name.replace('_i', '_' + i)}</b> per link, ${S.units}` +
    `<div class="bar" style="background:linear-gradient(90deg,${[0, 0.25, 0.5, 0.75, 1].map((f) => '#' + rampColor(f).getHexString()).join(',')})"></div>` +
    `<div class="ends"><span>0</span><span>${fmt(maxShare * measureHere)}</span></div>` +
    `<span style="color:#7a818c">grey: links joint ${i} does not move${S.link == null ? '' : `, links other than ${S.link}`}</span>`;
  for (const p of plots) p.draw();
  render();
}

// ---------- the panel ----------
$('title').textContent = S.robot;
$('subtitle').textContent = `${S.measure_name} — failure ${S.failure}, φ ${S.phi}, weighting ${S.weighting}; q = [${(n <= 12 ? S.q.map(fmt) : [...S.q.slice(0, 6).map(fmt), '…', ...S.q.slice(-2).map(fmt)]).join(', ')}]`;
for (const mode of ['visual', 'collision', 'objects']) {
  const b = document.createElement('button');
  b.textContent = mode === 'objects' ? 'link objects' : mode;
  b.dataset.mode = mode;
  b.onclick = () => { setMode(mode); writeHash(); update(); };
  $('modes').appendChild(b);
}
function setMode(mode) {
  state.mode = mode;
  for (const x of $('modes').children) x.classList.toggle('on', x.dataset.mode === mode);
}
setMode('visual');
for (const [key, label] of [['ghost', 'after (ghost)'], ['paths', S.phi === 'path-length' ? 'swept paths' : 'point moves']]) {
  const l = document.createElement('label');
  const c = document.createElement('input');
  c.type = 'checkbox'; c.checked = state[key];
  c.onchange = () => { state[key] = c.checked; update(); };
  l.append(c, ' ' + label);
  $('toggles').appendChild(l);
}
$('joints').querySelector('thead').innerHTML = `<tr><th>joint</th><th>name</th><th>q̃_i</th><th>${S.measure_name}</th>${hasClearance ? '<th title="smallest clearance of the failure motion, mm">clear.</th>' : ''}</tr>`;
function clearanceCell(c) {
  if (!c) return '<td>—</td>';
  if (c.contact) return `<td class="contact" title="first contact with ${c.obstacle} by ${c.link} at t = ${c.first_contact_fraction}">contact</td>`;
  return `<td title="${c.link ?? ''} to ${c.obstacle ?? ''}">${mm(c.min_clearance)}</td>`;
}
const tbody = $('joints').querySelector('tbody');
const shownRows = n <= 300 ? S.joints : S.joints.filter((j) => j.joint <= 100 || j.joint === S.worst_joint);
for (const j of shownRows) {
  const tr = document.createElement('tr');
  tr.dataset.joint = j.joint;
  if (j.joint === S.worst_joint) tr.classList.add('worst');
  tr.innerHTML = `<td>${j.joint}</td><td title="${j.name}">${j.name}</td><td>${fmt(j.q_error)}</td><td>${fmt(j.measure)}</td>${hasClearance ? clearanceCell(j.clearance) : ''}`;
  tr.onclick = () => { state.joint = j.joint; writeHash(); update(); };
  tbody.appendChild(tr);
}
$('t').oninput = (e) => { state.t = Number(e.target.value); writeHash(); update(); };

// ---------- self-motion: a slider and a cost plot per loop ----------
const plots = [];
function sampleAt(L, arc) {
  let best = 0;
  for (let s = 0; s < L.arc.length; s++) if (Math.abs(L.arc[s] - arc) < Math.abs(L.arc[best] - arc)) best = s;
  return best;
}
function setLoop(index, sample) {
  state.loopIndex = index;
  state.loopSample[index] = sample;
}
if (S.self_motion) {
  const SM = S.self_motion;
  const h = document.createElement('h2');
  h.textContent = `Self-motion (${SM.task} task): ${SM.cost_name} along each loop`;
  $('loops').appendChild(h);
  SM.loops.forEach((L, index) => {
    state.loopSample[index] = 0;
    const div = document.createElement('div');
    div.className = 'loop';
    const row = document.createElement('div');
    row.className = 'row';
    const label = document.createElement('span');
    const slider = document.createElement('input');
    slider.type = 'range'; slider.min = 0; slider.max = Math.max(L.arc.length - 1, 0); slider.step = 1; slider.value = 0;
    slider.oninput = () => { setLoop(index, Number(slider.value)); writeHash(); update(); };
    row.append(`loop ${index}`, slider, label);
    const c = document.createElement('canvas');
    div.append(row, c);
    $('loops').appendChild(div);
    const marks = SM.marks.filter((m) => m.loop === index);
    const plot = {
      draw() {
        const w = (c.width = c.clientWidth * 2 || 680), hh = (c.height = 280);
        const x2 = c.getContext('2d');
        x2.clearRect(0, 0, w, hh);
        if (!L.arc.length) return;
        const lo = Math.min(...L.cost), hi = Math.max(...L.cost), span = hi - lo || 1;
        const len = L.length || L.arc[L.arc.length - 1] || 1;
        const wrap = (a) => ((a % len) + len) % len;
        const X = (a) => 50 + (a / len) * (w - 60), Y = (v) => hh - 30 - ((v - lo) / span) * (hh - 50);
        x2.font = '20px system-ui, sans-serif'; x2.fillStyle = '#5a6270';
        x2.fillText(fmt(hi), 2, 22); x2.fillText(fmt(lo), 2, hh - 30);
        x2.fillText('arc length / loop length →', w / 2 - 110, hh - 4);
        // the arcs inside the joint limits
        x2.fillStyle = 'rgba(46,125,50,0.10)';
        // (an arc may run on past the loop's end: it continues from the start)
        const band = (a, b) => { const u = Math.max(a, 0), v = Math.min(b, len); if (v > u) x2.fillRect(X(u), 10, X(v) - X(u), hh - 40); };
        for (const [a, b] of L.arcs) { band(a, b); band(a - len, b - len); band(a + len, b + len); }
        x2.strokeStyle = '#2f6fdb'; x2.lineWidth = 3; x2.beginPath();
        L.arc.forEach((a, s) => (s ? x2.lineTo(X(a), Y(L.cost[s])) : x2.moveTo(X(a), Y(L.cost[s]))));
        x2.stroke();
        const colour = { worst: '#c62828', best: '#2e7d32', 'local-max': '#ef6c00', 'local-min': '#1565c0' };
        for (const m of marks) {
          x2.fillStyle = colour[m.kind];
          x2.beginPath();
          x2.arc(X(wrap(m.arc)), Y(m.cost), m.kind === 'worst' || m.kind === 'best' ? 9 : 6, 0, 2 * Math.PI);
          x2.fill();
          if (m.kind === 'worst' || m.kind === 'best') {
            const x = X(wrap(m.arc));
            x2.fillText(m.kind, x > w - 70 ? x - 60 : x + 10, Y(m.cost) + (Y(m.cost) < 30 ? 22 : -8));
          }
        }
        const s = state.loopSample[index];
        x2.strokeStyle = state.loopIndex === index ? '#1d2430' : '#b8bec8'; x2.lineWidth = 2;
        x2.beginPath(); x2.moveTo(X(L.arc[s]), 10); x2.lineTo(X(L.arc[s]), hh - 30); x2.stroke();
        slider.value = s;
        label.textContent = `${SM.cost_name} = ${fmt(L.cost[s])}`;
      },
    };
    c.onclick = (e) => {
      const r = c.getBoundingClientRect();
      const w = c.width;
      const len = L.length || 1;
      const x = ((e.clientX - r.left) / r.width) * w;
      let arc = ((x - 50) / (w - 60)) * len;
      // snap to a mark when the click is near one
      const wrap = (a) => ((a % len) + len) % len;
      for (const m of marks) if (Math.abs(X(wrap(m.arc)) - x) < 12) arc = wrap(m.arc);
      function X(a) { return 50 + (a / len) * (w - 60); }
      setLoop(index, sampleAt(L, arc));
      writeHash();
      update();
    };
    plots.push(plot);
  });
}

// ---------- URL fragment: #joint=I&t=T&loop=S ----------
let writingHash = false;
function readHash() {
  const p = new URLSearchParams(location.hash.replace(/^#/, ''));
  if (p.has('joint')) { const j = Math.round(Number(p.get('joint'))); if (j >= 1 && j <= n) state.joint = j; }
  if (p.has('mode') && MODES.includes(p.get('mode'))) setMode(p.get('mode'));
  if (p.has('t')) { const t = Number(p.get('t')); if (Number.isFinite(t)) state.t = Math.min(Math.max(t, 0), 1); }
  if (p.has('loop') && S.self_motion && S.self_motion.loops.length) {
    const f = Number(p.get('loop'));
    const L = S.self_motion.loops[0];
    if (Number.isFinite(f)) setLoop(0, sampleAt(L, Math.min(Math.max(f, 0), 1) * L.length));
  } else if (!p.has('loop')) {
    state.loopIndex = null;
  }
}
function writeHash() {
  const parts = [`joint=${state.joint}`, `t=${state.t}`];
  if (state.mode !== 'visual') parts.push(`mode=${state.mode}`);
  if (state.loopIndex === 0 && S.self_motion) {
    const L = S.self_motion.loops[0];
    parts.push(`loop=${(L.arc[state.loopSample[0]] / (L.length || 1)).toFixed(4)}`);
  }
  writingHash = true;
  history.replaceState(null, '', '#' + parts.join('&'));
  writingHash = false;
}
window.addEventListener('hashchange', () => { if (!writingHash) { readHash(); update(); } });

// ---------- camera, resize, render ----------
const controls = new OrbitControls(camera, canvas);
controls.target.copy(centre);
{
  // look from the front-right and above: along the base's x-y diagonal, raised along up
  const side = new THREE.Vector3(1.6, -2.2, 1.2);
  side.addScaledVector(up, -side.dot(up)).normalize().multiplyScalar(2.7);
  camera.position.copy(centre).add(side.addScaledVector(up, 1.2).multiplyScalar(radius * 1.05));
}
camera.near = radius / 200; camera.far = radius * 200;
sun.position.copy(centre).add(new THREE.Vector3(2, -3, 5).multiplyScalar(radius));
fill.position.copy(centre).add(new THREE.Vector3(-3, 2, 1).multiplyScalar(radius));
controls.update();
controls.addEventListener('change', render);
function resize() {
  const r = canvas.parentElement.getBoundingClientRect();
  renderer.setSize(Math.max(r.width, 1), Math.max(r.height, 1), false);
  camera.aspect = Math.max(r.width, 1) / Math.max(r.height, 1);
  camera.updateProjectionMatrix();
}
window.addEventListener('resize', () => { resize(); update(); });
function render() {
  renderer.render(scene, camera);
}

resize();
readHash();
const T2 = performance.now();
update();
timing.first_frame = performance.now() - T2;
document.body.dataset.timing = JSON.stringify(timing);
document.body.dataset.loadMs = Math.round(performance.now());
if (!window.faultlineErrors.length) document.body.dataset.status = "ready";
