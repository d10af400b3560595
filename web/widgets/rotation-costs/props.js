import { bilingual } from '../prop-types.js';

export const props = {
  type: 'object',
  description:
    'what a rotation costs: the operation counts of composing and of rotating a vector, matrix vs quaternion (`core.operationCounts`, counted in the core’s own code, beside the slide’s table where it is wrong), then a live timing in the student’s browser of n compositions and n rotations each way through the core’s batch kernels (`batch.quatMultiply`, `batch.matMul`, `batch.quatRotate`, `batch.matApply`), in slices with a progress bar so that the page never freezes, and the ratios on that machine; the student first guesses which composes faster',
  additionalProperties: false,
  properties: {
    /** items per kernel in a timing run */
    n: { type: 'integer', minimum: 1000, maximum: 10000000, default: 1000000 },
    /**
     * the slide's table, lesson data beside the core's counts: per `operation-form` row of core.operationCounts,
     * [multiplications, additions] as the slide prints it (its 15M 15A for "transformation" holds for the
     * t = 2v × p form only)
     */
    slide: {
      type: 'object',
      additionalProperties: false,
      properties: Object.fromEntries(
        [
          'compose-matrix',
          'compose-quaternion',
          'rotate-matrix',
          'rotate-cross-form',
          'rotate-hamilton-products',
        ].map((row) => [
          row,
          { type: 'array', minItems: 2, maxItems: 2, items: { type: 'integer', minimum: 0 } },
        ]),
      ),
      default: {
        'compose-matrix': [27, 18],
        'compose-quaternion': [16, 12],
        'rotate-matrix': [9, 6],
        'rotate-cross-form': [15, 15],
        'rotate-hamilton-products': [15, 15],
      },
    },
    /** the step's goal in one sentence, when the widget is the whole of its step (none by default) */
    goal: { ...bilingual, default: null },
  },
};

/** Saved: { n, done } (done: the goal reached). */
export const saved = ['n'];
