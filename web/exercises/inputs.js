import { t } from '../i18n/i18n.js';
import { renderInline, renderTex } from '../content/markdown.js';
import { optionMarkdown, orderItemTex } from './values.js';
import { readAsWords, refusalWords } from '../controls/number-reader/number-reader.js';

/**
 * The inputs of one answer type (docs/exercises.md, "Answer types and submissions"). Boxes hold raw text: the core
 * reads it (`√2/2`, `-1/2`, `0,866`, `90°` in a box of degrees), so nothing is converted here; as the student types,
 * a line under the boxes says what the core's reader made of the box ("read as 0.7071", or why it is refused), so
 * a refusal is seen before Check, which never counts one as an attempt. Each builder returns
 *   { element, read() → submission, fill(draft), mark(field), clearMarks(), setDisabled(bool), setLanguage(lang) }
 * where `field` is the index of a box as the core counts them (-1: the choice or the order as a whole).
 */

let uid = 0;
const nextId = (prefix) => `${prefix}-${++uid}`;

function textBox(label, { onInput, wide = false } = {}) {
  const input = document.createElement('input');
  input.type = 'text';
  input.className = wide ? 'ex-box ex-box-wide' : 'ex-box';
  input.autocomplete = 'off';
  input.spellcheck = false;
  input.setAttribute('autocapitalize', 'off');
  input.setAttribute('aria-label', label);
  input.addEventListener('input', () => {
    input.removeAttribute('aria-invalid');
    onInput?.();
  });
  return input;
}

/** Boxes in a row or a grid, each with a visible letter (x, y, z / w, x, y, z / φ, θ, ψ) as its label. */
function labelledBoxes(names, { unit, onInput }) {
  const wrap = document.createElement('div');
  wrap.className = 'ex-boxes';
  const boxes = names.map((name) => {
    const label = document.createElement('label');
    label.className = 'ex-labelled';
    const tag = document.createElement('span');
    tag.className = 'ex-box-name';
    tag.innerHTML = renderTex(name.tex);
    const box = textBox('', { onInput });
    label.append(tag, box);
    if (unit) {
      const u = document.createElement('span');
      u.className = 'ex-unit';
      u.textContent = unit;
      label.append(u);
    }
    wrap.append(label);
    return box;
  });
  return { wrap, boxes };
}

function radioGroup(options, { lang, name, onInput, legendKey, optionWords }) {
  const fieldset = document.createElement('fieldset');
  fieldset.className = 'ex-choices';
  const legend = document.createElement('legend');
  fieldset.append(legend);
  const radios = options.map((option) => {
    const label = document.createElement('label');
    label.className = 'ex-choice';
    const radio = document.createElement('input');
    radio.type = 'radio';
    radio.name = name;
    radio.value = option;
    radio.addEventListener('change', () => {
      fieldset.removeAttribute('aria-invalid');
      onInput?.();
    });
    const text = document.createElement('span');
    label.append(radio, text);
    fieldset.append(label);
    return { radio, text, option };
  });
  const setLanguage = (l) => {
    legend.textContent = t(legendKey, l);
    for (const { radio, text, option } of radios) {
      const markdown = optionMarkdown(option, l, optionWords);
      text.innerHTML = renderInline(markdown, l);
      // A choice shown as a formula alone ($x$) is named in words: KaTeX's markup gives it no name of its own.
      if (/^\$[^$]+\$$/.test(markdown)) {
        const axis = /^[xyz]$/i.test(option) ? option.toLowerCase() : null;
        radio.setAttribute('aria-label', axis ? t('exercises.axisOption', l, { axis }) : option);
      } else radio.removeAttribute('aria-label');
    }
  };
  setLanguage(lang);
  return {
    fieldset,
    radios,
    value: () => radios.find((r) => r.radio.checked)?.option,
    set: (value) => radios.forEach((r) => (r.radio.checked = r.option === value)),
    setLanguage,
  };
}

/**
 * A list put in order with Move left / Move right buttons, or Alt+arrow keys on a focused item (← and ↑ move it
 * towards the start: the list reads left to right like the product it builds, and wraps on a phone).
 */
/** The angles an order item may name, as a screen reader says them. */
const ANGLE_NAMES = { phi: 'φ', theta: 'θ', psi: 'ψ' };

