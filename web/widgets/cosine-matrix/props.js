import { degreeTriple, eulerKind, eulerSequence } from '../prop-types.js';

export const props = {
  type: 'object',
  additionalProperties: false,
  properties: {
    sequence: eulerSequence,
    kind: eulerKind,
    angles: degreeTriple,
    axisLetters: { enum: ['xyz', 'ijk'] },
    entry: { type: 'array', minItems: 2, maxItems: 2, items: { type: 'integer', minimum: 1, maximum: 3 } },
  },
};
