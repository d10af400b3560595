import { vector3 } from '../prop-types.js';

export const props = {
  type: 'object',
  description:
    'one rotation R(θ, u) and a second pair (θ′, u′) made from it: −θ and −u together, −u alone, a full turn added or taken away; the student guesses “same rotation?”, then sees both from `core.matrixFromAxisAngle` and their geodesic distance',
  additionalProperties: false,
  properties: {
    /** the axis u (any non-zero vector; the core normalizes it) */
    axis: { ...vector3, default: [1, 2, 2] },
    /** θ in degrees */
    angle: { type: 'number', minimum: -360, maximum: 360, default: 60 },
  },
};

/** Saved: { axis, angle }. */
export const saved = ['axis', 'angle'];
