import { bilingual, vector3 } from '../prop-types.js';

export const props = {
  type: 'object',
  description:
    'two bone frames, R₁ = I and R₂ a twist of θ about an axis, blended with weights w and 1 − w: the average of the matrices w R₁ + (1 − w) R₂ (`core.linearBlendRigid`) drawn as a frame whose axes shrink and stop being perpendicular, with its determinant and ‖MᵀM − I‖, beside the dual-quaternion blend of the same two motions (`core.dualQuatBlend`), a rotation; asks first for the determinant at w = ½ for a half-turn twist',
  additionalProperties: false,
  properties: {
    /** the twist of the second bone, degrees */
    angle: { type: 'number', minimum: 0, maximum: 180, default: 120 },
    /** its axis, the axis of the bone (any non-zero vector, normalized by the core) */
    axis: { ...vector3, default: [1, 0, 0] },
    /** the weight w of the first bone (the second has 1 − w) */
    w: { type: 'number', minimum: 0, maximum: 1, default: 0.5 },
    /** the step's goal in one sentence, when the widget is the whole of its step (none by default) */
    goal: { ...bilingual, default: null },
  },
};

/** Saved: { angle, w, done } (done: the goal reached). */
export const saved = ['angle', 'w'];
