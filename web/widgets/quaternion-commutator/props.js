import { bilingual, vector3 } from '../prop-types.js';

const angle = { type: 'number', minimum: -180, maximum: 180 };

export const props = {
  type: 'object',
  description:
    'two rotations q₁, q₂ (axis and angle, `core.quatFromAxisAngle`) applied to a body in both orders, q₁q₂ and q₂q₁ (`core.quatMultiply`); each product split into its scalar part w₁w₂ − v₁·v₂, its symmetric part w₁v₂ + w₂v₁ and its cross part ±v₁ × v₂ (`core.quatProductParts`), and the angle between the two results (`core.quatCommutatorAngle`); presets: perpendicular quarter turns, one axis (they commute), half turns (ij = k, ji = −k, one rotation); asks first whether both orders give one orientation',
  additionalProperties: false,
  properties: {
    /** θ₁, θ₂, degrees */
    angle1: { ...angle, default: 90 },
    angle2: { ...angle, default: 90 },
    /** the axes u₁, u₂ (any non-zero directions; the core normalises them) */
    axis1: { ...vector3, default: [1, 0, 0] },
    axis2: { ...vector3, default: [0, 1, 0] },
    /** the step's goal in one sentence, when the widget is the whole of its step (none by default) */
    goal: { ...bilingual, default: null },
  },
};

/** Saved: { angle1, angle2, axis1, axis2, done }. */
export const saved = ['angle1', 'angle2', 'axis1', 'axis2'];
