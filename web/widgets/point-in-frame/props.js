const coordinate = { type: 'number', minimum: -2, maximum: 2 };

export const props = {
  type: 'object',
  additionalProperties: false,
  properties: {
    /** the point's coordinates at first */
    point: { type: 'array', minItems: 3, maxItems: 3, items: coordinate, default: [0.6, 1.4, 0.9] },
  },
};

/** Saved: { point: [v1, v2, v3] }. */
export const saved = ['point'];
