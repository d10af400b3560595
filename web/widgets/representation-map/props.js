import { degreeTriple, eulerKind, eulerSequence } from '../prop-types.js';

export const props = {
  type: 'object',
  additionalProperties: false,
  properties: {
    /** the Euler angles the student sets the rotation with, and reads back */
    sequence: eulerSequence,
    kind: eulerKind,
    angles: degreeTriple,
  },
};
