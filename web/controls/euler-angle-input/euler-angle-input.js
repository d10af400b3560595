import { t } from '../../i18n/i18n.js';
import { renderTex } from '../../content/tex.js';
import { EULER_SEQUENCES, PROPER_EULER_SEQUENCES, TAIT_BRYAN_SEQUENCES } from '../../core/euler-sequences.js';
import { AngleInput } from '../angle-input/angle-input.js';
import { formatNumber } from '../format/format.js';
import { radToDeg } from '../format/units.js';
import './euler-angle-input.css';

/**
 * The one Euler-angle control of the course: a sequence picker (the 12 sequences, intrinsic or extrinsic) and three
 * labelled angle inputs named as in the lecture and the exercises, φ, θ, ψ, whose labels follow the sequence and the
 * kind ("φ — angle 1 about z", "θ — angle 2 about y′"…). Angles here are degrees (the UI's unit); widgets convert with
 * units.js before calling the core.
 */

// The core's 12 sequences in its two families (web/core/euler-sequences.js, checked against the core's own list).
export const PROPER_SEQUENCES = PROPER_EULER_SEQUENCES;
export { TAIT_BRYAN_SEQUENCES };
export const ALL_SEQUENCES = EULER_SEQUENCES;

/** The lecture's names of the three angles, as TeX and as plain text. */
export const PHI_THETA_PSI = Object.freeze([
  { tex: '\\varphi', text: 'φ' },
  { tex: '\\theta', text: 'θ' },
  { tex: '\\psi', text: 'ψ' },
]);
/** Generic names, for a step whose prose states a rule for any angles (intrinsic ABC (a, b, c) = extrinsic CBA). */
export const ABC = Object.freeze([
  { tex: 'a', text: 'a' },
  { tex: 'b', text: 'b' },
  { tex: 'c', text: 'c' },
]);
/** The names a widget's `angleNames` prop may ask for. */
export const ANGLE_NAMES = Object.freeze({ 'phi-theta-psi': PHI_THETA_PSI, abc: ABC });

/** The TeX of the three angles' names, for a caption such as R_ZYX(φ, θ, ψ). */
export const EULER_ANGLE_TEX = PHI_THETA_PSI.map((name) => name.tex).join(',');

/** Degrees of turn per pixel dragged on an object. */
const DEGREES_PER_PIXEL = 0.5;

/**
 * The axis the i-th angle turns about: intrinsic angles turn about the moving axes, marked with primes (z, y′, x″);
 * extrinsic ones about the fixed axes of frame 0 (x₀, y₀, z₀).
 * @returns {{ tex: string, text: string, letter: 'x'|'y'|'z' }}
 */
export function stepAxisName(sequence, kind, i) {
  const letter = sequence[i].toLowerCase();
  if (kind === 'extrinsic') return { tex: `${letter}_0`, text: `${letter}₀`, letter };
  return { tex: `${letter}${"'".repeat(i)}`, text: `${letter}${['', '′', '″'][i]}`, letter };
}

/** The product the sequence stands for, in TeX: intrinsic R_A(a)R_B(b)R_C(c), extrinsic R_C(c)R_B(b)R_A(a). */
export function productTex(sequence, kind, names = PHI_THETA_PSI) {
  const factors = [0, 1, 2].map((i) => `R_${sequence[i].toLowerCase()}(${names[i].tex})`);
  return (kind === 'intrinsic' ? factors : factors.reverse()).join('\\,');
}

/** Degrees with at most two decimals, no trailing zeros, the decimal comma in French: "30°", "0,17°". */
export function formatDegrees(degrees, lang) {
  const rounded = Math.round(degrees * 100) / 100;
  let text = formatNumber(rounded, lang, 2);
  text = text.replace(/([.,]\d*?)0+$/, '$1').replace(/[.,]$/, '');
  return `${text}°`;
}

/** Degrees as TeX, for formulas: "70^\\circ", "0{,}17^\\circ" in French. */
export function degreesTex(degrees, lang) {
  return formatDegrees(degrees, lang).replace('°', '^\\circ').replace('−', '-').replace(',', '{,}');
}

/** A triple of core angles (radians) as the UI prints it: "(30°, 45°, 60°)". */
export function formatTriple(radians, lang) {
  return `(${radians.map((a) => formatDegrees(radToDeg(a), lang)).join(lang === 'fr' ? ' ; ' : ', ')})`;
}

let pickerCount = 0;

/**
 * The 12 sequences (proper Euler and Tait–Bryan groups) in a select, and intrinsic/extrinsic as two radio buttons.
 */
