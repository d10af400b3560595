import { degrees } from '../prop-types.js';

export const props = {
  type: 'object',
  description:
    'Rx(θ), Ry(θ), Rz(θ) from `core.rotationX/Y/Z`, a slider and a matrix each; the scene shows the one last moved (or chosen) with its axis and angle arc',
  additionalProperties: false,
  properties: {
    /** the elementary rotations shown, one panel each */
    axes: {
      type: 'array',
      minItems: 1,
      maxItems: 3,
      items: { enum: ['x', 'y', 'z'] },
      default: ['x', 'y', 'z'],
    },
    /** the starting angle of each, degrees */
    angles: {
      type: 'object',
      additionalProperties: false,
      properties: { x: degrees, y: degrees, z: degrees },
      default: { x: 30, y: 30, z: 30 },
    },
    /** the rotation drawn first (the first of `axes` when it is not one of them) */
    show: { enum: ['x', 'y', 'z'], default: 'x' },
  },
};

/** Saved: { angles: {x, y, z}, show }. */
export const saved = ['angles', 'show'];
