import { AngleInput } from '../angle-input/angle-input.js';

/** The messages of a coordinate field (keys of this control's strings.js). */
const COORDINATE_MESSAGES = {
  empty: 'coordinate.empty',
  range: 'coordinate.range',
  unit: 'coordinate.unit',
};

/**
 * A coordinate control (a point's v1, v2 or v3): the angle control's slider and field, for a plain number in scene
 * units, by steps of 0.05, read by the core's number reader; bad text gets a message, never a crash.
 * @param {{ labelHtml: string, labelText: string, lang: 'fr'|'en', value: number, min?: number, max?: number,
 *   onChange: (value: number) => void, name?: string }} options
 * @returns {AngleInput}
 */
export function makeCoordinateInput({ min = -2, max = 2, ...options }) {
  return new AngleInput({
    ...options,
    min,
    max,
    step: 0.05,
    digits: 2,
    unit: '',
    messages: COORDINATE_MESSAGES,
  });
}

/**
 * A coordinate rounded to the slider's grid (a dragged point), kept in [min, max].
 * @param {number} value @param {number} min @param {number} max
 */
export function snapCoordinate(value, min, max) {
  return Math.min(max, Math.max(min, Math.round(value * 20) / 20));
}
