// The phi slider's background: one row per branch, the row's exact feasible phi intervals (`feasible_phi` of
// POST /v1/ik) filled; with the phi grid loaded, each filled phi is coloured by that branch's smallest joint
// margin there (green well inside the limits, amber near one), the same scale as the joints. The selected branch
// is drawn strong and outlined, the others faint; a row with no feasible phi is hatched.

const MARGIN_FULL = 0.5; // the margin drawn full green (as the joint colours in scene.js)

export function marginStyle(margin, alpha) {
  if (margin === null || margin === undefined) return `rgba(138, 143, 152, ${alpha})`;
  const hue = (Math.max(0, Math.min(1, margin / MARGIN_FULL)) * 120).toFixed(0);
  return `hsla(${hue}, 75%, 45%, ${alpha})`;
}

/** Which branch row (an index of `feasible`) a y [CSS px] on the canvas falls in. */
export function rowAt(canvas, feasible, y) {
  const rows = feasible.length || 1;
  return Math.max(0, Math.min(rows - 1, Math.floor((y / canvas.clientHeight) * rows)));
}

let cached = null; // the rows drawn for the last (feasible, selection, grid, size): a drag redraws only the phi line

export function drawBands(canvas, feasible, selectedKey, phi, grid = null) {
  const ratio = window.devicePixelRatio || 1;
  const width = canvas.clientWidth;
  const height = canvas.clientHeight;
  const same = cached && cached.feasible === feasible && cached.selectedKey === selectedKey && cached.grid === grid;
  if (!same || cached.width !== width || cached.height !== height) {
    const rows = document.createElement('canvas');
    rows.width = Math.round(width * ratio);
    rows.height = Math.round(height * ratio);
    const g = rows.getContext('2d');
    g.setTransform(ratio, 0, 0, ratio, 0, 0);
    drawRows(g, width, height, feasible, selectedKey, grid);
    cached = { feasible, selectedKey, grid, width, height, rows };
  }
  if (canvas.width !== cached.rows.width || canvas.height !== cached.rows.height) {
    canvas.width = cached.rows.width;
    canvas.height = cached.rows.height;
  }
  const g = canvas.getContext('2d');
  g.setTransform(1, 0, 0, 1, 0, 0);
  g.clearRect(0, 0, canvas.width, canvas.height);
  g.drawImage(cached.rows, 0, 0);
  if (Number.isFinite(phi)) {
    g.setTransform(ratio, 0, 0, ratio, 0, 0);
    g.fillStyle = '#c0392b';
    g.fillRect(((phi + Math.PI) / (2 * Math.PI)) * width - 1, 0, 2, height);
  }
}

function drawRows(g, width, height, feasible, selectedKey, grid) {
  const x = (value) => ((value + Math.PI) / (2 * Math.PI)) * width;
  const rows = feasible.length || 1;
  const rowHeight = height / rows;
  feasible.forEach((entry, row) => {
    const selected = entry.key === selectedKey;
    const alpha = selected ? 0.95 : 0.35;
    const top = row * rowHeight + 1;
    const h = rowHeight - 2;
    if (!entry.intervals.length) {
      g.fillStyle = 'rgba(173, 181, 189, 0.3)';
      for (let px = 0; px < width; px += 8) g.fillRect(px, top, 2, h);
    }
    for (const [a, b] of entry.intervals) {
      if (!grid) {
        g.fillStyle = `rgba(40, 160, 90, ${alpha})`;
        g.fillRect(x(a), top, Math.max(1, x(b) - x(a)), h);
        continue;
      }
      // grid cells inside the interval, each coloured by the branch's smallest margin at its phi
      const margins = grid.min_margin[row];
      for (let k = 0; k < grid.phi.length; k++) {
        const left = Math.max(a, grid.phi[k] - grid.step / 2);
        const right = Math.min(b, grid.phi[k] + grid.step / 2);
        if (right <= left) continue;
        g.fillStyle = marginStyle(margins[k], alpha);
        g.fillRect(x(left), top, Math.max(1, x(right) - x(left)), h);
      }
    }
    if (selected) {
      g.strokeStyle = 'rgba(0, 0, 0, 0.7)';
      g.strokeRect(0.5, row * rowHeight + 0.5, width - 1, rowHeight - 1);
    }
  });
}
