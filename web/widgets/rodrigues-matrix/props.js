import { vector3 } from '../prop-types.js';

const coordinates = {
  type: 'array',
  minItems: 3,
  maxItems: 3,
  items: { type: 'number', minimum: -2, maximum: 2 },
};

export const props = {
  type: 'object',
  description:
    'R(θ, u) = I + sin θ U + (1 − cos θ) U² term by term (`core.rodriguesTerms`): U, U², the two terms as matrices and as what each does to a vector v, the sum compared live with `core.matrixFromAxisAngle`; the student first guesses which term vanishes at 180°',
  additionalProperties: false,
  properties: {
    /** the axis u (any non-zero vector; the core normalizes it) */
    axis: { ...vector3, default: [1, 2, 2] },
    /** θ in degrees */
    angle: { type: 'number', minimum: -180, maximum: 180, default: 90 },
    /** the vector the terms act on */
    vector: { ...coordinates, default: [1, 0, 0] },
  },
};

/** Saved: { axis, angle, vector }. */
export const saved = ['axis', 'angle', 'vector'];
