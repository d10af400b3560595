import { degreeTriple, eulerKind, eulerSequence } from '../prop-types.js';

export const props = {
  type: 'object',
  additionalProperties: false,
  properties: {
    sequence: eulerSequence,
    kind: eulerKind,
    angles: degreeTriple,
    draggable: { type: 'boolean' },
    axisLetters: { enum: ['xyz', 'ijk'] },
  },
};
