// The side panel: the model, phi and the bands, the branch menu, q with the limits and margins, the hand's error
// and the target's fields. It only shows `state` (the API's answers); main.js wires the inputs.

import { DEG, rotationFromRpy, rpyFromRotation } from './kinematics.js';
import { drawBands } from './phibar.js';
import { marginColour } from './scene.js';

const $ = (id) => document.getElementById(id);
// DOM writes only where the value changed: each write costs a style, layout and paint pass of the panel
const text = (element, value) => element.textContent !== value && (element.textContent = value);
const put = (element, key, value) => element[key] !== value && (element[key] = value);
const sign = (v) => (v > 0 ? '+1' : '-1');
export const branchKey = (b) => `${b.shoulder},${b.elbow},${b.wrist}`;
export const branchLabel = (b) => `shoulder ${sign(b.shoulder)} / elbow ${sign(b.elbow)} / wrist ${sign(b.wrist)}`;

/** The side panel from `state` (and the phi grid, when loaded: the bands' margins). */
export function drawPanel(state, loaded) {
  const phi = state.phi;
  text($('phi-value'), phi === null ? '' : `${(phi * DEG).toFixed(2)} deg (${phi.toFixed(4)} rad)`);
  put($('phi-value').dataset, 'phi', phi === null ? '' : String(phi));
  if (phi !== null && document.activeElement !== $('phi-slider')) put($('phi-slider'), 'value', (phi * DEG).toFixed(1));
  drawBands($('phi-bands'), state.feasible, state.branch && branchKey(state.branch), phi, loaded);
  const select = $('branch-select');
  if (select.options.length !== state.branches.length) {
    select.innerHTML = '';
    state.branches.forEach((b) => select.add(new Option(branchLabel(b), branchKey(b))));
  }
  for (const option of select.options) {
    const entry = state.feasible.find((f) => f.key === option.value);
    text(option, `${branchLabel(entry.branch)}${entry.intervals.length ? '' : ' (no feasible phi)'}`);
  }
  if (state.branch) put(select, 'value', branchKey(state.branch));
  const body = $('joints').tBodies[0];
  const configuration = state.configuration;
  if (body.rows.length !== state.joints.length) {
    body.innerHTML = state.joints.map(() => '<tr><td></td><td class="num"></td><td class="num small"></td><td><span class="bar"><span></span></span><span class="num small"></span></td></tr>').join('');
  }
  state.joints.forEach((joint, j) => {
    const cells = body.rows[j].cells;
    text(cells[0], joint.name);
    text(cells[1], state.q ? (state.q[j] * DEG).toFixed(2) : '');
    const limit = (v) => (v === null ? '-' : (v * DEG).toFixed(0));
    text(cells[2], `${limit(joint.lower)} .. ${limit(joint.upper)}`);
    const margin = configuration ? configuration.margins[j] : null;
    const fill = cells[3].querySelector('.bar span');
    put(fill.style, 'width', margin === null ? '100%' : `${Math.max(0, Math.min(1, margin)) * 100}%`);
    if (put(fill.dataset, 'colour', marginColour(margin).getStyle())) fill.style.background = fill.dataset.colour;
    text(cells[3].lastChild, margin === null ? 'free' : margin.toFixed(2));
    put(body.rows[j].dataset, 'margin', margin === null ? '' : String(margin));
  });
  const e = state.poseError;
  text($('hand-errors'), e
    ? `hand pose error (FK of the shown q vs the target): ${e.position.toExponential(1)} m, ${e.orientation.toExponential(1)} rad` +
      (state.withinLimits === false ? ' | outside the joint limits' : '')
    : '');
  if (state.target && !['target-x', 'target-y', 'target-z', 'target-roll', 'target-pitch', 'target-yaw'].includes(document.activeElement.id)) {
    ['x', 'y', 'z'].forEach((axis, i) => put($(`target-${axis}`), 'value', state.target[i][3].toFixed(4)));
    const rpy = rpyFromRotation(state.target);
    ['roll', 'pitch', 'yaw'].forEach((name, i) => put($(`target-${name}`), 'value', (rpy[i] * DEG).toFixed(2)));
  }
  text($('model-name'), state.modelName);
}

export function targetFromInputs() {
  const value = (id) => Number($(id).value);
  const r = rotationFromRpy(value('target-roll') / DEG, value('target-pitch') / DEG, value('target-yaw') / DEG);
  return [
    [...r[0], value('target-x')],
    [...r[1], value('target-y')],
    [...r[2], value('target-z')],
    [0, 0, 0, 1],
  ];
}


/** The hover text of a band row: its branch and its feasible phi [deg]. */
export function bandTitle(entry) {
  if (!entry) return '';
  const spans = entry.intervals.map(([a, b]) => `${(a * DEG).toFixed(1)}° to ${(b * DEG).toFixed(1)}°`);
  return `${branchLabel(entry.branch)}: ${spans.length ? `feasible φ ${spans.join(', ')}` : 'no feasible φ'} (click to choose)`;
}

/** `fn` once `ms` [ms] after the last call. */
export function debounced(fn, ms) {
  let timer = null;
  return () => {
    clearTimeout(timer);
    timer = setTimeout(fn, ms);
  };
}

/** `fn` now, or (called again within `ms` [ms]) once when `ms` have passed since the last run. */
export function throttled(fn, ms) {
  let timer = null;
  let last = -Infinity;
  const run = () => {
    timer = null;
    last = performance.now();
    fn();
  };
  return () => {
    if (timer) return;
    const wait = last + ms - performance.now();
    if (wait <= 0) run();
    else timer = setTimeout(run, wait);
  };
}
