import { vector3 } from '../prop-types.js';

const coordinates = {
  type: 'array',
  minItems: 3,
  maxItems: 3,
  items: { type: 'number', minimum: -2, maximum: 2 },
};

export const props = {
  type: 'object',
  description:
    'a vector v split along and across the axis u (`core.rodriguesParts`): P v fixed, (I − P)v turning in the plane ⟂ u, u × v at 90°, and R v; each line of the derivation lights its pieces; the student first says which piece stays put',
  additionalProperties: false,
  properties: {
    /** the axis u (any non-zero vector; the core normalizes it) */
    axis: { ...vector3, default: [1, 2, 2] },
    /** the vector v, dragged or typed */
    vector: { ...coordinates, default: [1, 0, 0] },
    /** θ in degrees */
    angle: { type: 'number', minimum: -180, maximum: 180, default: 90 },
  },
};

/** Saved: { axis, vector, angle }. */
export const saved = ['axis', 'vector', 'angle'];
