import { bilingual, vector3 } from '../prop-types.js';

export const props = {
  type: 'object',
  description:
    'p′ = q p q* for q = [cos θ/2, sin θ/2 u] (`core.quatFromAxisAngle`, `core.quatMultiply`, `core.quatConjugate`): the point p and its image, the path of p as θ grows, the scalar part of q p alone (not a point) that q* cancels, −q giving the same p′, and the rotation about a point c, c + q (p − c) q* (`core.rotateAboutPoint`); asks first where −q sends p',
  additionalProperties: false,
  properties: {
    /** θ, degrees */
    angleDeg: { type: 'number', minimum: -360, maximum: 360, default: 90 },
    /** the axis u (any non-zero direction; the core normalises it) */
    axis: { ...vector3, default: [0, 0, 1] },
    /** the point p turned */
    point: { ...vector3, default: [1, 0, 1] },
    /** the centre c of the rotation about a point */
    center: { ...vector3, default: [1, 0, 0] },
    /** turn about c instead of the origin */
    aboutCenter: { type: 'boolean', default: false },
    /** the step's goal in one sentence, when the widget is the whole of its step (none by default) */
    goal: { ...bilingual, default: null },
  },
};

/** Saved: { angleDeg, axis, point, center, aboutCenter, negated, done }. */
export const saved = ['angleDeg', 'axis', 'point', 'center', 'aboutCenter'];
