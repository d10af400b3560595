import { bilingual, degreeTriple, eulerKind, eulerSequence } from '../prop-types.js';

export const props = {
  type: 'object',
  description:
    'S³ seen by the stereographic projection from −1 (`core.stereographicFromQuat`): thousands of uniform rotations (`batch.randomQuatsUniform`, `batch.stereographicFromQuats`) with the slice of the body’s angle lit, the shells of 90°, 180° and 270°, and the body (Euler angles or a drag) as q and −q with the rotations near it around both; the student first guesses where −q lies',
  additionalProperties: false,
  properties: {
    /** the Euler angles of the body */
    sequence: { ...eulerSequence, default: 'ZYZ' },
    kind: { ...eulerKind, default: 'intrinsic' },
    angles: { ...degreeTriple, default: [60, 80, 20] },
    /** how many uniform rotations are drawn */
    count: { type: 'integer', minimum: 500, maximum: 20000, default: 4000 },
    /** the seed of the draw */
    seed: { type: 'integer', minimum: 0, maximum: 1000000, default: 1 },
    /** the step's goal in one sentence; none by default */
    goal: { ...bilingual, default: null },
  },
};

/** Saved: { angles } (and done, read back by the widget itself). */
export const saved = ['angles'];
