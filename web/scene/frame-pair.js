import { Group } from 'three';
import { makeFrameAxes } from './frame-axes.js';
import { makeAsymmetricBody } from './body.js';

/**
 * Frame 0 (fixed, long and faint) and frame 1 (a group holding its axes and, if asked, the asymmetric body), as the
 * course draws two frames sharing an origin. Pose frame 1 with adapter.setObjectRotation(frame1, ⁰R₁).
 * @param {{ letters?: string, body?: boolean, labelHeight?: number }} [options]
 * @returns {{ frame0: Group, frame1: Group, axes1: Group, body: Group | null }}
 */
export function makeFramePair({ letters = 'xyz', body = true, labelHeight } = {}) {
  const frame0 = makeFrameAxes({
    index: 0,
    length: 1.25,
    radius: 0.012,
    opacity: 0.55,
    letters,
    labelHeight,
  });
  const frame1 = new Group();
  const axes1 = makeFrameAxes({ index: 1, letters, labelHeight });
  const object = body ? makeAsymmetricBody() : null;
  frame1.add(axes1);
  if (object) frame1.add(object);
  return { frame0, frame1, axes1, body: object };
}
