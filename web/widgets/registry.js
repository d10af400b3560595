/**
 * The widgets a lesson can embed, by the name lesson.json gives them (`steps[].widgets[].widget`). One file per
 * widget in this folder, loaded only when a page needs it. `props` describes what lesson.json may pass (a JSON Schema
 * subset, checked by tests/site).
 *
 * A widget module exports `mount(host, context)` → `{ setLanguage(lang), destroy() }` where context is
 * `{ core, props, lang, saved, save, lessonId, stepId }` (docs/site.md).
 */

const degrees = { type: 'number', minimum: -180, maximum: 180 };
const eulerSequence = {
  enum: ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX', 'XYX', 'XZX', 'YXY', 'YZY', 'ZXZ', 'ZYZ'],
};

export const WIDGETS = {
  'frame-rotation': {
    load: () => import('./frame-rotation.js'),
    props: {
      type: 'object',
      additionalProperties: false,
      properties: {
        sequence: eulerSequence,
        kind: { enum: ['intrinsic', 'extrinsic'] },
        angles: { type: 'array', minItems: 3, maxItems: 3, items: degrees },
        draggable: { type: 'boolean' },
        axisLetters: { enum: ['xyz', 'ijk'] },
      },
    },
  },
  'elementary-rotations': {
    load: () => import('./elementary-rotations.js'),
    props: {
      type: 'object',
      additionalProperties: false,
      properties: {
        axes: { type: 'array', minItems: 1, maxItems: 3, items: { enum: ['x', 'y', 'z'] } },
        angles: {
          type: 'object',
          additionalProperties: false,
          properties: { x: degrees, y: degrees, z: degrees },
        },
        show: { enum: ['x', 'y', 'z'] },
      },
    },
  },
};

/** @param {string} name @returns {boolean} */
export const hasWidget = (name) => Object.hasOwn(WIDGETS, name);
