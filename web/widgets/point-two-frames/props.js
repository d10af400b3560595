import { degreeTriple, eulerKind, eulerSequence } from '../prop-types.js';

const coordinate = { type: 'number', minimum: -4, maximum: 4 };

export const props = {
  type: 'object',
  additionalProperties: false,
  properties: {
    point1: { type: 'array', minItems: 3, maxItems: 3, items: coordinate },
    angles: degreeTriple,
    sequence: eulerSequence,
    kind: eulerKind,
    axisLetters: { enum: ['xyz', 'ijk'] },
  },
};
