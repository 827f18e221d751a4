// Trajectories for playback: the API's answer (POST /v1/trajectories/*, or `swivel plan --format json`), or an
// exported CSV (`time,<joint names>`) or OpenSim .mot file. Result: {t: [s], q: [[rad] x n], source}.

const RAD = Math.PI / 180;

/** Columns of `names` in `header` (by name; by order when the file has exactly n joint columns). */
function jointColumns(header, names) {
  const byName = names.map((n) => header.indexOf(n));
  if (byName.every((i) => i > 0)) return { columns: byName, note: '' };
  if (header.length - 1 >= names.length) {
    const columns = names.map((_, i) => i + 1);
    return { columns, note: `columns taken in order (${header.slice(1, names.length + 1).join(', ')})` };
  }
  throw new Error(`the file has ${header.length - 1} joint columns; the model has ${names.length} joints (${names.join(', ')})`);
}

function table(rows, header, names, scale) {
  if (header[0].toLowerCase() !== 'time') throw new Error(`the first column must be "time", got "${header[0]}"`);
  const { columns, note } = jointColumns(header, names);
  const t = [];
  const q = [];
  rows.forEach((cells, index) => {
    const values = cells.map(Number);
    if (values.length < header.length || values.some((v) => !Number.isFinite(v))) {
      throw new Error(`row ${index + 1} is not ${header.length} numbers`);
    }
    t.push(values[0]);
    q.push(columns.map((c) => values[c] * scale));
  });
  if (t.length < 1) throw new Error('the file has no samples');
  for (let i = 1; i < t.length; i++) if (!(t[i] >= t[i - 1])) throw new Error(`time goes back at row ${i + 1}`);
  return { t, q, note };
}

export function parseTrajectory(text, filename, names, csvDegrees) {
  const lower = filename.toLowerCase();
  if (lower.endsWith('.json') || text.trimStart().startsWith('{')) {
    const body = JSON.parse(text);
    const samples = body.samples || body;
    if (!Array.isArray(samples.t) || !Array.isArray(samples.q)) throw new Error('JSON must hold samples.t and samples.q');
    return { t: samples.t, q: samples.q, note: '', source: filename };
  }
  const lines = text.split(/\r?\n/).filter((l) => l.trim() !== '');
  if (lower.endsWith('.mot') || lines.some((l) => l.trim() === 'endheader')) {
    const end = lines.findIndex((l) => l.trim() === 'endheader');
    if (end < 0) throw new Error('.mot file without endheader');
    const degrees = !lines.slice(0, end).some((l) => l.replace(/\s/g, '') === 'inDegrees=no');
    const header = lines[end + 1].trim().split(/\s+/);
    const rows = lines.slice(end + 2).map((l) => l.trim().split(/\s+/));
    return { ...table(rows, header, names, degrees ? RAD : 1), source: filename };
  }
  const header = lines[0].split(',').map((c) => c.trim());
  const rows = lines.slice(1).map((l) => l.split(','));
  return { ...table(rows, header, names, csvDegrees ? RAD : 1), source: filename };
}

/** The sample shown at time `time`: the last one at or before it. */
export function sampleAt(t, time) {
  let lo = 0;
  let hi = t.length - 1;
  if (time >= t[hi]) return hi;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (t[mid] <= time) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}
