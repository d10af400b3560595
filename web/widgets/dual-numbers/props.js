import { bilingual } from '../prop-types.js';

/** The functions f of f(a + εb) = f(a) + ε f′(a) b, by the core's names (`core.dualNumberApply`). */
export const FUNCTIONS = ['sin', 'cos', 'exp', 'sqrt', 'square', 'inverse'];

/** a dual number a + εb as [a, b] */
const dualNumber = {
  type: 'array',
  minItems: 2,
  maxItems: 2,
  items: { type: 'number', minimum: -100, maximum: 100 },
};

export const props = {
  type: 'object',
  description:
    'a dual-number calculator: (a + εb)(c + εd) = ac + ε(ad + bc) with the ε² term bd struck out (`core.dualNumberProduct`), and f(a + εb) = f(a) + ε f′(a) b for f among sin, cos, exp, √, square and inverse (`core.dualNumberApply`), with the tangent line at a drawn on the graph of f; asks first for the ε part of (2 + ε)²',
  additionalProperties: false,
  properties: {
    /** the left factor a + εb of the product, as [a, b] */
    left: { ...dualNumber, default: [2, 1] },
    /** the right factor c + εd, as [c, d] */
    right: { ...dualNumber, default: [3, -1] },
    /** the function applied */
    f: { enum: FUNCTIONS, default: 'square' },
    /** the dual number it is applied to, [a, b] */
    at: { ...dualNumber, default: [2, 1] },
    /** the step's goal in one sentence, when the widget is the whole of its step (none by default) */
    goal: { ...bilingual, default: null },
  },
};

/** Saved: { left, right, f, at, done } (done: the goal reached). */
export const saved = ['left', 'right', 'f', 'at'];
