import { degreeTriple, eulerKind, eulerSequence } from '../prop-types.js';

export const props = {
  type: 'object',
  description: 'any of the 12 sequences, intrinsic or extrinsic, three sliders, the object and R',
  additionalProperties: false,
  properties: {
    sequence: { ...eulerSequence, default: 'ZYZ' },
    kind: { ...eulerKind, default: 'intrinsic' },
    angles: { ...degreeTriple, default: [30, 45, 60] },
  },
};

/** Saved: { sequence, kind, angles } (the student may pick any sequence and kind). */
export const saved = ['sequence', 'kind', 'angles'];
