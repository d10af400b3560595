import { makeCoordinateInput } from '../coordinate-input/coordinate-input.js';
import { renderTex } from '../../content/tex.js';
import { t } from '../../i18n/i18n.js';
import './axis-input.css';

const NAMES = ['x', 'y', 'z'];

/**
 * An axis of rotation typed as three coordinates (any non-zero vector: the core normalizes it, and the widget shows
 * the unit axis it used). The zero vector is no axis: it gets a message and changes nothing, the last good axis
 * stays in force until the fields hold a non-zero vector again.
 * @param {{ lang: 'fr'|'en', value: number[], name?: string, index?: string, onChange: (axis: number[]) => void }}
 *   options name: prefix of the fields' data-angle names (`${name}-x` …); index: the axis' index (u₁, u₂), if any
 */
export function makeAxisInput({ lang, value, name = 'axis', index = '', onChange }) {
  let axis = [...value]; // the axis in force: the last non-zero one
  let typed = [...value]; // what the fields hold, zero included
  const element = document.createElement('fieldset');
  element.className = 'axis-input';
  element.dataset.axis = name;
  element.innerHTML = `<legend></legend><div class="axis-input-fields"></div><p class="axis-input-error" hidden></p>`;
  const legend = element.querySelector('legend');
  const error = element.querySelector('.axis-input-error');
  let language = lang;
  const inputs = NAMES.map((c, i) =>
    makeCoordinateInput({
      labelHtml: renderTex(`u_{${index}${c}}`),
      labelText: `u${index}${c}`,
      spoken: (l) => t('axisInput.coordinateSpoken', l, { component: c, index }),
      lang,
      value: axis[i],
      name: `${name}-${c}`,
      onChange: (x) => {
        typed = typed.map((old, j) => (j === i ? x : old));
        if (typed.every((component) => component === 0)) {
          error.textContent = t('axisInput.zero', language);
          error.hidden = false;
          return;
        }
        error.hidden = true;
        axis = [...typed];
        onChange([...axis]);
      },
    }),
  );
  element.querySelector('.axis-input-fields').append(...inputs.map((input) => input.element));
  return {
    element,
    get value() {
      return [...axis];
    },
    /** Shows `next` without calling back. @param {number[]} next */
    show(next) {
      axis = [...next];
      typed = [...next];
      inputs.forEach((input, i) => input.show(axis[i]));
      error.hidden = true;
    },
    /** @param {'fr'|'en'} next */
    setLanguage(next) {
      language = next;
      legend.innerHTML = `${t('axisInput.legend', next)} ${renderTex(index ? `\\mathbf{u}_{${index}}` : '\\mathbf{u}')}`;
      inputs.forEach((input) => input.setLanguage(next));
      if (!error.hidden) error.textContent = t('axisInput.zero', next);
    },
  };
}
