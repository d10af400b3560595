import { vector3 } from '../prop-types.js';

const turn = { type: 'number', minimum: -180, maximum: 180 };

export const props = {
  type: 'object',
  description:
    'two axis–angle rotations R₁ = R(θ₁, u₁) then R₂ = R(θ₂, u₂): the student guesses where the axis of R₂R₁ lies, then sees it (`core.matMul`, `core.axisAngleFromMatrix`), the other order, and the Gibbs-vector composition checked against the core',
  additionalProperties: false,
  properties: {
    /** the first rotation's axis (any non-zero vector) */
    axis1: { ...vector3, default: [1, 0, 0] },
    /** its angle, degrees */
    angle1: { ...turn, default: 90 },
    /** the second rotation's axis */
    axis2: { ...vector3, default: [0, 1, 0] },
    angle2: { ...turn, default: 90 },
  },
};

/** Saved: the two axes and angles. */
export const saved = ['axis1', 'angle1', 'axis2', 'angle2'];
