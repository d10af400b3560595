const coordinate = { type: 'number', minimum: -2, maximum: 2 };

export const props = {
  type: 'object',
  description: 'a point moved by sliders or dragging; v = v1 x + v2 y + v3 z with its projections',
  additionalProperties: false,
  properties: {
    /** the point's coordinates at first */
    point: { type: 'array', minItems: 3, maxItems: 3, items: coordinate, default: [0.6, 1.4, 0.9] },
  },
};

/** Saved: { point: [v1, v2, v3] }. */
export const saved = ['point'];
