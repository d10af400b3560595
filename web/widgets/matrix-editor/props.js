export const props = {
  type: 'object',
  description:
    'type any 3×3 matrix: is it a rotation (core.rotationDefect), what it does to the frame, nearest rotation',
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
