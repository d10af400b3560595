import { axisLetters, degreeTriple, eulerKind, eulerSequence } from '../prop-types.js';

export const props = {
  type: 'object',
  additionalProperties: false,
  properties: {
    /** the Euler angles frame 1 is turned by */
    sequence: { ...eulerSequence, default: 'ZYX' },
    kind: { ...eulerKind, default: 'intrinsic' },
    angles: { ...degreeTriple, default: [30, 20, 10] },
    /** whether dragging the body turns frame 1 (else it turns the view) */
    draggable: { type: 'boolean', default: true },
    /** 'ijk' names frame 1's axes i₁, j₁, k₁ as in the lecture */
    axisLetters: { ...axisLetters, default: 'xyz' },
  },
};

/** Saved: { angles }. */
export const saved = ['angles'];
