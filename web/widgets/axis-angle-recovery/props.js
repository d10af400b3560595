import { vector3 } from '../prop-types.js';

export const props = {
  type: 'object',
  description:
    'any matrix back to (θ, u) by the naive recipe (`core.axisAngleByTrace`, acos of the trace) and the robust one (`core.axisAngleByAtan2`), near-identity and near-half-turn presets built by the core, errors against the true angle and residuals; the student first guesses which recipe fails near 0',
  additionalProperties: false,
  properties: {
    /** the axis the presets turn about (any non-zero vector; the core normalizes it) */
    axis: { ...vector3, default: [1, 2, 2] },
    /** the preset shown first */
    preset: { enum: ['tiny', 'small', 'generic', 'nearHalf', 'half'], default: 'generic' },
  },
};

/** Saved: { axis, preset }. */
export const saved = ['axis', 'preset'];
