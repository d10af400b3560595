import { Quaternion } from 'three';
import { coreFromQuaternion, quaternionFromCore } from '../../scene/adapter.js';

/** the frame rates the student can pick, and the two the table and the plot compare */
export const FRAME_RATES = [30, 60, 144];
export const COMPARED = [30, 144];

/** whole frames run in `time` seconds at `fps` (a frame that ends within 1e-9 s of `time` counts) */
export const framesIn = (time, fps) => Math.floor(time * fps + 1e-9);

/**
 * The turn as the core runs it (`core.turnTowards`, frame by frame, naive factor k·dt or damped 1 − e^(−k·dt)):
 * the quaternion after the last frame and the angle left to the target after each frame, frame 0 included.
 * @returns {{ q: number[], left: number[] }} left[n] after n frames (radians)
 */
export function coreTurn(core, q0, target, { rate, fps, frames, naive }) {
  const { quats, angleToTarget } = core.turnTowards(q0, target, rate, 1 / fps, frames, naive);
  const q = frames > 0 ? Array.from(quats.slice(4 * (frames - 1), 4 * frames)) : [...q0];
  return { q, left: [core.geodesicAngle(q0, target), ...angleToTarget] };
}

const scratch = new Quaternion();
const goal = new Quaternion();

/**
 * The same turn as a three.js game loop writes it, `head.quaternion.slerp(target, factor)` once per frame: three.js's
 * own slerp, not the core's, so that the widget can show the two agree.
 * @returns {number[]} the quaternion after `frames` frames, [w, x, y, z]
 */
export function threeTurn(q0, target, factor, frames) {
  quaternionFromCore(q0, scratch);
  quaternionFromCore(target, goal);
  for (let n = 0; n < frames; n++) scratch.slerp(goal, factor);
  return coreFromQuaternion(scratch);
}
