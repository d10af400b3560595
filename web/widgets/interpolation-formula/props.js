import { bilingual, vector3 } from '../prop-types.js';

export const props = {
  type: 'object',
  description:
    'SLERP from q₀ to q₁ = q₀·`core.quatFromAxisAngle(axis, θ)` with θ = 10^exponent rad shrinking to 10⁻¹²: the textbook sine formula as it stands (`core.slerpNaive`, which gives up at 0/0), the lecture’s power form (`core.slerpByPower`) and the core’s `slerp` (NLERP fallback), each compared with the exact point q₀·quatFromAxisAngle(axis, tθ); Ω read by arccos (`core.angleFromQuatByAcos`) and by atan2 (`core.geodesicAngle`); a log–log plot of Ω’s relative errors over θ; asks first from which angle the sine formula gives no result',
  additionalProperties: false,
  properties: {
    /** the axis of the turn from q₀ to q₁ (normalized by the core) */
    axis: { ...vector3, default: [1, 2, 2] },
    /** θ = 10^exponent radians, the angle of the rotation from q₀ to q₁ */
    exponent: { type: 'number', minimum: -12, maximum: 0, default: -2 },
    /** where along the arc, 0 (q₀) to 1 (q₁) */
    t: { type: 'number', minimum: 0, maximum: 1, default: 0.3 },
    /** the step's goal in one sentence, when the widget is the whole of its step (none by default) */
    goal: { ...bilingual, default: null },
  },
};

/** Saved: { exponent, done } (done: the goal reached). */
export const saved = ['exponent'];
