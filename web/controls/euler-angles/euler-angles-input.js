import { AngleInput } from '../angle-input/angle-input.js';
import { renderTex } from '../../content/markdown.js';
import { t } from '../../i18n/i18n.js';

/** Degrees of turn per pixel dragged on an object. */
const DEGREES_PER_PIXEL = 0.5;
const GREEK = ['\\alpha', '\\beta', '\\gamma'];
const GREEK_TEXT = ['α', 'β', 'γ'];

/**
 * Three Euler angles of one sequence and kind, in degrees: a fieldset with a legend and one AngleInput per angle
 * (data-angle="angle-1" … "angle-3"). The widget turns them into a matrix with core.matrixFromEuler. Dragging an
 * object can move the same angles (dragBy), so a drag and the sliders always describe one rotation.
 */
export class EulerAnglesInput {
  /**
   * @param {{ sequence: string, kind: 'intrinsic'|'extrinsic', angles: number[], lang: 'fr'|'en',
   *   onChange: (angles: number[]) => void }} options angles in degrees
   */
  constructor({ sequence, kind, angles, lang, onChange }) {
    this.sequence = sequence;
    this.kind = kind;
    this.angles = [...angles];
    this.onChange = onChange;
    this.element = document.createElement('fieldset');
    this.element.className = 'angles';
    this.legend = document.createElement('legend');
    this.element.append(this.legend);
    this.inputs = this.angles.map(
      (value, i) =>
        new AngleInput({
          labelHtml: '',
          lang,
          value,
          name: `angle-${i + 1}`,
          onChange: (degrees) => {
            this.angles[i] = degrees;
            this.onChange([...this.angles]);
          },
        }),
    );
    this.element.append(...this.inputs.map((input) => input.element));
    this.setLanguage(lang);
  }

  /** @returns {number[]} the three angles, degrees */
  get value() {
    return [...this.angles];
  }

  /** Shows `angles` (degrees) without calling back. @param {number[]} angles */
  show(angles) {
    this.angles = [...angles];
    this.angles.forEach((value, i) => this.inputs[i].show(value));
  }

  /** Sets `angles` (degrees) and calls back, as if the student had moved the sliders. @param {number[]} angles */
  set(angles) {
    this.show(angles.map(tenth));
    this.onChange([...this.angles]);
  }

  /**
   * A drag on the object: sideways turns about the first axis of the sequence, up/down about the second.
   * @param {number} dx pixels @param {number} dy pixels
   */
  dragBy(dx, dy) {
    this.set([
      wrap(this.angles[0] + dx * DEGREES_PER_PIXEL),
      clamp(this.angles[1] + dy * DEGREES_PER_PIXEL),
      this.angles[2],
    ]);
  }

  /** @param {'fr'|'en'} lang */
  setLanguage(lang) {
    this.legend.textContent = t('euler.angles', lang, {
      seq: this.sequence,
      kind: t(`euler.${this.kind}`, lang),
    });
    this.inputs.forEach((input, i) => {
      input.setLabel(...angleLabel(this.sequence, this.kind, i, lang));
      input.setLanguage(lang);
    });
  }
}

/**
 * The label of the i-th angle: its Greek letter and the axis it turns about. Intrinsic angles turn about the moving
 * axes, marked with primes (z, y′, x″); extrinsic ones about the fixed axes of frame 0.
 */
function angleLabel(sequence, kind, i, lang) {
  const letter = sequence[i].toLowerCase();
  const axisTex = kind === 'intrinsic' ? `${letter}${"'".repeat(i)}` : `${letter}_0`;
  const axisText = kind === 'intrinsic' ? `${letter}${['', '′', '″'][i]}` : `${letter}₀`;
  const html = `${renderTex(GREEK[i])} — ${t('euler.angle', lang, { n: i + 1, axis: renderTex(axisTex) })}`;
  const text = `${GREEK_TEXT[i]} — ${t('euler.angle', lang, { n: i + 1, axis: axisText })}`;
  return [html, text];
}

/** The TeX of the three angles' names, for a caption such as R_ZYX(α, β, γ). */
export const EULER_ANGLE_TEX = GREEK.join(',');

/**
 * Three angles in degrees from saved state or props, or null when they are not that.
 * @param {unknown} value
 * @returns {number[] | null}
 */
export function validAngles(value) {
  return Array.isArray(value) &&
    value.length === 3 &&
    value.every((a) => Number.isFinite(a) && Math.abs(a) <= 180)
    ? [...value]
    : null;
}

/**
 * Builds a widget's three angle controls into `box` and returns them; `onChange(angles)` gets every new triple.
 * @param {HTMLElement} box
 * @param {{ sequence: string, kind: string, angles: number[], lang: 'fr'|'en' }} options
 * @param {(angles: number[]) => void} onChange
 */
export function mountEulerAngles(box, { sequence, kind, angles, lang }, onChange) {
  const input = new EulerAnglesInput({ sequence, kind, angles, lang, onChange });
  box.append(input.element);
  return input;
}

/**
 * The angles a widget starts from: what it saved last time, else what lesson.json passes, else its own default.
 * @param {{ angles?: unknown } | undefined} saved @param {{ angles?: unknown }} props @param {number[]} fallback
 */
export function startingAngles(saved, props, fallback) {
  return validAngles(saved?.angles) ?? validAngles(props.angles) ?? [...fallback];
}

/** degrees folded into [-180, 180] */
const wrap = (degrees) => tenth(((((degrees + 180) % 360) + 360) % 360) - 180);
/** degrees kept in [-180, 180] (the middle angle is not wrapped, so a drag stops at its end) */
const clamp = (degrees) => tenth(Math.max(-180, Math.min(180, degrees)));
const tenth = (degrees) => Math.round(degrees * 10) / 10;
