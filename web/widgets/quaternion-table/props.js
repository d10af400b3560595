import { bilingual } from '../prop-types.js';

export const props = {
  type: 'object',
  description:
    'from complex numbers to quaternions: a point z of the plane turned by e^{iθ} = cos θ + i sin θ, the product computed by the core as one of quaternions w + x i (`core.quatMultiply`); then the multiplication table of 1, i, j, k that the student fills, each cell checked against `core.quatMultiply`; each unit, and each product, shown as the rotation of a body (i ≙ a half turn about x, `core.axisAngleFromQuat`); asks first what j i is',
  additionalProperties: false,
  properties: {
    /** the point z = a + b i of the plane, [a, b] */
    point: {
      type: 'array',
      minItems: 2,
      maxItems: 2,
      items: { type: 'number', minimum: -2, maximum: 2 },
      default: [2, 1],
    },
    /** θ, degrees */
    angleDeg: { type: 'number', minimum: -180, maximum: 180, default: 30 },
    /** the step's goal in one sentence, when the widget is the whole of its step (none by default) */
    goal: { ...bilingual, default: null },
  },
};

/** Saved: { angleDeg, cells: { 'a·b': answer }, done }. */
export const saved = ['angleDeg'];
