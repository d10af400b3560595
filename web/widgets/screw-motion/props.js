import { bilingual, vector3 } from '../prop-types.js';

/** a translation or a point, scene units: the coordinate controls' range */
const place = { ...vector3, items: { type: 'number', minimum: -2, maximum: 2 } };

export const props = {
  type: 'object',
  description:
    'a rigid motion (rotation by an angle about an axis, then a translation) as its unit dual quaternion σ = r + ε d (`core.dualQuatFromRotationTranslation`), with its dual norm |r| + ε (r·d)/|r| (`core.dualQuatNorm`), a point moved by r p r* + t (`core.dualQuatTransformPoint`), and its screw (Chasles, `core.dualQuatScrew`): the axis drawn in 3-D, the angle and the slide; the body follows the screw as the student scrubs a parameter τ (`core.dualQuatFromScrew` of τθ and τs); asks first how far the body slides along the axis',
  additionalProperties: false,
  properties: {
    /** the angle of the rotation, degrees */
    angle: { type: 'number', minimum: -180, maximum: 180, default: 90 },
    /** its axis (any non-zero vector; the core normalizes it) */
    axis: { ...vector3, default: [0, 0, 1] },
    /** the translation, applied after the rotation */
    translation: { ...place, default: [1, 0, 2] },
    /** the point whose image and path along the screw are drawn */
    point: { ...place, default: [1, 0.5, 0] },
    /** how far along the screw the body is, 0 (at rest) to 1 (the whole motion) */
    tau: { type: 'number', minimum: 0, maximum: 1, default: 1 },
    /** the step's goal in one sentence, when the widget is the whole of its step (none by default) */
    goal: { ...bilingual, default: null },
  },
};

/** Saved: { angle, axis, translation, point, tau, done } (done: the goal reached). */
export const saved = ['angle', 'axis', 'translation', 'point', 'tau'];
