// Swivel viewer: the arm from the API, the swivel angle turned by hand with the hand fixed, a draggable target
// solved live, the feasible phi of every branch, joint margins, trajectory playback, screenshots.
// Every number shown comes from the API's answers; window.swivelViewer.state exposes them (tests read it).

import { call, ApiProblem } from './api.js';
import { DEG, listFromMatrix4, poseErrors, distance } from './kinematics.js';
import { rowAt } from './phibar.js';
import { bandTitle, branchKey, branchLabel, debounced, drawPanel, targetFromInputs, throttled } from './panel.js';
import { ArmView } from './scene.js';
import { createPlayback } from './playback.js';
import { createPhiGrid } from './phigrid.js';

const $ = (id) => document.getElementById(id);

const state = {
  model: null, // what the API gets as "model": a built-in id or a JSON object
  modelName: '',
  joints: [], // [{name, lower, upper}] [rad], from POST /v1/fk/frames
  base: null,
  target: null, // transform_hand_to_world, row-major 4x4 [m]
  phi: null, // [rad]
  branch: null, // {shoulder, elbow, wrist}
  branches: [], // every branch label the API lists
  feasible: [], // [{key, branch, intervals}] from feasible_phi
  q: null, // [rad]
  withinLimits: null,
  configuration: null, // the last POST /v1/fk/frames configuration shown
  poseError: null, // {position [m], orientation [rad]}: FK(q) from the API against the target
  error: null, // the API's problem detail for the last solve, or null
  errorKind: null,
  solves: 0, // answers applied
  busy: false,
  ready: false,
  playback: null,
  trace: null, // set to [] to record every shown solve (tests, measurements)
};

const view = new ArmView($('canvas'));
const grid = createPhiGrid({ state, call });
const playback = createPlayback({ state, view, call, status, display, fail: (err) => showProblem(err) });

/** Show a configuration that is not a solve of the target (trajectory playback). */
function display(q, configuration) {
  state.q = q;
  state.configuration = configuration;
  state.poseError = null;
  view.show(configuration);
  renderPanel();
}

function status(text, isError = false) {
  // written only when it changes: a DOM write over the canvas costs a style, layout and paint pass
  const box = $('status');
  const kind = isError ? state.errorKind || 'error' : '';
  if (box.textContent === (text || '') && box.dataset.kind === kind) return;
  box.textContent = text || '';
  box.className = isError ? 'error' : '';
  box.dataset.kind = kind;
}

// --- solving: one request chain at a time; the newest wish wins (a drag sends many) ---
let pending = null;
let running = null;

function schedule(kind, options = {}) {
  pending = { kind, options };
  if (!running) running = drain();
  return running;
}

async function drain() {
  state.busy = true;
  try {
    while (pending) {
      const job = pending;
      pending = null;
      try {
        if (job.kind === 'phi') await solveAtPhi();
        else await solveForTarget(job.options);
      } catch (err) {
        showProblem(err);
      }
    }
  } finally {
    state.busy = false;
    running = null;
  }
}

function showProblem(err) {
  state.error = err.message;
  state.errorKind = err instanceof ApiProblem ? err.kind : 'error';
  if (err instanceof ApiProblem && err.status === 401) {
    state.error = `${err.message}: reload the page and enter a valid API key`;
    sessionStorage.removeItem('swivel_key');
  }
  if (view.arm && state.target) view.setTarget(state.target, false);
  status(state.error, true);
  renderPanel();
}

async function framesOf(qs) {
  return call('v1/fk/frames', { model: state.model, q: qs });
}

async function show(q, extra = {}, requestedPhi = null, inputAt = null) {
  const answer = await framesOf([q]);
  state.joints = answer.joints;
  present(q, answer.configurations[0], extra, requestedPhi, inputAt, 'solve');
}

