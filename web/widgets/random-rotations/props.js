import { bilingual, eulerSequence } from '../prop-types.js';

export const props = {
  type: 'object',
  description:
    'two seeded clouds of random rotations, A and B, in the ball (θu/π) or on the half w ≥ 0 of S³ (stereographic): one of three uniform Euler angles (`core.batch.randomQuatsEulerUniform`), one uniform (`core.batch.randomQuatsUniform`); the student says which is uniform, then the histogram of the angle θ of each against the true density (1 − cos θ)/π and its χ² make the difference a number',
  additionalProperties: false,
  properties: {
    /** how many rotations each cloud holds */
    count: { type: 'integer', minimum: 500, maximum: 5000, default: 3000 },
    /** the draw: the same seed gives the same clouds (and decides which of A and B is the uniform one) */
    seed: { type: 'integer', minimum: 1, maximum: 1000000, default: 1 },
    /** the sequence whose three angles the naive draw takes uniform (intrinsic) */
    sequence: { ...eulerSequence, default: 'ZYZ' },
    /** where the clouds are drawn: the ball of rotation vectors or S³ */
    view: { enum: ['ball', 's3'], default: 'ball' },
    /** the step's goal in one sentence, when the widget is the whole of its step (none by default) */
    goal: { ...bilingual, default: null },
  },
};

/** Saved: { seed, view, done } (done: the goal reached). */
export const saved = ['seed', 'view'];
