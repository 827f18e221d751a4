// The 3D view (three.js, Z up as in the API's world frames): the arm as segments through the API's shoulder,
// elbow, wrist and hand points, every joint frame (its z axis, the joint axis, coloured by the joint's margin),
// the world and chain-base frames, the floor grid, and the hand target with a drag gizmo.

import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { TransformControls } from 'three/examples/jsm/controls/TransformControls.js';
import { setMatrix4 } from './kinematics.js';

const UP = new THREE.Vector3(0, 0, 1);

const WHITE = 0xf4f5f7; // the background
const AXIS_COLOURS = [0xe03131, 0x2f9e44, 0x1c7ed6];
// A unit shaft from the origin along +y, and the rotations that turn +y onto x, y and z
const TURN = [new THREE.Matrix4().makeRotationZ(-Math.PI / 2), new THREE.Matrix4(), new THREE.Matrix4().makeRotationX(Math.PI / 2)];
const _m = new THREE.Matrix4();
const _s = new THREE.Matrix4();
const _t = new THREE.Matrix4(); // placeAxes' own (its pose may be _m)
const _c = new THREE.Color();
const _a = new THREE.Vector3();
const _b = new THREE.Vector3();
const _d = new THREE.Vector3();
const _q = new THREE.Quaternion();
const BACKGROUND = new THREE.Color(WHITE);
const _y = new THREE.Vector3(0, 1, 0);
const _one = new THREE.Vector3(1, 1, 1);

/** Margin (1 centred, 0 on a limit, < 0 outside; null unlimited) -> colour: green, amber, red; grey unlimited. */
export function marginColour(margin, out = new THREE.Color()) {
  if (margin === null || margin === undefined) return out.set(0x8a8f98);
  if (margin < 0) return out.set(0xd62728);
  const t = Math.min(1, margin / 0.5);
  return out.setHSL((t * 120) / 360, 0.75, 0.45);
}

/** WebGL's renderer (a CPU rasteriser such as SwiftShader or llvmpipe in headless browsers and without a GPU). */
function rendererName() {
  const gl = document.createElement('canvas').getContext('webgl2');
  const info = gl && gl.getExtension('WEBGL_debug_renderer_info');
  const name = info ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) : '';
  gl?.getExtension('WEBGL_lose_context')?.loseContext();
  return name;
}

/** Many frames' RGB axes in one draw call: instance 3k + i is axis i of frame k (set with `placeAxes`); `fade[k]`
 * mixes frame k's colours with the background (a pale frame without the cost of transparency). */
function axesBatch(frames, fade = []) {
  const shaft = new THREE.CylinderGeometry(1, 1, 1, 6, 1).translate(0, 0.5, 0);
  const mesh = new THREE.InstancedMesh(shaft, new THREE.MeshBasicMaterial(), 3 * frames);
  for (let k = 0; k < frames; k++) {
    AXIS_COLOURS.forEach((colour, i) => mesh.setColorAt(3 * k + i, _c.set(colour).lerp(BACKGROUND, fade[k] || 0)));
  }
  return hidden(mesh);
}

/** An instanced mesh with every instance collapsed (nothing drawn until they are placed) and no culling: the
 * instances move, and the arm is always in view. */
function hidden(mesh) {
  _m.makeScale(0, 0, 0);
  for (let i = 0; i < mesh.count; i++) mesh.setMatrixAt(i, _m);
  mesh.frustumCulled = false;
  return mesh;
}

/** Frame `k` of an axes batch at `pose` (a Matrix4): shafts of `length` [m] and `radius` [m]. */
function placeAxes(mesh, k, pose, length, radius) {
  _s.makeScale(radius, length, radius);
  for (let i = 0; i < 3; i++) mesh.setMatrixAt(3 * k + i, _t.multiplyMatrices(pose, TURN[i]).multiply(_s));
  mesh.instanceMatrix.needsUpdate = true;
}

