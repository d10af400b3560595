import { bilingual, vector3 } from '../prop-types.js';

/** a translation or a point, scene units: the coordinate controls' range */
const place = { ...vector3, items: { type: 'number', minimum: -2, maximum: 2 } };

export const props = {
  type: 'object',
  description:
    'two rigid motions A and B, each a rotation (angle, axis: `core.quatFromAxisAngle`) then a translation; the body after B then A and after A then B side by side (`core.rigidMotionCompose`), the 4×4 homogeneous matrices of A, B and both products live (`core.rigidMotionMatrix`), and the rotation of A about a point c the student drags (`core.rotationAboutPoint`: t = c − R c); asks first where the body ends after A then B',
  additionalProperties: false,
  properties: {
    /** the angle of A’s rotation, degrees */
    angleA: { type: 'number', minimum: -180, maximum: 180, default: 90 },
    /** the axis of A’s rotation (any non-zero vector; the core normalizes it) */
    axisA: { ...vector3, default: [0, 0, 1] },
    /** A’s translation, applied after its rotation */
    translationA: { ...place, default: [0, 1, 0] },
    angleB: { type: 'number', minimum: -180, maximum: 180, default: 90 },
    axisB: { ...vector3, default: [1, 0, 0] },
    translationB: { ...place, default: [1, 0, 0] },
    /** the point c that A’s rotation turns about, in the third scene */
    center: { ...place, default: [1, 0, 0] },
    /** the step's goal in one sentence, when the widget is the whole of its step (none by default) */
    goal: { ...bilingual, default: null },
  },
};

/** Saved: { angleA, axisA, translationA, angleB, axisB, translationB, center, done } (done: the goal reached). */
export const saved = ['angleA', 'axisA', 'translationA', 'angleB', 'axisB', 'translationB', 'center'];