function orderList(items, { lang, onInput }) {
  const list = document.createElement('ol');
  list.className = 'ex-order';
  let order = [...items];
  const render = (l, focusItem) => {
    list.replaceChildren(
      ...order.map((item, i) => {
        const li = document.createElement('li');
        li.tabIndex = 0;
        li.dataset.item = item;
        li.className = 'ex-order-item';
        const label = document.createElement('span');
        label.className = 'ex-order-label';
        label.innerHTML = renderTex(orderItemTex(item));
        // Spoken: which rotation the item is, then its place ("rotation about z by φ, factor 1 of 3; …").
        const [axis, angle] = item.split(':');
        const rotation = t('exercises.orderRotation', l, {
          axis: axis.toLowerCase(),
          angle: ANGLE_NAMES[angle] ?? angle,
        });
        li.setAttribute(
          'aria-label',
          t('exercises.orderItem', l, { rotation, n: i + 1, total: order.length }),
        );
        const up = button('←', t('exercises.moveUp', l), () => move(i, -1), i === 0);
        const down = button('→', t('exercises.moveDown', l), () => move(i, 1), i === order.length - 1);
        li.append(label, up, down);
        li.addEventListener('keydown', (event) => {
          const delta = { ArrowUp: -1, ArrowLeft: -1, ArrowDown: 1, ArrowRight: 1 }[event.key];
          if (!event.altKey || !delta) return;
          event.preventDefault();
          move(i, delta);
        });
        return li;
      }),
    );
    if (focusItem) list.querySelector(`[data-item="${CSS.escape(focusItem)}"]`)?.focus();
  };
  let currentLang = lang;
  const move = (i, delta) => {
    const j = i + delta;
    if (j < 0 || j >= order.length) return;
    [order[i], order[j]] = [order[j], order[i]];
    list.removeAttribute('aria-invalid');
    render(currentLang, order[j]);
    onInput?.();
  };
  render(lang);
  return {
    list,
    value: () => [...order],
    set: (next) => {
      if (Array.isArray(next) && next.length === items.length && next.every((x) => items.includes(x)))
        order = [...next];
      render(currentLang);
    },
    setLanguage: (l) => {
      currentLang = l;
      render(l);
    },
    setDisabled: (disabled) => list.querySelectorAll('button').forEach((b) => (b.disabled = disabled)),
  };
}

function button(text, label, onClick, disabled) {
  const b = document.createElement('button');
  b.type = 'button';
  b.className = 'ex-move';
  b.textContent = text;
  b.setAttribute('aria-label', label);
  b.title = label;
  b.disabled = disabled;
  b.addEventListener('click', onClick);
  return b;
}

/** A box's visible name (TeX) and the name its spoken label uses. */
const named = (tex, label = tex) => ({ tex, label });
const AXES = [named('x'), named('y'), named('z')];
const QUATERNION = [named('w'), named('x'), named('y'), named('z')];
const EULER = [named('\\varphi', 'φ'), named('\\theta', 'θ'), named('\\psi', 'ψ')];
const ANGLE = [named('\\theta', 'θ')];
const unitText = (unit) => (unit === 'rad' ? 'rad' : unit === 'deg' ? '°' : '');

/**
 * @param {object} answer the variant's answer type (`generate(...).answer`)
 * @param {{ lang: 'fr'|'en', onInput?: () => void, optionWords?: Record<string, { fr: string, en: string }>,
 *   units?: ('plain'|'degrees'|'radians')[], readBox?: (text: string, unit: string) => object }} options
 *   onInput: called on every edit (to save the draft); optionWords: the exercise's words for its choices; units: the
 *   unit of each box (the variant's `units`); readBox: the exercise engine's reader, for the live reading
 */
