// The 3D view (three.js, Z up as in the API's world frames): the arm as segments through the API's shoulder,
// elbow, wrist and hand points, every joint frame (its z axis, the joint axis, coloured by the joint's margin),
// the world and chain-base frames, the floor grid, and the hand target with a drag gizmo.

import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { TransformControls } from 'three/examples/jsm/controls/TransformControls.js';
import { setMatrix4 } from './kinematics.js';

const UP = new THREE.Vector3(0, 0, 1);

/** Margin (1 centred, 0 on a limit, < 0 outside; null unlimited) -> colour: green, amber, red; grey unlimited. */
export function marginColour(margin) {
  if (margin === null || margin === undefined) return new THREE.Color(0x8a8f98);
  if (margin < 0) return new THREE.Color(0xd62728);
  const t = Math.min(1, margin / 0.5);
  return new THREE.Color().setHSL((t * 120) / 360, 0.75, 0.45);
}

/** Whether WebGL runs on a CPU rasteriser (SwiftShader, llvmpipe): headless browsers, machines without a GPU. */
function softwareRenderer() {
  const gl = document.createElement('canvas').getContext('webgl2');
  const info = gl && gl.getExtension('WEBGL_debug_renderer_info');
  const name = info ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) : '';
  gl?.getExtension('WEBGL_lose_context')?.loseContext();
  return /swiftshader|llvmpipe|softpipe|software/i.test(name);
}

function axes(length, radius, opacity = 1) {
  const group = new THREE.Group();
  const colours = [0xe03131, 0x2f9e44, 0x1c7ed6];
  const directions = [new THREE.Vector3(1, 0, 0), new THREE.Vector3(0, 1, 0), new THREE.Vector3(0, 0, 1)];
  directions.forEach((direction, i) => {
    const material = new THREE.MeshBasicMaterial({ color: colours[i], transparent: opacity < 1, opacity });
    const shaft = new THREE.Mesh(new THREE.CylinderGeometry(radius, radius, length, 8), material);
    shaft.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), direction);
    shaft.position.copy(direction).multiplyScalar(length / 2);
    group.add(shaft);
  });
  return group;
}

function cylinderBetween(mesh, a, b) {
  const start = new THREE.Vector3(...a);
  const end = new THREE.Vector3(...b);
  const length = start.distanceTo(end);
  mesh.visible = length > 1e-6;
  if (!mesh.visible) return;
  mesh.position.copy(start).add(end).multiplyScalar(0.5);
  mesh.scale.set(1, length, 1);
  mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), end.sub(start).normalize());
}

