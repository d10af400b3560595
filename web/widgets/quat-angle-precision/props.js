import { bilingual, vector3 } from '../prop-types.js';

export const props = {
  type: 'object',
  description:
    'the angle of q = `core.quatFromAxisAngle(u, θ)` read back two ways as θ shrinks to 10⁻¹²: the slide’s 2 acos w (`core.angleFromQuatByAcos`) and 2 atan2(|v|, w) (`core.angleFromQuatByAtan2`), their relative errors now and on a log–log plot, and both readings of θu magnified 1/θ times in the scene; the student first says which recipe loses digits near the identity',
  additionalProperties: false,
  properties: {
    /** the axis u of the rotation (normalized by the core) */
    axis: { ...vector3, default: [1, 2, 2] },
    /** θ = 10^exponent radians */
    exponent: { type: 'number', minimum: -12, maximum: 0, default: -3 },
    /** the step's goal in one sentence, when the widget is the whole of its step (none by default) */
    goal: { ...bilingual, default: null },
  },
};

/** Saved: { axis, exponent, done } (done: the goal reached). */
export const saved = ['axis', 'exponent'];