export function buildInputs(answer, { lang, onInput, optionWords, units = [], readBox }) {
  const element = document.createElement('div');
  element.className = `ex-inputs ex-inputs-${answer.type}`;
  const boxes = [];
  let group = null; // a radio group: the choice
  let order = null;
  const relabel = []; // (lang) => void: every text and label, re-worded on a language switch
  const word = (el, key, params) => relabel.push((l) => (el.textContent = t(key, l, params)));

  const numbersIn = (names, unit, ariaKey) => {
    const built = labelledBoxes(names, { unit, onInput });
    built.boxes.forEach((box, i) =>
      relabel.push((l) => box.setAttribute('aria-label', t(ariaKey, l, { name: names[i].label, n: i + 1 }))),
    );
    boxes.push(...built.boxes);
    element.append(built.wrap);
  };

  switch (answer.type) {
    case 'matrix': {
      const grid = document.createElement('div');
      grid.className = 'ex-matrix';
      grid.setAttribute('role', 'group');
      relabel.push((l) => grid.setAttribute('aria-label', t('exercises.matrixInput', l)));
      for (let r = 0; r < 3; r++)
        for (let c = 0; c < 3; c++) {
          const box = textBox('', { onInput });
          relabel.push((l) => box.setAttribute('aria-label', t('exercises.cell', l, { r: r + 1, c: c + 1 })));
          boxes.push(box);
          grid.append(box);
        }
      element.append(grid);
      break;
    }
    case 'vector':
      numbersIn(AXES, '', 'exercises.component');
      break;
    case 'quaternion':
      numbersIn(QUATERNION, '', 'exercises.component');
      break;
    case 'number':
      // With a unit the number is an angle (the statement says which unit); without one, a plain value.
      if (answer.unit) numbersIn(ANGLE, unitText(answer.unit), 'exercises.angleBox');
      else numbersIn([named('x')], '', 'exercises.component');
      break;
    case 'axis-angle':
      // The axis (any length: the core judges the rotation it builds) and the angle in the statement's unit.
      numbersIn(AXES, '', 'exercises.component');
      numbersIn(ANGLE, unitText(answer.unit ?? 'deg'), 'exercises.angleBox');
      break;
    case 'principal-rotation':
      group = radioGroup(answer.options, {
        lang,
        name: nextId('axis'),
        onInput,
        legendKey: 'exercises.whichAxis',
        optionWords,
      });
      element.append(group.fieldset);
      numbersIn(ANGLE, unitText(answer.unit ?? 'deg'), 'exercises.angleBox');
      break;
    case 'euler': {
      if (answer.chooseSequence) {
        const label = document.createElement('label');
        label.className = 'ex-sequence';
        const text = document.createElement('span');
        word(text, 'exercises.sequence');
        const select = document.createElement('select');
        select.className = 'ex-select';
        const blank = document.createElement('option');
        blank.value = '';
        word(blank, 'exercises.chooseSequence');
        select.append(blank);
        for (const option of answer.options) {
          const o = document.createElement('option');
          o.value = option;
          o.textContent = option;
          select.append(o);
        }
        select.addEventListener('change', () => {
          select.removeAttribute('aria-invalid');
          onInput?.();
        });
        label.append(text, select);
        element.append(label);
        group = { select, value: () => select.value || undefined, set: (v) => (select.value = v ?? '') };
      }
      numbersIn(EULER, unitText(answer.unit ?? 'deg'), 'exercises.angleBox');
      break;
    }
    case 'choice':
      group = radioGroup(answer.options, {
        lang,
        name: nextId('choice'),
        onInput,
        legendKey: 'exercises.chooseOne',
        optionWords,
      });
      element.append(group.fieldset);
      break;
    case 'order':
      order = orderList(answer.items, { lang, onInput });
      element.append(order.list);
      break;
    default: {
      const p = document.createElement('p');
      word(p, 'exercises.unknownType', { type: answer.type });
      element.append(p);
    }
  }

  // The live reading of the box being edited (one line for all the boxes: a 3×3 grid stays a grid).
  const reading = document.createElement('p');
  reading.className = 'ex-reading';
  reading.id = nextId('ex-reading');
  reading.setAttribute('aria-live', 'polite');
  let readingBox = -1;
  let currentLang = lang;
  const showReading = () => {
    const box = boxes[readingBox];
    const text = box?.value ?? '';
    reading.replaceChildren();
    reading.dataset.state = '';
    if (!box || !readBox || text.trim() === '') return;
    const unit = units[readingBox] ?? 'plain';
    const result = readBox(text, unit);
    const where = boxes.length > 1 ? `${box.getAttribute('aria-label')} — ` : '';
    reading.dataset.state = result.ok ? 'read' : 'refused';
    reading.textContent =
      where +
      (result.ok
        ? readAsWords(result.value, currentLang, unit)
        : refusalWords({ ...result, text: text.trim() }, currentLang));
  };
  if (boxes.length && readBox) {
    element.append(reading);
    boxes.forEach((box, i) => {
      box.setAttribute('aria-describedby', reading.id);
      const follow = () => {
        readingBox = i;
        showReading();
      };
      box.addEventListener('input', follow);
      box.addEventListener('focus', follow);
    });
  }

  for (const apply of relabel) apply(lang);

  const invalidTarget = () => group?.fieldset ?? group?.select ?? order?.list ?? null;

  return {
    element,
    /** @returns {{ fields: string[], choice?: string, order?: string[] }} the raw submission */
    read() {
      const submission = { fields: boxes.map((b) => b.value) };
      if (group) {
        const choice = group.value();
        if (choice !== undefined) submission.choice = choice;
      }
      if (order) submission.order = order.value();
      return submission;
    },
    /** @param {{ fields?: string[], choice?: string, order?: string[] } | undefined} draft */
    fill(draft) {
      boxes.forEach((b, i) => (b.value = draft?.fields?.[i] ?? ''));
      group?.set(draft?.choice);
      if (order && draft?.order) order.set(draft.order);
    },
    /** @param {number} field @returns {string|null} the name of a box as its label reads (row 1, column 2…) */
    fieldLabel(field) {
      return boxes.length > 1 ? (boxes[field]?.getAttribute('aria-label') ?? null) : null;
    },
    /** Highlights the box the core found at fault (or the choice / order when `field` < 0) and focuses it. */
    mark(field) {
      const target = field >= 0 ? boxes[field] : (invalidTarget() ?? boxes[0]);
      if (!target) return;
      target.setAttribute('aria-invalid', 'true');
      (target.matches('fieldset') ? target.querySelector('input') : target)?.focus?.();
    },
    clearMarks() {
      element.querySelectorAll('[aria-invalid]').forEach((el) => el.removeAttribute('aria-invalid'));
    },
    setDisabled(disabled) {
      boxes.forEach((b) => (b.disabled = disabled));
      group?.radios?.forEach((r) => (r.radio.disabled = disabled));
      if (group?.select) group.select.disabled = disabled;
      order?.setDisabled(disabled);
    },
    setLanguage(l) {
      currentLang = l;
      for (const apply of relabel) apply(l);
      group?.setLanguage?.(l);
      order?.setLanguage(l);
      showReading();
    },
  };
}
