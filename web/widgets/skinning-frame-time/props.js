import { bilingual } from '../prop-types.js';

export const SIZES = [1000, 2000, 5000, 10000, 20000, 50000, 100000];

export const props = {
  type: 'object',
  description:
    'the arm of `skinned-arm` with as many vertices as the student picks (1,000 to 100,000), twisting and bending on its own, deformed every frame by the core (`core.skinning`, LBS and DLB); the page’s own time per frame for each method, the median over the last 60 frames, and its share of a 16.7 ms frame, so how many vertices one frame could hold; one deformation a frame, so the page never freezes, and none while the widget is off screen; asks first how many vertices fit in one frame',
  additionalProperties: false,
  properties: {
    /** the mesh's size, vertices (rounded to whole rings of 48) */
    vertices: { enum: SIZES, default: 10000 },
    /** whether the timings wait for the student's guess */
    predict: { type: 'boolean', default: true },
    /** the step's goal in one sentence, when the widget is the whole of its step (none by default) */
    goal: { ...bilingual, default: null },
  },
};

/** Saved: { vertices, done } (done: the goal reached). */
export const saved = ['vertices'];
