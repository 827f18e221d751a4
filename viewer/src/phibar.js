// The phi slider's background: the feasible phi intervals of every branch, one row per branch, from the API's
// `feasible_phi` (POST /v1/ik without phi); the selected branch's row is drawn strong, the others faint.

export function drawBands(canvas, feasible, selectedKey, phi) {
  const ratio = window.devicePixelRatio || 1;
  const width = canvas.clientWidth;
  const height = canvas.clientHeight;
  canvas.width = Math.round(width * ratio);
  canvas.height = Math.round(height * ratio);
  const g = canvas.getContext('2d');
  g.setTransform(ratio, 0, 0, ratio, 0, 0);
  g.clearRect(0, 0, width, height);
  const x = (value) => ((value + Math.PI) / (2 * Math.PI)) * width;
  const rows = feasible.length || 1;
  const rowHeight = height / rows;
  feasible.forEach((entry, row) => {
    const selected = entry.key === selectedKey;
    g.fillStyle = selected ? 'rgba(40, 160, 90, 0.95)' : 'rgba(40, 160, 90, 0.35)';
    for (const [a, b] of entry.intervals) g.fillRect(x(a), row * rowHeight + 1, Math.max(1, x(b) - x(a)), rowHeight - 2);
    if (selected) {
      g.strokeStyle = 'rgba(0, 0, 0, 0.5)';
      g.strokeRect(0.5, row * rowHeight + 0.5, width - 1, rowHeight - 1);
    }
  });
  if (Number.isFinite(phi)) {
    g.fillStyle = '#c0392b';
    g.fillRect(x(phi) - 1, 0, 2, height);
  }
}
