export const props = {
  type: 'object',
  additionalProperties: false,
  properties: {
    /** the matrix shown first, 9 numbers row-major (as typed) */
    matrix: {
      type: 'array',
      minItems: 9,
      maxItems: 9,
      items: { type: 'number' },
      default: [1, 0, 0, 0, 1, 0, 0, 0, 1],
    },
  },
};

/** Saved: { matrix }. */
export const saved = ['matrix'];
