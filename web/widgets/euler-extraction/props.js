import { degreeTriple, eulerKind, eulerSequence } from '../prop-types.js';

export const props = {
  type: 'object',
  description: 'angles back from a matrix: both solutions as ghosts, the family at the lock',
  additionalProperties: false,
  properties: {
    sequence: { ...eulerSequence, default: 'ZYZ' },
    kind: { ...eulerKind, default: 'intrinsic' },
    angles: { ...degreeTriple, default: [30, 45, 60] },
  },
};

/** Saved: { sequence, kind, angles, free } (free: the angle chosen along the family at the lock, read by the widget). */
export const saved = ['sequence', 'kind', 'angles'];
