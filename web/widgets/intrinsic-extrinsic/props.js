import { angleNames, degreeTriple, eulerSequence } from '../prop-types.js';

export const props = {
  type: 'object',
  description: 'the same product animated about the moving axes and about the fixed axes, side by side',
  additionalProperties: false,
  properties: {
    /** the intrinsic sequence shown on the left; the right shows the reversed sequence, extrinsic */
    sequence: { ...eulerSequence, default: 'ZYX' },
    /** the three angles in degrees */
    angles: { ...degreeTriple, default: [50, 35, 60] },
    /** φ, θ, ψ, or a, b, c where the step's prose states the rule for any angles */
    angleNames: { ...angleNames, default: 'phi-theta-psi' },
  },
};

/** Saved: { sequence, angles }. */
export const saved = ['sequence', 'angles'];
