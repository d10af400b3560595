/**
 * The path of the lock-pass widget, computed by the core: a body turning at a constant angular speed about a fixed
 * axis, placed so that the middle angle of `sequence` (intrinsic) comes within `closest` radians of its lock value
 * (0 for a proper sequence ABA, 90° for a Tait–Bryan one ABC) halfway through, and the three angles the core reads
 * back along it, unwrapped, with their rates by central differences.
 *
 * Why this path: the lock is where the body's last axis C lines up with the first fixed axis A. Start from
 * M₀ = R_B(m₀) (m₀ = d for ABA, 90° − d for ABC), whose C axis is d away from A, and turn about u = M₀ w, w the
 * axis that is neither B nor C: u is perpendicular to M₀C, so C sweeps a great circle whose closest point to A is
 * M₀C, at angle d.
 */

/** the time the body takes for the whole path, seconds, and the number of samples along it */
export const DURATION = 6;
export const SAMPLES = 1201;

const AXIS = { X: [1, 0, 0], Y: [0, 1, 0], Z: [0, 0, 1] };

/** @param {string} seq @returns {boolean} whether the sequence is proper Euler (ABA) */
export const isProper = (seq) => seq[0] === seq[2];

/**
 * @param {any} core the rotation core
 * @param {string} seq one of the 12 sequences
 * @param {number} closest the closest approach d, radians, in [0, π/4]
 * @param {number} speed the angular speed ω, radians per second
 */
export function lockPath(core, seq, closest, speed) {
  const B = seq[1];
  const w = 'XYZ'.split('').find((a) => a !== B && a !== seq[2]);
  const middle0 = isProper(seq) ? closest : Math.PI / 2 - closest;
  const M0 = core.matrixFromEuler(seq, 'intrinsic', [0, middle0, 0]);
  const u = core.matApply(M0, AXIS[w]);
  const dt = DURATION / (SAMPLES - 1);
  const times = Array.from({ length: SAMPLES }, (_, k) => k * dt);
  const matrices = times.map((t) => core.matMul(core.matrixFromAxisAngle(u, speed * (t - DURATION / 2)), M0));
  const raw = matrices.map((m) => core.eulerFromMatrix(seq, 'intrinsic', m).angles);
  const angles = [0, 1, 2].map((i) => unwrap(raw.map((a) => a[i])));
  const rates = angles.map((series) => centralDifferences(series, dt));
  const lock = isProper(seq) ? 0 : Math.PI / 2;
  const distance = angles[1].map((theta) => Math.abs(Math.abs(theta) - lock));
  const peak = Math.max(...rates[0].map(Math.abs), ...rates[2].map(Math.abs));
  return { times, matrices, angles, rates, distance, peak, axis: u, dt };
}

/** A series of angles made continuous: each step taken modulo 2π into (−π, π]. @param {number[]} series */
export function unwrap(series) {
  const out = [series[0]];
  for (let k = 1; k < series.length; k++) {
    let step = series[k] - series[k - 1];
    step -= 2 * Math.PI * Math.round(step / (2 * Math.PI));
    out.push(out[k - 1] + step);
  }
  return out;
}

/** Rates by central differences (one-sided at the ends). @param {number[]} series @param {number} dt */
export function centralDifferences(series, dt) {
  const n = series.length;
  return series.map((_, k) => {
    const a = series[Math.max(0, k - 1)];
    const b = series[Math.min(n - 1, k + 1)];
    return (b - a) / (dt * (Math.min(n - 1, k + 1) - Math.max(0, k - 1)));
  });
}
