export const props = {
  type: 'object',
  additionalProperties: false,
  properties: {
    matrix: { type: 'array', minItems: 9, maxItems: 9, items: { type: 'number' } },
  },
};
