import { Group } from 'three';
import { makeArrow } from './arrow.js';
import { makeTextSprite } from './text-sprite.js';
import { AXIS_COLORS, AXIS_CSS } from './colors.js';

const SUBSCRIPTS = { 0: '₀', 1: '₁', 2: '₂', 3: '₃' };
const UNIT_AXES = { x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] };

/**
 * A frame: its three unit axes as arrows, x red, y green, z blue, each labelled with its letter and the frame's
 * index (x₀ …, x₁ …), so the frame reads without colour too. Pose it with adapter.setObjectRotation.
 * @param {{ index?: number|string, length?: number, radius?: number, opacity?: number, labels?: boolean,
 *   letters?: string }} [options] letters: the names of the x, y, z axes ('xyz', or the lecture's 'ijk')
 * @returns {Group}
 */
export function makeFrameAxes({
  index = '',
  length = 1,
  radius = 0.022,
  opacity = 1,
  labels = true,
  letters = 'xyz',
} = {}) {
  const frame = new Group();
  for (const [i, axis] of ['x', 'y', 'z'].entries()) {
    frame.add(makeArrow(UNIT_AXES[axis], { length, radius, color: AXIS_COLORS[axis], opacity }));
    if (!labels) continue;
    const label = makeTextSprite(`${letters[i]}${SUBSCRIPTS[index] ?? index}`, AXIS_CSS[axis]);
    label.position.set(...UNIT_AXES[axis].map((c) => c * (length + 0.16)));
    frame.add(label);
  }
  return frame;
}
