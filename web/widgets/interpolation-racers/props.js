import { bilingual, vector3 } from '../prop-types.js';

export const props = {
  type: 'object',
  description:
    'LERP, NLERP and SLERP from q₀ = 1 to q₁ = `core.quatFromAxisAngle(axis, angle)`, three bodies racing at t (LERP’s scaled by |q|², its norm from `core.interpolationPath`), the three paths on the great circle of q₀ and q₁ drawn flat (the chord, the arc) and on lesson 4’s stereographic projection of S³ from −1 (`batch.stereographicFromQuats`: the arc, each method’s points at t = 0, 0.1, …, 1 ticked in its colour, LERP’s divided by their norm, beads on NLERP’s ticks at their norm), and their angular speeds along t (`core.interpolationPath`’s `angularSpeed`) plotted; asks first how uneven NLERP is at 180°',
  additionalProperties: false,
  properties: {
    /** the angle of the rotation from q₀ to q₁, degrees */
    angle: { type: 'number', minimum: 1, maximum: 180, default: 120 },
    /** its axis (any non-zero vector, normalized by the core) */
    axis: { ...vector3, default: [0, 0, 1] },
    /** where the racers are, 0 (q₀) to 1 (q₁) */
    t: { type: 'number', minimum: 0, maximum: 1, default: 0.5 },
    /** the step's goal in one sentence, when the widget is the whole of its step (none by default) */
    goal: { ...bilingual, default: null },
  },
};

/** Saved: { angle, t, done } (done: the goal reached). */
export const saved = ['angle', 't'];
