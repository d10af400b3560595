import { t } from '../../i18n/i18n.js';
import { readTypedNumber, refusalWords } from '../number-reader/number-reader.js';
import { formatNumber } from '../format/format.js';
import './angle-input.css';

let nextId = 0;

/**
 * The messages of an angle field (keys of the UI strings); a field of another quantity passes its own. Any other
 * refusal of the number reader is worded by the reader (web/controls/number-reader/strings.js).
 */
const ANGLE_MESSAGES = {
  empty: 'angle.empty',
  range: 'angle.range',
  unit: 'angle.degrees',
};

/**
 * A labelled angle control: a slider and a numeric field bound together, in degrees. Keyboard: the slider moves by
 * 1° with the arrow keys (10° with Page Up/Down); the field takes any value in range, applied as it is typed. A value
 * that is not a number shows a message under the field and changes nothing.
 */
export class AngleInput {
  /**
   * @param {{ labelHtml: string, labelText?: string, lang: 'fr'|'en', value?: number, min?: number, max?: number,
   *   onChange: (degrees: number) => void, name?: string, step?: number, digits?: number, unit?: string,
   *   messages?: { empty: string, range: string, unit: string },
   *   spoken?: (lang: 'fr'|'en') => string }} options labelHtml may hold KaTeX, labelText is the same label as plain
   *   text; spoken is what a screen reader says the control sets, in words ("angle θx about x"), labelText if not
   *   given (the slider and the field are named "<spoken>, degrees", issue 12); value, min, max in
   *   degrees. The last four make the same control serve another quantity (a coordinate): the slider's step, the
   *   decimals shown for a non-integer value, the unit after the field ('' for none, which also reads the field as a
   *   plain number) and the keys of its messages.
   */
  constructor({
    labelHtml,
    labelText = '',
    lang,
    value = 0,
    min = -180,
    max = 180,
    onChange,
    name = '',
    step = 1,
    digits = 1,
    unit = '°',
    messages = ANGLE_MESSAGES,
    spoken = null,
  }) {
    const id = `angle-${++nextId}`;
    this.digits = digits;
    this.unit = unit;
    this.spoken = spoken;
    this.messages = messages;
    // The core's reader: in degrees a trailing ° is accepted (and π refused); otherwise a plain number.
    this.readUnit = unit === '°' ? 'degrees' : 'plain';
    this.lang = lang;
    this.min = min;
    this.max = max;
    this.onChange = onChange;
    this.value = value;

    this.element = document.createElement('div');
    this.element.className = 'angle-input';
    if (name) this.element.dataset.angle = name;
    this.element.innerHTML = `
      <label class="angle-label" for="${id}-range" id="${id}-label"></label>
      <div class="angle-controls">
        <input type="range" id="${id}-range" min="${min}" max="${max}" step="${step}">
        <span class="angle-number">
          <input type="text" inputmode="decimal" id="${id}-number" autocomplete="off" spellcheck="false"
            aria-describedby="${id}-error">
          <span class="angle-unit" aria-hidden="true">${unit}</span>
        </span>
      </div>
      <p class="angle-error" id="${id}-error" aria-live="polite"></p>`;
    this.label = this.element.querySelector('label');
    this.range = this.element.querySelector('input[type=range]');
    this.number = this.element.querySelector('input[type=text]');
    this.error = this.element.querySelector('.angle-error');
    this.setLabel(labelHtml, labelText);
    this.setLanguage(lang);
    this.show(value);

    this.range.addEventListener('input', () => this.commit(Number(this.range.value), 'range'));
    this.number.addEventListener('input', () => this.readNumber());
    this.number.addEventListener('change', () => {
      if (this.readNumber()) this.number.value = this.format(this.value);
    });
  }

  /** @param {string} labelHtml @param {string} labelText */
  setLabel(labelHtml, labelText) {
    this.label.innerHTML = labelHtml;
    this.labelText = labelText;
  }

  /** @param {'fr'|'en'} lang */
  setLanguage(lang) {
    this.lang = lang;
    const name = this.spoken?.(lang) ?? this.labelText;
    const unitWord = t(this.messages.unit, lang);
    // The slider's name says what it sets and in what unit; its value is spoken with the unit (valueText).
    this.range.setAttribute('aria-label', this.unit ? `${name}, ${unitWord}` : name);
    this.number.setAttribute('aria-label', `${name} (${unitWord})`);
    this.range.setAttribute('aria-valuetext', this.valueText(this.value));
    if (!this.error.hidden && this.refusal) this.showError(this.refusal);
    this.number.value = this.format(this.value);
  }

  /** The slider's value as spoken: "30 degrés", "-12.5 degrees"; a plain number for a unitless quantity. */
  valueText(value) {
    const number = this.format(value);
    return this.unit === '°' ? t('angle.valueText', this.lang, { value: number }) : number;
  }

  format(degrees) {
    return formatNumber(degrees, this.lang, Number.isInteger(degrees) ? 0 : this.digits).replace('−', '-');
  }

  /** @returns {boolean} whether the field held a valid angle (then applied) */
  readNumber() {
    const reading = readTypedNumber(this.number.value, this.readUnit);
    if (!reading.ok) {
      this.showError(reading);
      return false;
    }
    if (reading.value < this.min || reading.value > this.max) {
      this.showError({ code: 'range' });
      return false;
    }
    this.clearError();
    this.commit(reading.value, 'number');
    return true;
  }

  /** @param {{ code: string, fragment?: string, text?: string }} refusal the reader's, or { code: 'range' } */
  showError(refusal) {
    this.refusal = refusal;
    this.error.dataset.reason = refusal.code;
    this.error.textContent =
      refusal.code === 'range' || refusal.code === 'empty'
        ? t(this.messages[refusal.code], this.lang, { min: this.min, max: this.max })
        : refusalWords(refusal, this.lang);
    this.error.hidden = false;
    this.number.setAttribute('aria-invalid', 'true');
  }

  clearError() {
    this.refusal = null;
    this.error.textContent = '';
    this.error.hidden = true;
    delete this.error.dataset.reason;
    this.number.removeAttribute('aria-invalid');
  }

  /** Shows `degrees` in both fields without calling back. @param {number} degrees */
  show(degrees) {
    this.value = degrees;
    this.range.value = String(degrees);
    this.range.setAttribute('aria-valuetext', this.valueText(degrees));
    if (document.activeElement !== this.number) this.number.value = this.format(degrees);
    this.clearError();
  }

  commit(degrees, from) {
    this.value = degrees;
    if (from !== 'range') this.range.value = String(degrees);
    if (from !== 'number') this.number.value = this.format(degrees);
    this.range.setAttribute('aria-valuetext', this.valueText(degrees));
    if (from !== 'number') this.clearError();
    this.onChange(degrees);
  }
}
