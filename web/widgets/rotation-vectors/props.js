import { vector3 } from '../prop-types.js';

export const props = {
  type: 'object',
  description:
    'θ from 0 to 360° about one axis and the three 3-number vectors θu, tan(θ/2)u, tan(θ/4)u from the core (`rotationVectorFromQuat`, `gibbsVectorFromQuat`, `mrpFromQuat`), with their curves over a whole turn; the student first guesses where the Gibbs vector becomes infinite',
  additionalProperties: false,
  properties: {
    /** the axis u (any non-zero vector; the core normalizes it) */
    axis: { ...vector3, default: [0, 0, 1] },
    /** θ in degrees */
    angle: { type: 'number', minimum: 0, maximum: 360, default: 90 },
  },
};

/** Saved: { axis, angle }. */
export const saved = ['axis', 'angle'];
