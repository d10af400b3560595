import { formatNumber } from '../format/format.js';
import { t } from '../../i18n/i18n.js';
import { renderTex } from '../../content/tex.js';
import './matrix-view.css';

/**
 * A 3×3 matrix readout, printed row by row as the core gives it (row-major, m[3*r + c]). Optional column headers
 * (e.g. x₁ y₁ z₁, coloured like the axes) say what each column is. The numbers come from the core, as they are.
 * `size: 4` shows a 4×4 homogeneous matrix instead (16 numbers, row-major, m[4*r + c]).
 */
export class MatrixView {
  /**
   * @param {{ nameTex: string, name: string, lang: 'fr'|'en',
   *   columns?: { text: string, axis: 'x'|'y'|'z' }[], size?: 3|4 }} options nameTex: the caption in TeX,
   *   name: plain text, size: the number of rows and columns
   */
  constructor({ nameTex, name, lang, columns, size = 3 }) {
    this.name = name;
    this.size = size;
    const indices = [...Array(size).keys()];
    this.lang = lang;
    this.values = null;
    this.element = document.createElement('figure');
    this.element.className = 'matrix-view';
    const head = columns
      ? `<thead><tr>${columns.map((c) => `<th scope="col" class="axis-${c.axis}">${c.text}</th>`).join('')}</tr></thead>`
      : '';
    const rows = indices
      .map((r) => `<tr>${indices.map((c) => `<td data-r="${r}" data-c="${c}">0</td>`).join('')}</tr>`)
      .join('');
    this.element.innerHTML = `
      <figcaption class="matrix-name"></figcaption>
      <div class="matrix-body"><span class="matrix-eq" aria-hidden="true">=</span>
        <table class="matrix">${head}<tbody>${rows}</tbody></table></div>`;
    this.caption = this.element.querySelector('figcaption');
    this.table = this.element.querySelector('table');
    this.cells = [...this.element.querySelectorAll('td')];
    this.setNameTex(nameTex);
    this.setLanguage(lang);
  }

  /** @param {string} nameTex */
  setNameTex(nameTex) {
    this.caption.innerHTML = renderTex(nameTex);
  }

  /** @param {'fr'|'en'} lang */
  setLanguage(lang) {
    this.lang = lang;
    this.table.setAttribute('aria-label', t('matrix.label', lang, { name: this.name }));
    this.cells.forEach((cell, i) =>
      cell.setAttribute(
        'title',
        t('matrix.cell', lang, { r: Math.floor(i / this.size) + 1, c: (i % this.size) + 1 }),
      ),
    );
    if (this.values) this.update(this.values);
  }

  /** @param {number[]} m 9 numbers (16 for size 4), row-major */
  update(m) {
    this.values = m;
    this.table.dataset.values = JSON.stringify(m);
    this.cells.forEach((cell, i) => (cell.textContent = formatNumber(m[i], this.lang)));
  }
}