/** Show a solution of the target: the arm, the panel, and (when tracing) when it reached the screen. */
function present(q, configuration, extra, requestedPhi, inputAt, source) {
  state.q = q;
  state.configuration = configuration;
  state.poseError = state.target ? poseErrors(configuration.pose, state.target) : null;
  Object.assign(state, extra);
  state.solves += 1;
  // inputAt and shownAt (set by the view after the frame that draws it) are performance.now() times [ms]
  const entry = state.trace && { phi: requestedPhi ?? state.phi, fkPhi: configuration.phi, q, poseError: state.poseError, source, inputAt, at: performance.now(), shownAt: null };
  if (entry) state.trace.push(entry);
  view.show(configuration, entry);
  if (source === 'grid') renderPanelSoon();
  else renderPanel();
}

// While the grid drives the slider the 3D view changes every frame; the side panel (DOM: layout, raster and
// compositing, costly without a GPU) is redrawn at most every 250 ms, with the newest numbers.
const renderPanelSoon = throttled(() => renderPanel(), 250);

/** The phi slider moved with the grid loaded: the grid's exact solution at the nearest grid phi, no request. */
let gridShownAt = -Infinity; // when a grid point was last shown [ms]: older solves of the slider are dropped

function showGridPoint(point, inputAt) {
  gridShownAt = performance.now();
  const extra = { phi: point.phi, withinLimits: point.withinLimits, error: null, errorKind: null };
  present(point.q, point.configuration, extra, point.phi, inputAt, 'grid');
  status(outsideNote(point.withinLimits, point.phi));
}

const outsideNote = (inside, phi) => (inside ? '' : `phi = ${(phi * DEG).toFixed(1)} deg is outside the feasible set of this branch: a joint is past its limit`);

/** The target moved (or the model or branch changed): phi optimised by the API, nearest the current phi. */
async function solveForTarget({ objective } = {}) {
  const target = state.target;
  const body = {
    model: state.model,
    pose: { matrix: target },
    objective: objective || (state.phi === null ? { type: 'max_margin' } : { type: 'closest_phi', phi: state.phi }),
  };
  const answer = await call('v1/ik', body);
  if (target !== state.target) return; // a newer target is queued
  state.feasible = answer.feasible_phi.map((f) => ({ key: branchKey(f.branch), branch: f.branch, intervals: f.intervals }));
  state.branches = answer.feasible_phi.map((f) => f.branch);
  const wanted = state.branch && answer.solutions.find((s) => branchKey(s.branch) === branchKey(state.branch));
  const solution = wanted || answer.solutions[0];
  const note = !wanted && state.branch ? `branch ${branchLabel(state.branch)} has no feasible phi here; showing ${branchLabel(solution.branch)}` : '';
  await show(solution.q, { phi: solution.phi, branch: solution.branch, withinLimits: solution.within_limits, error: null, errorKind: null });
  view.setTarget(target, true);
  status(note);
  prefetchGrid();
}

// The grid of a settled target (no change for a moment), so a drag starts from it and the bands and the swivel
// circle show the margins along phi.
let prefetch = null;
function prefetchGrid() {
  clearTimeout(prefetch);
  prefetch = setTimeout(() => grid.ensure().then(renderPanel), 250);
}

/** The phi slider moved: the selected branch at that phi, inside its limits or not (the margins say). */
async function solveAtPhi() {
  const asked = performance.now();
  const phi = state.phi;
  const inputAt = state.phiInputAt;
  const answer = await call('v1/ik', { model: state.model, pose: { matrix: state.target }, phi, respect_limits: false });
  if (gridShownAt > asked) return; // the grid has shown a newer slider position meanwhile
  const solution = answer.solutions.find((s) => branchKey(s.branch) === branchKey(state.branch)) || answer.solutions[0];
  await show(solution.q, { branch: solution.branch, withinLimits: solution.within_limits, error: null, errorKind: null }, phi, inputAt);
  view.setTarget(state.target, true);
  status(outsideNote(solution.within_limits, phi));
}

// --- the model ---
function startConfiguration(joints) {
  // 70% of the way through each joint's range (a bent, generic posture), 0.5 rad for an unlimited joint
  return joints.map((j) => (j.lower !== null && j.upper !== null ? j.lower + 0.7 * (j.upper - j.lower) : 0.5));
}

let loading = null; // the model load under way

