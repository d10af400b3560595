import { axisLetters, degrees } from '../prop-types.js';

const coordinate = { type: 'number', minimum: -2, maximum: 2 };

export const props = {
  type: 'object',
  description:
    'one matrix R read two ways, side by side: on the left the vector turns in a fixed frame (v′ = R v), on the right the frame turns by R and the fixed vector’s coordinates change by the inverse (Rᵀ v); asks for the passive coordinates before showing them',
  additionalProperties: false,
  properties: {
    /** R is the elementary rotation about frame 0's axis `axis` by angleDeg */
    axis: { enum: ['x', 'y', 'z'], default: 'z' },
    angleDeg: { ...degrees, default: 90 },
    /** v, the vector's coordinates in frame 0 */
    vector: { type: 'array', minItems: 3, maxItems: 3, items: coordinate, default: [1, 1, 0] },
    /** ask for the passive coordinates Rᵀ v before showing them (only when, for the props, the four choices differ) */
    predict: { type: 'boolean', default: true },
    axisLetters: { ...axisLetters, default: 'ijk' },
  },
};

/**
 * Saved: { axis, angleDeg, vector, guess }, all read back by the widget itself: the props stay the lesson's rotation,
 * which the prediction asks about.
 */
export const saved = [];
