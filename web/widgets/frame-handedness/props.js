import { axisLetters } from '../prop-types.js';

export const props = {
  type: 'object',
  description:
    'flip any axis; x × y drawn (core.crossMatrix/matApply) and compared with z; right- or left-handed from the determinant',
  additionalProperties: false,
  properties: {
    /** the axes flipped at first */
    flipped: {
      type: 'array',
      minItems: 3,
      maxItems: 3,
      items: { type: 'boolean' },
      default: [false, false, false],
    },
    axisLetters: { ...axisLetters, default: 'xyz' },
  },
};

/** Saved: { flipped: [bool, bool, bool] }. */
export const saved = ['flipped'];