function loadModel(model) {
  loading = loadModelNow(model).finally(() => (loading = null));
  return loading;
}

async function loadModelNow(model) {
  state.model = model;
  state.phi = null;
  state.branch = null;
  state.error = null;
  playback.clear();
  status('loading model ...');
  const probe = await framesOf([new Array(7).fill(0)]); // the API's models have 7 joints
  const q0 = startConfiguration(probe.joints);
  const first = (await framesOf([q0])).configurations[0];
  const zero = probe.configurations[0];
  const p = first.points;
  const size = distance(p.shoulder, p.elbow) + distance(p.elbow, p.wrist) + distance(p.wrist, p.hand) || 1;
  const base = probe.base;
  const lowest = Math.min(base[2][3], ...[zero.points, first.points].flatMap((pts) => Object.values(pts).map((v) => v[2])));
  const floorZ = Math.floor((lowest - 0.05 * size) * 10) / 10;
  state.joints = probe.joints;
  state.base = base;
  view.build(probe.joints.length, size, base, floorZ);
  view.frameCamera(p.shoulder.map((v, i) => (v + p.hand[i]) / 2), size);
  state.target = first.pose;
  state.startTarget = first.pose;
  view.setTarget(state.target);
  await schedule('target', { objective: { type: 'max_margin' } });
  status(state.error || '', Boolean(state.error));
}

async function modelList() {
  const { models } = await call('v1/models');
  const select = $('model-select');
  select.innerHTML = '';
  for (const m of models.filter((m) => m.srs)) select.add(new Option(`${m.name} (${m.id})`, m.id));
  select.add(new Option('inline / subject JSON ...', '__json__'));
  return models;
}

function modelFromLocation() {
  const hash = new URLSearchParams(location.hash.slice(1));
  if (hash.get('model')) return JSON.parse(hash.get('model'));
  return new URLSearchParams(location.search).get('model');
}

function renderPanel() {
  const loaded = state.error ? null : grid.current();
  drawPanel(state, loaded);
  if (view.arm) view.showSwivel(loaded);
}

function setTarget(matrix) {
  state.target = matrix;
  view.setTarget(matrix, true);
  return schedule('target');
}

// --- wiring ---
// The phi slider (the grid while it is loaded, a solve per position until then, one solve at release) and the
// bands behind it (hover names a branch, a click chooses it).
function wirePhi() {
  // A drag (or a key press) starts: fetch the grid once; until it is here each position is solved on its own.
  for (const name of ['pointerdown', 'keydown', 'focus']) $('phi-slider').addEventListener(name, () => state.branch && grid.ensure());
  // while the slider moves the view is drawn lighter (scene.js: sliderDrag): back at release, or 300 ms after the
  // last move
  const dragEnded = debounced(() => view.sliderDrag(false), 300);
  $('phi-slider').addEventListener('input', (event) => {
    view.sliderDrag(true);
    dragEnded();
    const phi = Number(event.target.value) / DEG;
    const point = grid.at(phi);
    if (point) return showGridPoint(point, event.timeStamp);
    state.phi = phi;
    state.phiInputAt = event.timeStamp;
    schedule('phi');
  });
  // released: one solve at that phi through POST /v1/ik confirms the grid's answer (the same joint values)
  $('phi-slider').addEventListener('change', (event) => {
    view.sliderDrag(false);
    state.phiInputAt = event.timeStamp;
    schedule('phi');
  });
  $('phi-bands').addEventListener('mousemove', (event) => {
    event.target.title = bandTitle(state.feasible[rowAt(event.target, state.feasible, event.offsetY)]);
  });
  $('phi-bands').addEventListener('click', (event) => {
    const entry = state.feasible[rowAt(event.target, state.feasible, event.offsetY)];
    if (!entry || entry.key === branchKey(state.branch)) return;
    state.branch = entry.branch;
    schedule('target');
  });
}

