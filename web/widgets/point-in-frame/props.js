const coordinate = { type: 'number', minimum: -2, maximum: 2 };

export const props = {
  type: 'object',
  additionalProperties: false,
  properties: {
    point: { type: 'array', minItems: 3, maxItems: 3, items: coordinate },
  },
};
