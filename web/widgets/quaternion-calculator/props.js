import { bilingual } from '../prop-types.js';

export const OPERATIONS = ['conjugate', 'norm', 'inverse', 'normalize'];

export const props = {
  type: 'object',
  description:
    'a calculator for the conjugate, norm, inverse and normalised quaternion of a quaternion the student types (`core.quatConjugate`, `core.quatNorm`, `core.quatInverse`, `core.quatNormalize`): the student computes the result by hand and types it (read by the core’s number reader), the calculator judges it within 0.005 before showing the core’s; the body turned by q/‖q‖; asks first whether the inverse of this q is its conjugate',
  additionalProperties: false,
  properties: {
    /** the quaternion [w, x, y, z] the calculator starts with */
    quat: {
      type: 'array',
      minItems: 4,
      maxItems: 4,
      items: { type: 'number', minimum: -100, maximum: 100 },
      default: [1, 2, -2, 4],
    },
    /** the operation asked first */
    operation: { enum: OPERATIONS, default: 'inverse' },
    /** the step's goal in one sentence, when the widget is the whole of its step (none by default) */
    goal: { ...bilingual, default: null },
  },
};

/** Saved: { quat, operation, done }. */
export const saved = ['quat', 'operation'];
