// Small matrix helpers on the API's row-major 4x4 lists. No arm conventions live here: every joint frame,
// limit and point comes from the API (POST /v1/fk/frames).

export function poseErrors(pose, target) {
  // position error [m] and the angle of R_pose^T R_target [rad] (the API's definitions)
  let dp = 0;
  for (let i = 0; i < 3; i++) dp += (pose[i][3] - target[i][3]) ** 2;
  let trace = 0;
  for (let i = 0; i < 3; i++) for (let k = 0; k < 3; k++) trace += pose[k][i] * target[k][i];
  const cos = Math.min(1, Math.max(-1, (trace - 1) / 2));
  // acos loses precision near 0; the chordal norm |R_pose - R_target|_F / sqrt(2) is the angle to 1e-16 there
  let chord = 0;
  for (let i = 0; i < 3; i++) for (let k = 0; k < 3; k++) chord += (pose[i][k] - target[i][k]) ** 2;
  const angle = cos > 0.999 ? 2 * Math.asin(Math.min(1, Math.sqrt(chord / 8))) : Math.acos(cos);
  return { position: Math.sqrt(dp), orientation: angle };
}

export function distance(a, b) {
  return Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

/** Row-major 4x4 list from a three.js Matrix4 (column-major elements). */
export function listFromMatrix4(m) {
  const e = m.elements;
  return [
    [e[0], e[4], e[8], e[12]],
    [e[1], e[5], e[9], e[13]],
    [e[2], e[6], e[10], e[14]],
    [0, 0, 0, 1],
  ];
}

/** A three.js Matrix4 from a row-major 4x4 list. */
export function setMatrix4(m, rows) {
  m.set(...rows[0], ...rows[1], ...rows[2], ...rows[3]);
  return m;
}

/** R = Rz(yaw) Ry(pitch) Rx(roll), fixed axes X, Y, Z [rad] -> row-major 3x3. */
export function rotationFromRpy(roll, pitch, yaw) {
  const [cr, sr, cp, sp, cy, sy] = [Math.cos(roll), Math.sin(roll), Math.cos(pitch), Math.sin(pitch), Math.cos(yaw), Math.sin(yaw)];
  return [
    [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
    [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
    [-sp, cp * sr, cp * cr],
  ];
}

/** Inverse of rotationFromRpy: [roll, pitch, yaw] [rad]. */
export function rpyFromRotation(r) {
  const pitch = Math.asin(Math.max(-1, Math.min(1, -r[2][0])));
  if (Math.abs(r[2][0]) > 1 - 1e-12) return [0, pitch, Math.atan2(-r[0][1], r[1][1])];
  return [Math.atan2(r[2][1], r[2][2]), pitch, Math.atan2(r[1][0], r[0][0])];
}

export const DEG = 180 / Math.PI;
