import { readTypedNumber, refusalWords } from '../number-reader/number-reader.js';
import { t } from '../../i18n/i18n.js';
import './matrix-input.css';

let nextId = 0;

/**
 * A 3×3 matrix the student types, entry by entry (row-major, like the core's matrices). Each entry is read by the
 * core's number reader (a decimal point or a French decimal comma, √3/2, sqrt(2)/2…); an entry it refuses is marked
 * and explained in a message under the grid, and the matrix keeps its last valid value until every entry reads
 * again. Never throws on bad text.
 */
export class MatrixInput {
  /**
   * @param {{ lang: 'fr'|'en', value: number[], onChange: (m: number[]) => void, name: string }} options
   *   value: the 9 entries shown first; name: the matrix's name for screen readers (M)
   */
  constructor({ lang, value, onChange, name }) {
    const id = `matrix-input-${++nextId}`;
    this.lang = lang;
    this.name = name;
    this.value = [...value];
    this.onChange = onChange;
    this.element = document.createElement('div');
    this.element.className = 'matrix-input';
    const rows = [0, 1, 2]
      .map(
        (r) =>
          `<tr>${[0, 1, 2]
            .map(
              (c) => `<td><input type="text" inputmode="decimal" autocomplete="off" spellcheck="false"
                data-r="${r}" data-c="${c}" aria-describedby="${id}-error"></td>`,
            )
            .join('')}</tr>`,
      )
      .join('');
    this.element.innerHTML = `
      <table class="matrix matrix-grid"><tbody>${rows}</tbody></table>
      <p class="matrix-input-error" id="${id}-error" aria-live="polite"></p>`;
    this.table = this.element.querySelector('table');
    this.fields = [...this.element.querySelectorAll('input')];
    this.error = this.element.querySelector('.matrix-input-error');
    this.fields.forEach((field) => {
      field.addEventListener('input', () => this.read());
      field.addEventListener('change', () => {
        if (this.read()) this.show(this.value);
      });
    });
    this.setLanguage(lang);
    this.show(this.value);
  }

  /** @param {'fr'|'en'} lang */
  setLanguage(lang) {
    this.lang = lang;
    this.table.setAttribute('aria-label', t('matrix.label', lang, { name: this.name }));
    this.fields.forEach((field, i) =>
      field.setAttribute(
        'aria-label',
        `${this.name} — ${t('matrix.cell', lang, { r: Math.floor(i / 3) + 1, c: (i % 3) + 1 })}`,
      ),
    );
    if (this.problems?.length) this.showProblems(this.problems);
    else
      this.fields.forEach((field) => field !== document.activeElement && (field.value = this.format(field)));
  }

  /** The entry of a field as it is shown: as typed when it was typed, else a short decimal. */
  format(field) {
    const value = this.value[3 * Number(field.dataset.r) + Number(field.dataset.c)];
    const text = Number.isInteger(value) ? String(value) : String(Number(value.toFixed(6)));
    return this.lang === 'fr' ? text.replace('.', ',') : text;
  }

  /** Shows `m` in the grid without calling back (a preset, the nearest rotation). @param {number[]} m */
  show(m) {
    this.value = [...m];
    this.problems = [];
    this.fields.forEach((field) => {
      field.value = this.format(field);
      field.removeAttribute('aria-invalid');
    });
    this.error.textContent = '';
  }

  /** @returns {boolean} whether every entry is a number (then applied) */
  read() {
    const problems = [];
    const next = this.fields.map((field, i) => {
      const reading = readTypedNumber(field.value);
      if (reading.ok) {
        field.removeAttribute('aria-invalid');
        return reading.value;
      }
      field.setAttribute('aria-invalid', 'true');
      problems.push({ i, refusal: reading });
      return this.value[i];
    });
    this.problems = problems;
    this.showProblems(problems);
    if (problems.length) return false;
    this.value = next;
    this.onChange([...next]);
    return true;
  }

  showProblems(problems) {
    this.error.textContent = problems
      .map(({ i, refusal }) =>
        t(refusal.code === 'empty' ? 'matrixInput.empty' : 'matrixInput.refused', this.lang, {
          r: Math.floor(i / 3) + 1,
          c: (i % 3) + 1,
          why: refusalWords(refusal, this.lang),
        }),
      )
      .join(' ');
  }
}
