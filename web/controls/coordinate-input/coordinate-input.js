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

const AXES = ['x', 'y', 'z'];

/**
 * The three coordinate controls of a vector, one per axis (each tagged `axis-x` … for its colour).
 * @param {{ lang: 'fr'|'en', value: number[], min?: number, max?: number,
 *   label: (i: number) => { html: string, text: string }, spoken: (lang: 'fr'|'en', i: number) => string,
 *   name: (i: number) => string, onChange: (vector: number[], i: number, value: number) => void }} options
 *   label: the i-th field's label, as HTML and as plain text; name: its data-angle name; onChange: the vector with
 *   coordinate i just typed or slid (and that coordinate alone, for a widget that reads it in another frame)
 */
export function makeVectorInputs({ lang, value, min, max, label, spoken, name, onChange }) {
  let vector = [...value];
  const inputs = AXES.map((axis, i) => {
    const { html, text } = label(i);
    const input = makeCoordinateInput({
      labelHtml: html,
      labelText: text,
      spoken: (l) => spoken(l, i),
      lang,
      value: vector[i],
      min,
      max,
      name: name(i),
      onChange: (x) => {
        vector = vector.map((old, j) => (j === i ? x : old));
        onChange([...vector], i, x);
      },
    });
    input.element.classList.add(`axis-${axis}`);
    return input;
  });
  return {
    inputs,
    elements: inputs.map((input) => input.element),
    /** Shows `next` without calling back. @param {number[]} next */
    show(next) {
      vector = [...next];
      inputs.forEach((input, i) => input.show(vector[i]));
    },
    /** @param {'fr'|'en'} next */
    setLanguage(next) {
      inputs.forEach((input) => input.setLanguage(next));
    },
  };
}