export class SequencePicker {
  /**
   * @param {{ lang: 'fr'|'en', sequence: string, kind?: 'intrinsic'|'extrinsic', showKind?: boolean,
   *   onChange: (sequence: string, kind: string) => void }} options
   */
  constructor({ lang, sequence, kind = 'intrinsic', showKind = true, onChange }) {
    const id = `sequence-${++pickerCount}`;
    this.sequence = sequence;
    this.kind = kind;
    this.onChange = onChange;
    this.element = document.createElement('div');
    this.element.className = 'sequence-picker';
    const options = (list) => list.map((s) => `<option value="${s}">${s}</option>`).join('');
    this.element.innerHTML = `
      <label class="sequence-field"><span class="sequence-label"></span>
        <select name="sequence" id="${id}-select">
          <optgroup data-group="proper">${options(PROPER_SEQUENCES)}</optgroup>
          <optgroup data-group="tait-bryan">${options(TAIT_BRYAN_SEQUENCES)}</optgroup>
        </select></label>
      <fieldset class="kind-field"${showKind ? '' : ' hidden'}><legend></legend>
        <label><input type="radio" name="${id}-kind" value="intrinsic"> <span data-kind="intrinsic"></span></label>
        <label><input type="radio" name="${id}-kind" value="extrinsic"> <span data-kind="extrinsic"></span></label>
      </fieldset>`;
    this.select = this.element.querySelector('select');
    this.radios = [...this.element.querySelectorAll('input[type=radio]')];
    this.select.addEventListener('change', () => {
      this.sequence = this.select.value;
      this.onChange(this.sequence, this.kind);
    });
    for (const radio of this.radios) {
      radio.addEventListener('change', () => {
        if (!radio.checked) return;
        this.kind = radio.value;
        this.onChange(this.sequence, this.kind);
      });
    }
    this.show(sequence, kind);
    this.setLanguage(lang);
  }

  /** Shows a sequence and kind without calling back. */
  show(sequence, kind = this.kind) {
    this.sequence = sequence;
    this.kind = kind;
    this.select.value = sequence;
    for (const radio of this.radios) radio.checked = radio.value === kind;
  }

  /** @param {'fr'|'en'} lang */
  setLanguage(lang) {
    this.element.querySelector('.sequence-label').textContent = t('euler.sequence', lang);
    this.element.querySelector('optgroup[data-group=proper]').label = t('euler.proper', lang);
    this.element.querySelector('optgroup[data-group=tait-bryan]').label = t('euler.taitBryan', lang);
    this.element.querySelector('legend').textContent = t('euler.kind', lang);
    this.element.querySelector('[data-kind=intrinsic]').textContent = t('euler.intrinsic', lang);
    this.element.querySelector('[data-kind=extrinsic]').textContent = t('euler.extrinsic', lang);
  }
}

/**
 * Three Euler angles of one sequence and kind, in degrees: a fieldset with a legend and one AngleInput per angle
 * (data-angle="angle-1" … "angle-3"). The widget turns them into a matrix with core.matrixFromEuler. Dragging an
 * object can move the same angles (dragBy), so a drag and the sliders always describe one rotation.
 */
export class EulerAnglesInput {
  /**
   * @param {{ sequence: string, kind: 'intrinsic'|'extrinsic', angles: number[], lang: 'fr'|'en',
   *   names?: readonly {tex: string, text: string}[], onChange: (angles: number[]) => void }} options angles in
   *   degrees; names φ, θ, ψ unless a step's prose names them otherwise
   */
  constructor({ sequence, kind, angles, lang, names = PHI_THETA_PSI, onChange }) {
    this.sequence = sequence;
    this.kind = kind;
    this.names = names;
    this.angles = [...angles];
    this.onChange = onChange;
    this.lang = lang;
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

  /** Relabels the inputs for a sequence and kind (the angles stay). */
  setSequence(sequence, kind) {
    this.sequence = sequence;
    this.kind = kind;
    this.setLanguage(this.lang);
  }

  /** @param {'fr'|'en'} lang */
  setLanguage(lang) {
    this.lang = lang;
    this.legend.textContent = t('euler.angles', lang, {
      seq: this.sequence,
      kind: t(this.kind === 'intrinsic' ? 'euler.intrinsic' : 'euler.extrinsic', lang),
    });
    this.inputs.forEach((input, i) => {
      const axis = stepAxisName(this.sequence, this.kind, i);
      const name = this.names[i];
      input.setLabel(
        `${renderTex(name.tex)} — ${t('euler.angle', lang, { n: i + 1, axis: renderTex(axis.tex) })}`,
        t('euler.angleSpoken', lang, { name: name.text, axis: axis.text, n: i + 1 }),
      );
      input.setLanguage(lang);
    });
  }
}

/**
 * Builds a widget's three angle controls into `box` and returns them; `onChange(angles)` gets every new triple.
 * @param {HTMLElement} box
 * @param {{ sequence: string, kind: 'intrinsic'|'extrinsic', angles: number[], lang: 'fr'|'en',
 *   names?: readonly {tex: string, text: string}[] }} options
 * @param {(angles: number[]) => void} onChange
 * @param {{ first?: boolean }} [where] first: before what the box already holds
 */
export function mountEulerAngles(box, options, onChange, { first = false } = {}) {
  const input = new EulerAnglesInput({ ...options, onChange });
  if (first) box.prepend(input.element);
  else box.append(input.element);
  return input;
}

/**
 * Three angles in degrees, or null when `value` is not that (saved state is checked before it is trusted).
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

/** The first candidate that is one of the 12 sequences. */
export function pickSequence(...candidates) {
  return candidates.find((s) => ALL_SEQUENCES.includes(s));
}

/** The first candidate that is a kind, else 'intrinsic'. */
export function pickKind(...candidates) {
  return candidates.find((k) => k === 'intrinsic' || k === 'extrinsic') ?? 'intrinsic';
}

/** degrees folded into [-180, 180] */
const wrap = (degrees) => tenth(((((degrees + 180) % 360) + 360) % 360) - 180);
/** degrees kept in [-180, 180] (the middle angle is not wrapped, so a drag stops at its end) */
const clamp = (degrees) => tenth(Math.max(-180, Math.min(180, degrees)));
const tenth = (degrees) => Math.round(degrees * 10) / 10;
