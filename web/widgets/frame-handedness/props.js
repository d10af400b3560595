export const props = {
  type: 'object',
  additionalProperties: false,
  properties: {
    flipped: { type: 'array', minItems: 3, maxItems: 3, items: { type: 'boolean' } },
    axisLetters: { enum: ['xyz', 'ijk'] },
  },
};
