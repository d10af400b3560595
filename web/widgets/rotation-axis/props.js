import { degreeTriple, eulerKind, eulerSequence } from '../prop-types.js';

export const props = {
  type: 'object',
  description:
    'any rotation, set by Euler angles or by dragging the body, seen as one turn: its axis u and angle θ from `core.axisAngleFromMatrix`, the points on the axis fixed, three marked points on their circles ⟂ u; the student first guesses which marked point stays put',
  additionalProperties: false,
  properties: {
    /** the Euler angles that set the rotation */
    sequence: { ...eulerSequence, default: 'ZYZ' },
    kind: { ...eulerKind, default: 'intrinsic' },
    angles: { ...degreeTriple, default: [30, 45, 60] },
  },
};

/** Saved: { angles }. */
export const saved = ['angles'];
