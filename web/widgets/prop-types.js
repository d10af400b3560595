import { EULER_SEQUENCES } from '../core/euler-sequences.js';

/** JSON Schema fragments shared by the widgets' `<name>/props.js` files (each prop then gives its own default). */

/** An angle in degrees, as the UI shows it. */
export const degrees = { type: 'number', minimum: -180, maximum: 180 };

/** One of the 12 Euler sequences. */
export const eulerSequence = { enum: [...EULER_SEQUENCES] };

export const eulerKind = { enum: ['intrinsic', 'extrinsic'] };

/** Three angles in degrees. */
export const degreeTriple = { type: 'array', minItems: 3, maxItems: 3, items: degrees };

/** A vector of three numbers. */
export const vector3 = { type: 'array', minItems: 3, maxItems: 3, items: { type: 'number' } };

/** The letters of the axes: x, y, z or the lecture's i, j, k. */
export const axisLetters = { enum: ['xyz', 'ijk'] };

/** How the three Euler angles are named: φ, θ, ψ as in the lecture, or a, b, c where a step's prose says so. */
export const angleNames = { enum: ['phi-theta-psi', 'abc'] };

/** A text of lesson data in both languages. */
export const bilingual = {
  type: 'object',
  additionalProperties: false,
  required: ['fr', 'en'],
  properties: { fr: { type: 'string' }, en: { type: 'string' } },
};

/**
 * A pointer to another lesson (its title from lessons/manifest.json, a link once it is ready) or to a step of one,
 * given in lesson.json so that no widget names a lesson: `{ lesson: '<lesson id>' }`, `{ lesson, step }`,
 * `{ step: '<step id>', text: { fr, en } }` (a step of the page the widget is on).
 */
export const pointer = {
  type: 'object',
  additionalProperties: false,
  properties: { lesson: { type: 'string' }, step: { type: 'string' }, text: bilingual },
};

export const pointers = { type: 'array', items: pointer };