function wire() {
  wirePhi();
  $('branch-select').addEventListener('change', (event) => {
    const [shoulder, elbow, wrist] = event.target.value.split(',').map(Number);
    state.branch = { shoulder, elbow, wrist };
    schedule('target');
  });
  view.transform.addEventListener('objectChange', () => {
    state.target = listFromMatrix4(view.targetMatrix());
    schedule('target');
  });
  const mode = (name) => {
    view.transform.setMode(name);
    $('mode-translate').classList.toggle('on', name === 'translate');
    $('mode-rotate').classList.toggle('on', name === 'rotate');
  };
  $('mode-translate').addEventListener('click', () => mode('translate'));
  $('mode-rotate').addEventListener('click', () => mode('rotate'));
  window.addEventListener('keydown', (event) => {
    if (event.target.tagName === 'INPUT' || event.target.tagName === 'TEXTAREA') return;
    if (event.key === 't') mode('translate');
    if (event.key === 'r') mode('rotate');
  });
  $('best-phi').addEventListener('click', () => schedule('target', { objective: { type: 'max_margin' } }));
  $('reset').addEventListener('click', () => {
    state.phi = null;
    setTarget(state.startTarget);
  });
  ['x', 'y', 'z', 'roll', 'pitch', 'yaw'].forEach((name) =>
    $(`target-${name}`).addEventListener('change', () => setTarget(targetFromInputs())),
  );
  $('model-select').addEventListener('change', (event) => {
    if (event.target.value === '__json__') {
      $('model-json-box').open = true;
      return;
    }
    state.modelName = event.target.selectedOptions[0].textContent;
    loadModel(event.target.value).catch(showProblem);
  });
  $('model-json-copy').addEventListener('click', async () => {
    const ref = state.model;
    if (typeof ref === 'string') {
      const detail = await call(`v1/models/${encodeURIComponent(ref)}`);
      const joints = detail.joints.map(({ velocity, ...j }) => ({ ...j, ...(velocity ? { velocity } : {}) }));
      $('model-json').value = JSON.stringify({ name: `${detail.name} (edited)`, dh_convention: detail.dh_convention, joints, base: { matrix: detail.base }, tool: { matrix: detail.tool }, up: detail.up }, null, 1);
    } else {
      $('model-json').value = JSON.stringify(ref, null, 1);
    }
  });
  $('model-json-load').addEventListener('click', () => {
    let model;
    try {
      model = JSON.parse($('model-json').value);
    } catch (err) {
      status(`the model is not valid JSON: ${err.message}`, true);
      return;
    }
    $('model-select').value = '__json__';
    state.modelName = model.name || model.id || 'inline model';
    loadModel(model).catch(showProblem);
  });
  $('screenshot').addEventListener('click', () => {
    view.renderNow(); // the drawing buffer is read right after a render
    view.canvas.toBlob((blob) => {
      const link = document.createElement('a');
      link.href = URL.createObjectURL(blob);
      const name = typeof state.model === 'string' ? state.model : 'model';
      link.download = `swivel-${name}-phi${state.phi === null ? '' : (state.phi * DEG).toFixed(0)}.png`;
      link.click();
      setTimeout(() => URL.revokeObjectURL(link.href), 10_000);
    }, 'image/png');
  });
  playback.wire();
}

async function main() {
  wire();
  const models = await modelList();
  const requested = modelFromLocation();
  const first = requested || models.find((m) => m.srs).id;
  if (typeof first === 'string' && models.some((m) => m.id === first)) {
    $('model-select').value = first;
    state.modelName = $('model-select').selectedOptions[0].textContent;
  } else {
    $('model-select').value = '__json__';
    $('model-json').value = typeof first === 'string' ? first : JSON.stringify(first, null, 1);
    state.modelName = typeof first === 'string' ? first : first.name || first.id || 'inline model';
  }
  await loadModel(first);
  state.ready = true;
}

window.swivelViewer = {
  state,
  view,
  setTarget,
  schedule,
  /** Resolves when every queued solve has been answered and shown. */
  idle: async () => {
    while (running || loading) await (loading || running).catch(() => {});
  },
  grid,
  screenPoint: (p) => view.screenPoint(p),
  handlePoint: (axis, t) => view.handlePoint(axis, t),
};

main().catch((err) => {
  showProblem(err);
  state.ready = true;
});
