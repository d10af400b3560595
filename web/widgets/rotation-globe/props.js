import { bilingual } from '../prop-types.js';

export const props = {
  type: 'object',
  description:
    'the slide’s picture of the space of rotations: a globe whose North pole is the identity, whose parallels are the rotations of equal angle and whose meridians are the axes, drawn from the points (w, x, y) of the core’s q = (cos θ/2, sin θ/2 u) for the axes u of the plane z = 0; θ from 0 to 360°, the body turned beside it; after the student guesses where the full turn lands, the opposite point −q, the same rotation',
  additionalProperties: false,
  properties: {
    /** θ in degrees, 0 to 360 */
    angle: { type: 'number', minimum: 0, maximum: 360, default: 90 },
    /** the axis u = Rz(azimuth) x, in the plane z = 0, degrees */
    azimuth: { type: 'number', minimum: -180, maximum: 180, default: 0 },
    /** the step's goal in one sentence; none by default */
    goal: { ...bilingual, default: null },
  },
};

/** Saved: { angle, azimuth } (and done, read back by the widget itself). */
export const saved = ['angle', 'azimuth'];
