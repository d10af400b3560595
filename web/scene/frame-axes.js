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
 *   letters?: string, directions?: number[][], labelHeight?: number }} [options] letters: the names of the x, y, z
 *   axes ('xyz', or the lecture's 'ijk'); directions: where the three arrows point (unit vectors from the core;
 *   the unit axes by default), e.g. a flipped axis; labelHeight in scene units
 * @returns {Group}
 */
export function makeFrameAxes({
  index = '',
  length = 1,
  radius = 0.022,
  opacity = 1,
  labels = true,
  letters = 'xyz',
  directions = [UNIT_AXES.x, UNIT_AXES.y, UNIT_AXES.z],
  labelHeight,
} = {}) {
  const frame = new Group();
  for (const [i, axis] of ['x', 'y', 'z'].entries()) {
    frame.add(makeArrow(directions[i], { length, radius, color: AXIS_COLORS[axis], opacity }));
    if (!labels) continue;
    const label = makeTextSprite(`${letters[i]}${SUBSCRIPTS[index] ?? index}`, AXIS_CSS[axis], labelHeight);
    label.position.set(...directions[i].map((c) => c * (length + 0.16)));
    frame.add(label);
  }
  return frame;
}