/** Instance `i` of a batch of unit cylinders (radius in the geometry, length 1 along y) from point a to b. */
function placeBetween(mesh, i, a, b) {
  _a.fromArray(a);
  _b.fromArray(b);
  const length = _a.distanceTo(_b);
  _q.setFromUnitVectors(_y, _d.subVectors(_b, _a).normalize());
  _s.makeScale(1, length, 1);
  if (length < 1e-6) _s.makeScale(0, 0, 0);
  mesh.setMatrixAt(i, _m.compose(_a.add(_b).multiplyScalar(0.5), _q, _one).multiply(_s));
}

export class ArmView {
  constructor(canvas) {
    this.canvas = canvas;
    this.rendererName = rendererName();
    this.software = /swiftshader|llvmpipe|softpipe|software/i.test(this.rendererName);
    // multisampling triples a software rasteriser's frame time (SwiftShader: ~55 -> ~85 ms a frame)
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: !this.software, stencil: false, powerPreference: 'high-performance' });
    // a CPU rasteriser's time grows with the pixels: one device pixel per CSS pixel there (a GPU gets up to 2)
    this.renderer.setPixelRatio(this.software ? 1 : Math.min(2, window.devicePixelRatio || 1));
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(WHITE);
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.01, 100);
    this.camera.up.copy(UP);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8899aa, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(2, -1, 4);
    this.scene.add(sun);
    this.orbit = new OrbitControls(this.camera, canvas);
    this.orbit.addEventListener('change', () => this.requestRender());
    this.transform = new TransformControls(this.camera, canvas);
    this.transform.setSpace('world');
    this.transform.addEventListener('dragging-changed', (e) => (this.orbit.enabled = !e.value));
    this.transform.addEventListener('change', () => this.requestRender());
    this.scene.add(this.transform.getHelper());
    this.dirty = true;
    this.renders = 0;
    this.renderMs = 0;
    this.frameTimes = null; // set to [] to record requestAnimationFrame timestamps (fps measurement)
    this.renderTimes = null; // set to [] to record when each render ran (the frames that drew something new)
    this.waiting = []; // trace entries of configurations not drawn yet: renderNow stamps their shownAt
    this.arm = null;
    new ResizeObserver(() => this.resize()).observe(canvas);
    this.resize();
    const loop = (time) => {
      if (this.frameTimes) this.frameTimes.push(time);
      if (this.dirty) this.renderNow();
      requestAnimationFrame(loop);
    };
    requestAnimationFrame(loop);
  }

  resize() {
    const { clientWidth: w, clientHeight: h } = this.canvas;
    if (!w || !h) return;
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.requestRender();
  }

  requestRender() {
    this.dirty = true;
  }

  renderNow() {
    const start = performance.now();
    this.renderer.render(this.scene, this.camera);
    this.renderMs += performance.now() - start;
    this.renders += 1;
    this.renderTimes?.push(start);
    this.dirty = false;
    const now = performance.now();
    for (const entry of this.waiting) entry.shownAt = now;
    this.waiting.length = 0;
  }

  /** Build the static parts and the arm's meshes for a model of `dof` joints; `size` [m] is its reach. Few draw
   * calls (instanced meshes: every frame's axes in one, every joint's axis cylinder in one): a software rasteriser
   * pays for each call. */
  build(dof, size, base, floorZ) {
    if (this.arm) this.scene.remove(this.arm.root);
    const root = new THREE.Group();
    const radius = Math.max(0.004, size * 0.018);
    const grid = new THREE.GridHelper(Math.max(1, Math.ceil(size * 3)), Math.max(10, Math.ceil(size * 3) * 10), 0x9aa3ad, 0xd0d5db);
    grid.rotation.x = Math.PI / 2; // the XY plane of the world frame (Z up)
    grid.position.z = floorZ;
    const fixed = axesBatch(2, [0, 0.4]); // the world frame, and the chain base frame paler
    placeAxes(fixed, 0, _m.identity(), size * 0.25, radius * 0.35);
    placeAxes(fixed, 1, setMatrix4(new THREE.Matrix4(), base), size * 0.18, radius * 0.3);
    const segments = hidden(new THREE.InstancedMesh(new THREE.CylinderGeometry(radius, radius, 1, 12), new THREE.MeshLambertMaterial({ color: 0x4c6ef5 }), 4));
    const balls = hidden(new THREE.InstancedMesh(new THREE.SphereGeometry(radius * 1.6, 16, 10), new THREE.MeshLambertMaterial({ color: 0x343a40 }), 3));
    const jointAxis = new THREE.CylinderGeometry(radius * 0.7, radius * 0.7, size * 0.12, 12).rotateX(Math.PI / 2); // y onto the joint's z
    const joints = hidden(new THREE.InstancedMesh(jointAxis, new THREE.MeshLambertMaterial(), dof));
    for (let j = 0; j < dof; j++) joints.setColorAt(j, marginColour(null, _c));
    const frames = axesBatch(dof + 1); // every joint frame, then the hand frame
    const chain = new THREE.Line(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: 0x495057 }));
    chain.geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array((dof + 2) * 3), 3));
    chain.frustumCulled = false;
    // the hand target: a pale frame in one draw call, in a group the gizmo moves
    const targetAxes = axesBatch(1);
    targetAxes.material.transparent = true;
    placeAxes(targetAxes, 0, _m.identity(), size * 0.16, radius * 0.45);
    const target = new THREE.Group().add(targetAxes);
    target.userData.isTarget = true;
    root.add(grid, fixed, segments, balls, joints, frames, chain, target);
    this.scene.add(root);
    this.transform.attach(target);
    const swivel = this.buildSwivel(size);
    root.add(swivel.group);
    this.arm = { root, dof, segments, balls, joints, frames, chain, target, size, radius, base, swivel };
    this.requestRender();
  }

  buildSwivel(size) {
    const circle = new THREE.LineLoop(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ vertexColors: true }));
    const axis = new THREE.Line(new THREE.BufferGeometry(), new THREE.LineDashedMaterial({ color: 0x5c636a, dashSize: size * 0.03, gapSize: size * 0.02 }));
    const spoke = new THREE.Line(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: 0x5c636a }));
    const group = new THREE.Group();
    group.add(circle, axis, spoke);
    group.visible = false;
    return { group, circle, axis, spoke, key: null };
  }

  /** Show one configuration as answered by POST /v1/fk/frames; a trace `entry` gets the time it was drawn. Writes
   * into the existing instance buffers (no allocation per configuration). */
  show(configuration, entry = null) {
    if (entry) this.waiting.push(entry);
    const { points, frames, pose, margins } = configuration;
    const arm = this.arm;
    const base = arm.base;
    const path = [[base[0][3], base[1][3], base[2][3]], points.shoulder, points.elbow, points.wrist, points.hand];
    for (let i = 0; i < 4; i++) placeBetween(arm.segments, i, path[i], path[i + 1]);
    arm.segments.instanceMatrix.needsUpdate = true;
    [points.shoulder, points.elbow, points.wrist].forEach((p, i) => arm.balls.setMatrixAt(i, _m.makeTranslation(p[0], p[1], p[2])));
    arm.balls.instanceMatrix.needsUpdate = true;
    const line = arm.chain.geometry.attributes.position;
    line.setXYZ(0, ...path[0]);
    frames.forEach((frame, j) => {
      setMatrix4(_m, frame);
      arm.joints.setMatrixAt(j, _m);
      arm.joints.setColorAt(j, marginColour(margins[j], _c));
      placeAxes(arm.frames, j, _m, arm.size * 0.07, arm.radius * 0.22);
      line.setXYZ(j + 1, frame[0][3], frame[1][3], frame[2][3]);
    });
    arm.joints.instanceMatrix.needsUpdate = true;
    arm.joints.instanceColor.needsUpdate = true;
    line.setXYZ(frames.length + 1, pose[0][3], pose[1][3], pose[2][3]);
    line.needsUpdate = true;
    placeAxes(arm.frames, frames.length, setMatrix4(_m, pose), arm.size * 0.12, arm.radius * 0.3);
    this.requestRender();
  }

  /** The elbow's circle about the shoulder-wrist line with the hand fixed (the phi grid's elbow points: green
   * where every joint of the branch is inside its limits, grey outside), that line dashed, and a spoke from its
   * centre to the elbow at phi = 0. `grid` null hides them (the target moved). */
  showSwivel(grid) {
    const swivel = this.arm.swivel;
    swivel.group.visible = Boolean(grid);
    if (!grid || swivel.key === grid.key) return this.requestRender();
    swivel.key = grid.key;
    const { elbow, shoulder, wrist } = grid.points;
    const colours = grid.within_limits.flatMap((inside) => (inside ? [0.18, 0.62, 0.27] : [0.62, 0.64, 0.67]));
    swivel.circle.geometry.setAttribute('position', new THREE.Float32BufferAttribute(elbow.flat(), 3));
    swivel.circle.geometry.setAttribute('color', new THREE.Float32BufferAttribute(colours, 3));
    swivel.axis.geometry.setFromPoints([new THREE.Vector3(...shoulder[0]), new THREE.Vector3(...wrist[0])]);
    swivel.axis.computeLineDistances();
    const zero = Math.round(elbow.length / 2); // phi_k = -pi + k 2pi/N: k = N/2 is phi = 0
    const centre = elbow.reduce((c, p) => c.add(new THREE.Vector3(...p)), new THREE.Vector3()).divideScalar(elbow.length);
    swivel.spoke.geometry.setFromPoints([centre, new THREE.Vector3(...elbow[zero])]);
    this.requestRender();
  }

  /** While the phi slider moves (`on`): the target's handles hidden (they cannot be used then, and a software
   * rasteriser pays for each of their draw calls in every frame) and, on a software rasteriser, the view drawn at
   * half resolution (a quarter of the pixels); both back at release. */
  sliderDrag(on) {
    const helper = this.transform.getHelper();
    if (helper.visible === !on) return;
    helper.visible = !on;
    if (this.software) {
      this.renderer.setPixelRatio(on ? 0.5 : 1);
      this.resize();
    }
    this.requestRender();
  }

  /** Place the target gizmo at a row-major 4x4 pose; `ok` false paints it red (no solution). */
  setTarget(pose, ok = true) {
    const m = setMatrix4(new THREE.Matrix4(), pose);
    m.decompose(this.arm.target.position, this.arm.target.quaternion, new THREE.Vector3());
    const axes = this.arm.target.children[0];
    axes.material.opacity = ok ? 0.45 : 0.9;
    AXIS_COLOURS.forEach((colour, i) => axes.setColorAt(i, _c.set(ok ? colour : 0xd62728)));
    axes.instanceColor.needsUpdate = true;
    this.requestRender();
  }

  targetMatrix() {
    this.arm.target.updateMatrix();
    return this.arm.target.matrix;
  }

  /** Aim the camera at the arm from the front-left, far enough to see its whole reach. */
  frameCamera(center, size) {
    const c = new THREE.Vector3(...center);
    this.orbit.target.copy(c);
    this.camera.position.copy(c).add(new THREE.Vector3(1.25, 0.95, 0.6).multiplyScalar(size));
    this.camera.near = size / 100;
    this.camera.far = size * 100;
    this.camera.updateProjectionMatrix();
    this.orbit.update();
    this.requestRender();
  }

  /** Pixel coordinates (relative to the page) of a world point. */
  screenPoint(point) {
    const v = new THREE.Vector3(...point).project(this.camera);
    const rect = this.canvas.getBoundingClientRect();
    return { x: rect.left + ((v.x + 1) / 2) * rect.width, y: rect.top + ((1 - v.y) / 2) * rect.height };
  }

  /** Where on screen the gizmo's handle for `axis` ('X'|'Y'|'Z') is, `t` along it (0.15..0.55 picks it). */
  handlePoint(axis, t = 0.4) {
    const position = this.arm.target.position;
    const factor = position.distanceTo(this.camera.position) * Math.min((1.9 * Math.tan((Math.PI * this.camera.fov) / 360)) / this.camera.zoom, 7);
    const scale = (factor * this.transform.size) / 4;
    const direction = { X: [1, 0, 0], Y: [0, 1, 0], Z: [0, 0, 1] }[axis];
    return this.screenPoint(direction.map((d, i) => position.getComponent(i) + d * t * scale));
  }
}

