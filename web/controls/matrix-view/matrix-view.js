import { formatNumber } from '../format/format.js';
import { t } from '../../i18n/i18n.js';
import { renderTex } from '../../content/tex.js';
import './matrix-view.css';

/**
 * A 3×3 matrix readout, printed row by row as the core gives it (row-major, m[3*r + c]). Optional column headers
 * (e.g. x₁ y₁ z₁, coloured like the axes) say what each column is. The numbers come from the core, as they are.
 */
export class MatrixView {
  /**
   * @param {{ nameTex: string, name: string, lang: 'fr'|'en',
   *   columns?: { text: string, axis: 'x'|'y'|'z' }[] }} options nameTex: the caption in TeX, name: plain text
   */
  constructor({ nameTex, name, lang, columns }) {
    this.name = name;
    this.lang = lang;
    this.values = null;
    this.element = document.createElement('figure');
    this.element.className = 'matrix-view';
    const head = columns
      ? `<thead><tr>${columns.map((c) => `<th scope="col" class="axis-${c.axis}">${c.text}</th>`).join('')}</tr></thead>`
      : '';
    const rows = [0, 1, 2]
      .map((r) => `<tr>${[0, 1, 2].map((c) => `<td data-r="${r}" data-c="${c}">0</td>`).join('')}</tr>`)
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
      cell.setAttribute('title', t('matrix.cell', lang, { r: Math.floor(i / 3) + 1, c: (i % 3) + 1 })),
    );
    if (this.values) this.update(this.values);
  }

  /** @param {number[]} m 9 numbers, row-major */
  update(m) {
    this.values = m;
    this.table.dataset.values = JSON.stringify(m);
    this.cells.forEach((cell, i) => (cell.textContent = formatNumber(m[i], this.lang)));
  }
}
