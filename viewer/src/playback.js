// Trajectory playback: plan through POST /v1/trajectories/joint or /cartesian, or load an exported file; every
// sample's joint frames come from POST /v1/fk/frames (in chunks), then a time slider and Play step through them.

import { parseTrajectory, sampleAt } from './trajectory.js';

const $ = (id) => document.getElementById(id);
const FRAMES_PER_CALL = 1000; // the API's cap per POST /v1/fk/frames
const LIMITS = { velocity: [1, 1, 1, 1, 1, 1, 1], acceleration: [4, 4, 4, 4, 4, 4, 4], jerk: [40, 40, 40, 40, 40, 40, 40] };

export function planRequest(kind, state) {
  if (kind === 'joint') {
    // halfway from q to the middle of each joint's range (the middle itself can be a singular, straight arm)
    const halfway = state.joints.map((j, i) => (j.lower !== null && j.upper !== null ? (state.q[i] + (j.lower + j.upper) / 2) / 2 : state.q[i]));
    return { model: state.model, waypoints: [state.q, halfway], limits: LIMITS, sample_rate: 50 };
  }
  const end = state.target.map((row) => [...row]);
  end[2][3] -= 0.1;
  return {
    model: state.model,
    poses: [{ matrix: state.target }, { matrix: end }],
    interpolation: 'linear',
    phi_policy: { type: 'closest_q' },
    q0: state.q,
    limits: LIMITS,
    sample_rate: 50,
  };
}

export function createPlayback({ state, view, call, status, display, fail }) {
  let edited = false;
  let frameRequest = 0;

  const refresh = () => {
    const p = state.playback;
    $('play').disabled = !p;
    $('time-slider').disabled = !p;
    if (!p) {
      $('time-value').textContent = '';
      return;
    }
    $('play').textContent = p.playing ? 'Pause' : 'Play';
    $('time-slider').max = String(p.duration);
    $('time-slider').value = String(p.time);
    $('time-value').textContent = `t = ${p.time.toFixed(2)} / ${p.duration.toFixed(2)} s, sample ${p.index + 1} of ${p.t.length}`;
    $('time-value').dataset.index = String(p.index);
  };

  const seek = (time) => {
    const p = state.playback;
    p.time = Math.min(Math.max(time, p.t[0]), p.duration);
    p.index = sampleAt(p.t, p.time);
    display(p.q[p.index], p.configurations[p.index]);
    refresh();
  };

  async function load(t, q, source) {
    const request = ++frameRequest;
    status(`${source}: computing the frames of ${t.length} samples ...`);
    const configurations = [];
    for (let start = 0; start < q.length; start += FRAMES_PER_CALL) {
      const answer = await call('v1/fk/frames', { model: state.model, q: q.slice(start, start + FRAMES_PER_CALL) });
      configurations.push(...answer.configurations);
    }
    if (request !== frameRequest) return;
    state.playback = { t, q, configurations, source, index: 0, time: t[0], duration: t[t.length - 1], playing: false, reachedEnd: false };
    seek(t[0]);
    status(`${source}: ${t.length} samples over ${(t[t.length - 1] - t[0]).toFixed(3)} s; press Play`);
  }

  function play() {
    const p = state.playback;
    if (p.playing) {
      p.playing = false;
      refresh();
      return;
    }
    if (p.index === p.t.length - 1) seek(p.t[0]);
    p.playing = true;
    let last = performance.now();
    const step = (now) => {
      if (!p.playing || state.playback !== p) return;
      const next = p.time + (now - last) / 1000;
      last = now;
      seek(next);
      if (p.index === p.t.length - 1) {
        p.playing = false;
        p.reachedEnd = true;
        status(`${p.source}: played to the last sample (t = ${p.duration.toFixed(3)} s)`);
        refresh();
        return;
      }
      requestAnimationFrame(step);
    };
    requestAnimationFrame(step);
    refresh();
  }

  async function plan() {
    const kind = $('plan-kind').value;
    if (!edited || !$('plan-request').value.trim()) $('plan-request').value = JSON.stringify(planRequest(kind, state), null, 1);
    let body;
    try {
      body = JSON.parse($('plan-request').value);
    } catch (err) {
      status(`the request is not valid JSON: ${err.message}`, true);
      return;
    }
    status(`planning (${kind}) ...`);
    const answer = await call(`v1/trajectories/${kind}`, body);
    await load(answer.samples.t, answer.samples.q, `${kind} plan`);
  }

  async function upload(file) {
    const text = await file.text();
    const names = state.joints.map((j) => j.name);
    const parsed = parseTrajectory(text, file.name, names, $('csv-degrees').checked);
    await load(parsed.t, parsed.q, `${parsed.source}${parsed.note ? ` (${parsed.note})` : ''}`);
  }

  return {
    clear() {
      state.playback = null;
      frameRequest += 1;
      edited = false;
      refresh();
    },
    wire() {
      $('plan-request').addEventListener('input', () => (edited = true));
      $('plan-kind').addEventListener('change', () => {
        edited = false;
        $('plan-request').value = state.q ? JSON.stringify(planRequest($('plan-kind').value, state), null, 1) : '';
      });
      $('plan').addEventListener('click', () => plan().catch(fail));
      $('trajectory-file').addEventListener('change', (event) => {
        const file = event.target.files[0];
        if (file) upload(file).catch(fail);
      });
      $('play').addEventListener('click', play);
      $('time-slider').addEventListener('input', (event) => {
        state.playback.playing = false;
        seek(Number(event.target.value));
      });
    },
  };
}
