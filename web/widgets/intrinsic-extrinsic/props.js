import { degreeTriple, eulerSequence } from '../prop-types.js';

export const props = {
  type: 'object',
  additionalProperties: false,
  properties: {
    /** the intrinsic sequence shown on the left; the right shows the reversed sequence, extrinsic */
    sequence: eulerSequence,
    /** [a, b, c] in degrees */
    angles: degreeTriple,
  },
};
