import { axisLetters, bilingual, degrees } from '../prop-types.js';

/** one elementary rotation of the product: about frame 0's axis `axis`, by angleDeg */
const factor = {
  type: 'object',
  additionalProperties: false,
  required: ['axis', 'angleDeg'],
  properties: { axis: { enum: ['x', 'y', 'z'] }, angleDeg: degrees },
};

export const props = {
  type: 'object',
  description:
    'a quick check before the step’s widget: where a unit vector of frame 0 goes under a product of elementary rotations (or its transpose), or whether a matrix is a rotation; the answer, the matrix and the frame it moves appear once the student has answered, judged by the core; the step’s goal in one sentence, shown “done” once answered',
  additionalProperties: false,
  properties: {
    /** 'image': where does the unit vector `vector` go under R (or Rᵀ); 'is-rotation': is `matrix` a rotation? */
    ask: { enum: ['image', 'is-rotation'], default: 'image' },
    /** R = the product of these, in the order written (column vectors: the last one acts first) */
    factors: {
      type: 'array',
      minItems: 1,
      maxItems: 4,
      items: factor,
      default: [
        { axis: 'z', angleDeg: 90 },
        { axis: 'x', angleDeg: 90 },
      ],
    },
    /** the unit vector of frame 0 followed */
    vector: { enum: ['x', 'y', 'z'], default: 'x' },
    /** ask about Rᵀ instead of R */
    transpose: { type: 'boolean', default: false },
    /** the matrix asked about by 'is-rotation', 9 numbers row-major */
    matrix: {
      type: 'array',
      minItems: 9,
      maxItems: 9,
      items: { type: 'number', minimum: -10, maximum: 10 },
      default: [0, 1, 0, 1, 0, 0, 0, 0, 1],
    },
    axisLetters: { ...axisLetters, default: 'ijk' },
    /** the step's goal in one sentence; none by default */
    goal: { ...bilingual, default: null },
  },
};

/** Saved: { answer, done }, read back by the widget itself (the props stay the lesson's question). */
export const saved = [];