export class ArmView {
  constructor(canvas) {
    this.canvas = canvas;
    this.software = softwareRenderer();
    // multisampling triples a software rasteriser's frame time (SwiftShader: ~55 -> ~85 ms a frame)
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: !this.software });
    this.renderer.setPixelRatio(Math.min(2, window.devicePixelRatio || 1));
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xf4f5f7);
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
    this.dirty = false;
    const now = performance.now();
    for (const entry of this.waiting) entry.shownAt = now;
    this.waiting.length = 0;
  }

  /** Build the static parts and the arm's meshes for a model of `dof` joints; `size` [m] is its reach. */
  build(dof, size, base, floorZ) {
    if (this.arm) this.scene.remove(this.arm.root);
    const root = new THREE.Group();
    const radius = Math.max(0.004, size * 0.018);
    const grid = new THREE.GridHelper(Math.max(1, Math.ceil(size * 3)), Math.max(10, Math.ceil(size * 3) * 10), 0x9aa3ad, 0xd0d5db);
    grid.rotation.x = Math.PI / 2; // the XY plane of the world frame (Z up)
    grid.position.z = floorZ;
    root.add(grid);
    const world = axes(size * 0.25, radius * 0.35);
    root.add(world);
    const chainBase = axes(size * 0.18, radius * 0.3, 0.6);
    setMatrix4(chainBase.matrix, base);
    chainBase.matrixAutoUpdate = false;
    root.add(chainBase);
    const segmentMaterial = new THREE.MeshLambertMaterial({ color: 0x4c6ef5 });
    const unit = new THREE.CylinderGeometry(radius, radius, 1, 16);
    const segments = [0, 1, 2, 3].map(() => new THREE.Mesh(unit, segmentMaterial));
    const jointMaterial = new THREE.MeshLambertMaterial({ color: 0x343a40 });
    const balls = [0, 1, 2].map(() => new THREE.Mesh(new THREE.SphereGeometry(radius * 1.6, 20, 12), jointMaterial));
    const chain = new THREE.Line(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: 0x495057 }));
    chain.geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array((dof + 2) * 3), 3));
    const frames = [];
    for (let j = 0; j < dof; j++) {
      const frame = new THREE.Group();
      frame.matrixAutoUpdate = false;
      frame.add(axes(size * 0.07, radius * 0.22));
      const axis = new THREE.Mesh(
        new THREE.CylinderGeometry(radius * 0.7, radius * 0.7, size * 0.12, 16),
        new THREE.MeshLambertMaterial({ color: 0x8a8f98 }),
      );
      axis.rotation.x = Math.PI / 2; // the cylinder's y onto the joint's z axis
      frame.add(axis);
      frame.userData.axis = axis;
      frames.push(frame);
    }
    const hand = axes(size * 0.12, radius * 0.3);
    hand.matrixAutoUpdate = false;
    const target = axes(size * 0.16, radius * 0.45, 0.45);
    target.userData.isTarget = true;
    [...segments, ...balls, ...frames, chain, hand, target].forEach((o) => root.add(o));
    this.scene.add(root);
    this.transform.attach(target);
    const circle = new THREE.LineLoop(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ vertexColors: true }));
    const axis = new THREE.Line(new THREE.BufferGeometry(), new THREE.LineDashedMaterial({ color: 0x5c636a, dashSize: size * 0.03, gapSize: size * 0.02 }));
    const spoke = new THREE.Line(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: 0x5c636a }));
    const swivel = new THREE.Group();
    swivel.add(circle, axis, spoke);
    swivel.visible = false;
    root.add(swivel);
    this.arm = { root, segments, balls, chain, frames, hand, target, size, base, swivel: { group: swivel, circle, axis, spoke, key: null } };
    this.requestRender();
  }

  /** Show one configuration as answered by POST /v1/fk/frames; a trace `entry` gets the time it was drawn. */
  show(configuration, entry = null) {
    if (entry) this.waiting.push(entry);
    const { points, frames, pose, margins } = configuration;
    const arm = this.arm;
    const baseOrigin = [arm.base[0][3], arm.base[1][3], arm.base[2][3]];
    const path = [baseOrigin, points.shoulder, points.elbow, points.wrist, points.hand];
    arm.segments.forEach((mesh, i) => cylinderBetween(mesh, path[i], path[i + 1]));
    [points.shoulder, points.elbow, points.wrist].forEach((p, i) => arm.balls[i].position.set(...p));
    const line = arm.chain.geometry.attributes.position;
    line.setXYZ(0, ...baseOrigin);
    frames.forEach((frame, j) => {
      setMatrix4(arm.frames[j].matrix, frame);
      arm.frames[j].matrixWorldNeedsUpdate = true;
      arm.frames[j].userData.axis.material.color.copy(marginColour(margins[j]));
      line.setXYZ(j + 1, frame[0][3], frame[1][3], frame[2][3]);
    });
    line.setXYZ(frames.length + 1, pose[0][3], pose[1][3], pose[2][3]);
    line.needsUpdate = true;
    setMatrix4(arm.hand.matrix, pose);
    arm.hand.matrixWorldNeedsUpdate = true;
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

  /** Place the target gizmo at a row-major 4x4 pose; `ok` false paints it red (no solution). */
  setTarget(pose, ok = true) {
    const m = setMatrix4(new THREE.Matrix4(), pose);
    m.decompose(this.arm.target.position, this.arm.target.quaternion, new THREE.Vector3());
    this.arm.target.traverse((o) => {
      if (o.material) o.material.opacity = ok ? 0.45 : 0.9;
      if (o.material && !ok) o.material.color.set(0xd62728);
    });
    if (ok) this.arm.target.children.forEach((o, i) => o.material.color.set([0xe03131, 0x2f9e44, 0x1c7ed6][i]));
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

