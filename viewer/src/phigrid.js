// The phi drag from one request: POST /v1/viewer/phi-grid answers the selected branch's exact IK solution at
// every phi of a grid (with frames, margins and every branch's smallest margin along phi), so a drag shows the
// grid solution at the slider's phi with no request per input event. The slider's step is the grid's step.

export const GRID_POINTS = 720; // 0.5 deg: the slider's step (index.html)

const ROW = [0, 0, 0, 1];

/** The grid for the current model, target and branch, fetched at most once for each (a drag start asks). */
export function createPhiGrid({ state, call }) {
  let grid = null;
  let loading = null;
  let enabled = true; // false: every slider position is solved on its own (the old way, for a comparison)
  const keyOf = () => JSON.stringify([state.model, state.target, state.branch]);

  function current() {
    return enabled && grid && grid.key === keyOf() ? grid : null;
  }

  /** Resolves to the grid of the current model, target and branch (null when the pose has none). */
  function ensure() {
    if (current()) return Promise.resolve(grid);
    if (loading && loading.key === keyOf()) return loading.promise;
    const key = keyOf();
    const body = { model: state.model, pose: { matrix: state.target }, branch: state.branch, points: GRID_POINTS };
    const promise = call('v1/viewer/phi-grid', body)
      .then((answer) => {
        if (key === keyOf()) grid = { ...answer, key };
        return current();
      })
      .catch(() => null) // no grid (unreachable pose, a stale request): the slider solves each position instead
      .finally(() => {
        if (loading && loading.key === key) loading = null;
      });
    loading = { key, promise };
    return promise;
  }

  /** The grid point nearest `phi` [rad]: its index, phi, q and a configuration as POST /v1/fk/frames gives it. */
  function at(phi) {
    const g = current();
    if (!g) return null;
    const n = g.phi.length;
    const i = (((Math.round((phi + Math.PI) / g.step) % n) + n) % n); // phi_k = -pi + k step; phi_0 is +pi
    return {
      index: i,
      phi: g.phi[i],
      q: g.q[i],
      withinLimits: g.within_limits[i],
      configuration: {
        frames: g.frames[i].map((rows) => [...rows, ROW]),
        pose: [...g.pose[i], ROW],
        points: { shoulder: g.points.shoulder[i], elbow: g.points.elbow[i], wrist: g.points.wrist[i], hand: g.points.hand[i] },
        phi: g.fk_phi[i],
        margins: g.margins[i],
      },
    };
  }

  return { ensure, current, at, enable: (on) => (enabled = on) };
}
