import { degreeTriple, eulerKind, eulerSequence, pointers } from '../prop-types.js';

export const props = {
  type: 'object',
  description:
    'one rotation as matrix, Euler angles, θu / Gibbs / MRP, axis–angle and quaternion, with their counts',
  additionalProperties: false,
  properties: {
    /** the Euler angles the student sets the rotation with, and reads back */
    sequence: { ...eulerSequence, default: 'ZYZ' },
    kind: { ...eulerKind, default: 'intrinsic' },
    angles: { ...degreeTriple, default: [30, 45, 60] },
    /** where each representation is treated (lessons, or steps of this one), by card; none by default */
    pointers: {
      type: 'object',
      additionalProperties: false,
      properties: {
        matrix: pointers,
        euler: pointers,
        vector: pointers,
        'axis-angle': pointers,
        quaternion: pointers,
      },
      default: {},
    },
  },
};

/** Saved: { angles }. */
export const saved = ['angles'];
