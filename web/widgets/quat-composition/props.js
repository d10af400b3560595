import { vector3 } from '../prop-types.js';

export const props = {
  type: 'object',
  description:
    'two rotations as quaternions q₁ = [cos θ₁/2, sin θ₁/2 u₁] then q₂ (`core.quatFromAxisAngle`): their product q₂q₁ (`core.quatMultiply`) and its matrix (`core.matrixFromQuat`) against the matrix product R₂R₁ (`core.matMul`), with the wrong order q₁q₂ beside them, and the body turned by q₁, then by q₂; the student first says which product is “q₁ then q₂”',
  additionalProperties: false,
  properties: {
    /** the axis of the first rotation (any non-zero vector; the core normalizes it) */
    axis1: { ...vector3, default: [1, 0, 0] },
    /** the angle of the first rotation, degrees */
    angle1: { type: 'number', minimum: -180, maximum: 180, default: 90 },
    /** the axis of the second rotation */
    axis2: { ...vector3, default: [0, 0, 1] },
    /** the angle of the second rotation, degrees */
    angle2: { type: 'number', minimum: -180, maximum: 180, default: 90 },
  },
};

/** Saved: { axis1, angle1, axis2, angle2 }. */
export const saved = ['axis1', 'angle1', 'axis2', 'angle2'];
