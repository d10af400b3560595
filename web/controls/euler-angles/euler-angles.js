import { t } from '../../i18n/i18n.js';
import { renderTex } from '../../content/markdown.js';
import { EulerAnglesInput } from './euler-angles-input.js';
import { formatNumber } from '../format/format.js';
import { radToDeg } from '../format/units.js';
import './euler-angles.css';

/**
 * Controls shared by the Euler-angle widgets: a sequence picker (the 12 sequences, intrinsic or extrinsic), three
 * labelled angle inputs whose labels follow the sequence and the kind, and the formatting of angle triples.
 * Angles here are degrees (the UI's unit); widgets convert with units.js before calling the core.
 */

export const PROPER_SEQUENCES = ['XYX', 'XZX', 'YXY', 'YZY', 'ZXZ', 'ZYZ'];
export const TAIT_BRYAN_SEQUENCES = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'];
export const ALL_SEQUENCES = [...PROPER_SEQUENCES, ...TAIT_BRYAN_SEQUENCES];

/** The lecture's names of the three angles, as TeX and as plain text. */
export const PHI_THETA_PSI = [
  { tex: '\\varphi', text: 'φ' },
  { tex: '\\theta', text: 'θ' },
  { tex: '\\psi', text: 'ψ' },
];
export const ABC = [
  { tex: 'a', text: 'a' },
  { tex: 'b', text: 'b' },
  { tex: 'c', text: 'c' },
];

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
 * The Euler-angle fieldset of the kit (euler-input.js: three AngleInputs, data-angle angle-1 … angle-3) made to
 * follow a sequence and a kind that the student can change, and to name the angles as the lesson does (φ, θ, ψ;
 * a, b, c): "φ — angle 1 about z", "θ — angle 2 about y′"…
 */
export class AngleTriple extends EulerAnglesInput {
  /**
   * @param {{ lang: 'fr'|'en', values: number[], names?: {tex: string, text: string}[], sequence?: string,
   *   kind?: 'intrinsic'|'extrinsic', onChange: (values: number[]) => void }} options values in degrees
   */
  constructor({ lang, values, names = PHI_THETA_PSI, sequence = 'ZYZ', kind = 'intrinsic', onChange }) {
    super({ sequence, kind, angles: values, lang, onChange });
    this.names = names;
    this.setLanguage(lang);
  }

  /** @returns {number[]} degrees */
  get values() {
    return this.value;
  }

  /** Relabels the inputs for a sequence and kind. */
  setSequence(sequence, kind) {
    this.sequence = sequence;
    this.kind = kind;
    this.setLanguage(this.lang);
  }

  /** @param {'fr'|'en'} lang */
  setLanguage(lang) {
    this.lang = lang;
    const names = this.names ?? PHI_THETA_PSI; // the base constructor calls this before `names` is set
    this.legend.textContent = t('euler.angles', lang, {
      seq: this.sequence,
      kind: t(this.kind === 'intrinsic' ? 'euler.intrinsic' : 'euler.extrinsic', lang),
    });
    this.inputs.forEach((input, i) => {
      const axis = stepAxisName(this.sequence, this.kind, i);
      input.setLabel(
        `${renderTex(names[i].tex)} — ${t('euler.angle', lang, { n: i + 1, axis: renderTex(axis.tex) })}`,
        `${names[i].text} — ${t('euler.angle', lang, { n: i + 1, axis: axis.text })}`,
      );
      input.setLanguage(lang);
    });
  }
}

/** The first candidate that is one of the 12 sequences. */
export function pickSequence(...candidates) {
  return candidates.find((s) => ALL_SEQUENCES.includes(s));
}

/** The first candidate that is a kind, else 'intrinsic'. */
export function pickKind(...candidates) {
  return candidates.find((k) => k === 'intrinsic' || k === 'extrinsic') ?? 'intrinsic';
}
