import '../styles/site.css';
import './converter.css';
import { getStore } from '../state/store.js';
import { t } from '../i18n/i18n.js';
import { loadPageStrings } from '../i18n/strings.js';
import { applyDocumentLanguage, currentLanguage } from '../app/language.js';
import { mountSiteHeader, renderSiteFooter } from '../app/site-header.js';
import { getCore } from '../app/core.js';
import { manifest } from '../app/course-data.js';
import { readTypedNumber, refusalWords } from '../controls/number-reader/number-reader.js';
import { escapeHtml as esc } from '../lib/html.js';
import { SOURCE_NAMES, parsePasted } from './paste-parser.js';
import { rotationFromAxisAngle, rotationFromEuler, rotationFromNumbers } from './rotation-input.js';
import { orderInDoubt, otherOrder, quaternionInOrder } from './quaternion-order.js';
import { EULER_CONVENTIONS, conventionFromId, conventionId } from './euler-conventions.js';
import { allEulerReadings, fieldList, fieldNumber, readingsOf } from './readings.js';
import { librarySnippets } from './library-translator.js';
import { decodeState, encodeState } from './url-state.js';
import { mountConverterView } from './converter-view.js';
import { radToDeg } from '../controls/format/units.js';
import VERSIONS from './library-versions.json';

/**
 * The rotation converter (issue 19, docs/converter.md): paste or type a rotation in any form, read it in every other,
 * in every Euler convention and in each library's calls. The state is in the address; every number is the core's.
 */

const store = getStore();
const main = document.getElementById('main');
let lang = currentLanguage(store);
const decoded = decodeState(location.search);
let state = decoded.state;
/** What the reader typed in each field, kept while it is being edited or is refused. */
const typed = { paste: '' };
/** The field the reader is editing: the others are rewritten from the rotation, this one is left as typed. */
let editing = null;
/** The messages and notes at each field. @type {Record<string, { error?: string, notes: string[] }>} */
let feedback = {};
/** Four numbers whose order is in doubt, to show both readings. */
let doubt = null;
let core;
let view;

const header = mountSiteHeader(document.getElementById('site-header'), {
  lang,
  onLanguage: (next) => {
    store.setLanguage(next);
    lang = next;
    header.setLanguage(next);
    build();
  },
});

const FIELDS = ['quaternion', 'matrix', 'axis', 'angle', 'rotationVector', 'gibbs', 'mrp', 'euler'];

function radio(name, value, labelKey) {
  return `<label class="cv-choice"><input type="radio" name="${name}" value="${value}"${
    state[name] === value ? ' checked' : ''
  } /> ${t(labelKey, lang)}</label>`;
}

function field(id, labelKey, { multiline = false, hintKey = null, params = {} } = {}) {
  const input = multiline
    ? `<textarea id="cv-${id}" rows="3" spellcheck="false" autocomplete="off" aria-describedby="cv-${id}-msg"></textarea>`
    : `<input id="cv-${id}" type="text" inputmode="text" spellcheck="false" autocomplete="off" aria-describedby="cv-${id}-msg" />`;
  return `<div class="cv-field" data-field="${id}">
      <label for="cv-${id}">${esc(t(labelKey, lang, params))}</label>
      ${hintKey ? `<p class="cv-hint">${esc(t(hintKey, lang))}</p>` : ''}
      <div class="cv-input-row">${input}<button type="button" class="cv-copy" data-copy="cv-${id}">${t('converter.copy', lang)}</button></div>
      <div class="cv-msg" id="cv-${id}-msg" aria-live="polite"></div>
    </div>`;
}

function build() {
  applyDocumentLanguage(lang);
  document.title = `${t('converter.title', lang)} — ${manifest.course.title[lang]}`;
  const unitWord = t(`converter.unit.${state.unit}`, lang);
  const conventionOptions = EULER_CONVENTIONS.map(
    (c) =>
      `<option value="${c.id}"${c.seq === state.euler.seq && c.kind === state.euler.kind ? ' selected' : ''}>${c.seq} ${t(
        `converter.kind.${c.kind}`,
        lang,
      )}</option>`,
  ).join('');
  main.innerHTML = `
    <h1>${t('converter.title', lang)}</h1>
    <p class="cv-intro">${esc(t('converter.intro', lang))}</p>
    ${decoded.problems.length ? `<p class="cv-msg cv-error" role="alert">${esc(t('converter.badLink', lang, { names: decoded.problems.join(', ') }))}</p>` : ''}
    <section class="cv-paste" aria-labelledby="cv-paste-label">
      <div class="cv-field" data-field="paste">
        <label id="cv-paste-label" for="cv-paste">${t('converter.paste.label', lang)}</label>
        <p class="cv-hint">${esc(t('converter.paste.hint', lang))}</p>
        <textarea id="cv-paste" rows="3" spellcheck="false" autocomplete="off" aria-describedby="cv-paste-msg"></textarea>
        <div class="cv-msg" id="cv-paste-msg" aria-live="polite"></div>
      </div>
      <div class="cv-doubt" id="cv-doubt" hidden></div>
    </section>
    <section class="cv-switches" aria-label="${esc(t('converter.switches', lang))}">
      <fieldset><legend>${t('converter.order', lang)}</legend>${radio('order', 'wxyz', 'converter.order.wxyz')}${radio('order', 'xyzw', 'converter.order.xyzw')}</fieldset>
      <fieldset><legend>${t('converter.matrixOrder', lang)}</legend>${radio('matrix', 'row', 'converter.matrix.row')}${radio('matrix', 'column', 'converter.matrix.column')}</fieldset>
      <fieldset><legend>${t('converter.unit', lang)}</legend>${radio('unit', 'deg', 'converter.unit.deg')}${radio('unit', 'rad', 'converter.unit.rad')}</fieldset>
      <p class="cv-share"><button type="button" class="button" id="cv-share">${t('converter.copyLink', lang)}</button> <span id="cv-share-msg" aria-live="polite"></span></p>
    </section>
    <div class="cv-layout">
      <section class="cv-fields" aria-label="${esc(t('converter.fields', lang))}">
        ${field('quaternion', state.order === 'wxyz' ? 'converter.field.quaternionWxyz' : 'converter.field.quaternionXyzw')}
        ${field('matrix', state.matrix === 'row' ? 'converter.field.matrixRow' : 'converter.field.matrixColumn', { multiline: true, hintKey: 'converter.field.matrixHint' })}
        <div class="cv-pair">
          ${field('axis', 'converter.field.axis')}
          ${field('angle', 'converter.field.angle', { params: { unit: unitWord } })}
        </div>
        ${field('rotationVector', 'converter.field.rotationVector')}
        ${field('gibbs', 'converter.field.gibbs')}
        ${field('mrp', 'converter.field.mrp')}
        <div class="cv-field" data-field="euler-convention">
          <label for="cv-euler-convention">${t('converter.field.eulerConvention', lang)}</label>
          <select id="cv-euler-convention">${conventionOptions}</select>
        </div>
        ${field('euler', 'converter.field.euler', { params: { unit: unitWord } })}
      </section>
      <section class="cv-view-section" aria-label="${esc(t('converter.view', lang))}">
        <div class="scene-box cv-scene"></div>
        <p class="scene-hint">${esc(t('converter.viewHint', lang))}</p>
      </section>
    </div>
    <section aria-labelledby="cv-all-euler">
      <h2 id="cv-all-euler">${t('converter.allEuler', lang)}</h2>
      <p class="cv-hint">${esc(t('converter.allEulerHint', lang))}</p>
      <div class="cv-table-wrap"><table class="cv-euler-table"><thead><tr><th scope="col">${t('converter.convention', lang)}</th><th scope="col">${t('converter.angles', lang, { unit: unitWord })}</th></tr></thead><tbody id="cv-euler-rows"></tbody></table></div>
    </section>
    <section aria-labelledby="cv-libraries">
      <h2 id="cv-libraries">${t('converter.libraries', lang)}</h2>
      <p class="cv-hint">${esc(t('converter.librariesHint', lang, VERSIONS))}</p>
      <div id="cv-library-list"></div>
    </section>`;
  renderSiteFooter(document.getElementById('site-footer'), lang);
  wire();
  view?.dispose();
  view = null;
  if (core) {
    view = mountConverterView(main.querySelector('.cv-scene'), t('converter.view', lang));
    refresh();
  }
}

function wire() {
  for (const name of ['order', 'matrix', 'unit']) {
    for (const input of main.querySelectorAll(`input[name="${name}"]`)) {
      input.addEventListener('change', () => {
        state = { ...state, [name]: input.value };
        editing = null;
        const focusName = name;
        build();
        main.querySelector(`input[name="${focusName}"][value="${state[focusName]}"]`)?.focus();
      });
    }
  }
  main.querySelector('#cv-euler-convention').addEventListener('change', (event) => {
    const convention = conventionFromId(event.target.value);
    state = { ...state, euler: { seq: convention.seq, kind: convention.kind } };
    editing = null;
    refresh();
  });
  main.querySelector('#cv-paste').value = typed.paste;
  main.querySelector('#cv-paste').addEventListener('input', (event) => onInput('paste', event.target.value));
  for (const id of FIELDS) {
    const input = main.querySelector(`#cv-${id}`);
    input.addEventListener('input', () => onInput(id, input.value));
    input.addEventListener('blur', () => {
      if (editing === id && !feedback[id]?.error) {
        editing = null;
        refresh();
      }
    });
  }
  for (const button of main.querySelectorAll('.cv-copy')) {
    button.addEventListener('click', () => copy(main.querySelector(`#${button.dataset.copy}`).value, button));
  }
  main.querySelector('#cv-share').addEventListener('click', (event) => {
    copy(location.href, event.target, main.querySelector('#cv-share-msg'));
  });
}

async function copy(text, button, status = null) {
  const done = t('converter.copied', lang);
  try {
    await navigator.clipboard.writeText(text);
    if (status) status.textContent = done;
    else {
      button.textContent = done;
      // the button's own word comes back, so that a second copy is seen to happen too
      setTimeout(() => (button.textContent = t('converter.copy', lang)), 2000);
    }
  } catch {
    const where = status ?? button.closest('.cv-field')?.querySelector('.cv-msg');
    if (where) where.textContent = t('converter.copyFailed', lang);
  }
}

const reader = (unit) => (token) => readTypedNumber(token, unit);
const angleUnit = () => (state.unit === 'deg' ? 'degrees' : 'radians');

function parseError(parsed) {
  const text = t(`converter.paste.${parsed.code}`, lang, parsed.params);
  return parsed.refusal
    ? `${text} ${refusalWords({ ...parsed.refusal, text: parsed.params.text }, lang)}`
    : text;
}

function onInput(id, value) {
  typed[id] = value;
  if (!core) return; // read when the core has loaded (below)
  editing = id;
  feedback = {};
  doubt = null;
  let result;
  if (id === 'axis' || id === 'angle') {
    const axis = parsePasted(id === 'axis' ? value : main.querySelector('#cv-axis').value, reader('plain'));
    const angle = parsePasted(
      id === 'angle' ? value : main.querySelector('#cv-angle').value,
      reader(angleUnit()),
    );
    if (!axis.ok) return refuse('axis', parseError(axis));
    if (!angle.ok) return refuse('angle', parseError(angle));
    if (angle.numbers.length !== 1) return refuse('angle', t('converter.input.oneAngle', lang));
    result = rotationFromAxisAngle(core, axis.numbers, angle.numbers[0], state.unit);
  } else if (id === 'euler') {
    const parsed = parsePasted(value, reader(angleUnit()));
    if (!parsed.ok) return refuse(id, parseError(parsed));
    result = rotationFromEuler(core, state.euler.seq, state.euler.kind, parsed.numbers, state.unit);
  } else {
    const parsed = parsePasted(value, reader('plain'));
    if (!parsed.ok) return refuse(id, parseError(parsed));
    result = rotationFromNumbers(core, id, parsed, {
      quaternionOrder: state.order,
      matrixOrder: state.matrix,
    });
    if (result.ok && parsed.numbers.length === 4) {
      if (parsed.order)
        result.notes.unshift({ key: 'knownOrder', params: { order: parsed.order, source: parsed.source } });
      if (orderInDoubt(parsed.numbers, state.order, parsed.order)) doubt = parsed.numbers;
    }
  }
  if (!result.ok) return refuse(id, t(`converter.input.${result.key}`, lang, result.params ?? {}));
  feedback[id] = { notes: result.notes.map((note) => noteText(note)) };
  state = { ...state, q: result.q };
  refresh();
}

function noteText({ key, params = {} }) {
  const words = { ...params };
  for (const name of ['norm', 'orthogonality', 'determinant'])
    if (name in words) words[name] = fieldNumber(words[name]);
  if (words.translation) words.translation = fieldList(words.translation);
  if (words.order) words.order = t(`converter.order.${words.order}`, lang);
  if (words.source) words.source = SOURCE_NAMES[words.source] ?? words.source;
  return t(`converter.note.${key}`, lang, words);
}

function refuse(id, message) {
  feedback[id] = { error: message, notes: [] };
  showFeedback();
}

function showFeedback() {
  for (const id of ['paste', ...FIELDS]) {
    const box = main.querySelector(`#cv-${id}-msg`);
    const input = main.querySelector(`#cv-${id}`);
    const entry = feedback[id];
    const lines = [];
    if (entry?.error) lines.push(`<p class="cv-error">${esc(entry.error)}</p>`);
    for (const note of entry?.notes ?? []) lines.push(`<p class="cv-note">${esc(note)}</p>`);
    for (const note of edgeNotes[id] ?? []) lines.push(`<p class="cv-note cv-edge">${esc(note)}</p>`);
    box.innerHTML = lines.join('');
    if (entry?.error) input.setAttribute('aria-invalid', 'true');
    else input.removeAttribute('aria-invalid');
  }
  renderDoubt();
}

/** Notes the rotation itself calls for: a half turn (the axis has two signs), a gimbal lock. */
let edgeNotes = {};

function renderDoubt() {
  const box = main.querySelector('#cv-doubt');
  if (!doubt) {
    box.hidden = true;
    box.innerHTML = '';
    return;
  }
  const reading = (order) => {
    const q = core.quatNormalize(quaternionInOrder(doubt, order));
    const { axis, angle } = core.axisAngleFromQuat(q);
    const shown = state.unit === 'deg' ? radToDeg(angle) : angle;
    return `<div class="cv-reading" data-order="${order}">
      <h3>${t(`converter.order.${order}`, lang)}</h3>
      <p>${esc(t('converter.doubt.reading', lang, { angle: fieldNumber(shown), unit: t(`converter.unit.${state.unit}`, lang), axis: fieldList(axis) }))}</p>
      ${order === state.order ? `<p class="cv-note">${t('converter.doubt.chosen', lang)}</p>` : `<button type="button" class="button" data-use-order="${order}">${t('converter.doubt.use', lang)}</button>`}
    </div>`;
  };
  box.hidden = false;
  box.innerHTML = `<p class="cv-warning" role="status">${esc(t('converter.doubt.text', lang))}</p>
    <div class="cv-readings">${reading(state.order)}${reading(otherOrder(state.order))}</div>`;
  box.querySelector('[data-use-order]').addEventListener('click', (event) => {
    const numbers = doubt;
    state = {
      ...state,
      order: event.target.dataset.useOrder,
      q: core.quatNormalize(quaternionInOrder(numbers, event.target.dataset.useOrder)),
    };
    doubt = null;
    feedback = {};
    editing = null;
    build();
  });
}

function refresh() {
  const r = readingsOf(core, state.q, state);
  const values = {
    quaternion: r.quaternionText,
    matrix: r.matrixText,
    axis: r.axisText,
    angle: r.angleText,
    rotationVector: r.rotationVectorText,
    gibbs: r.gibbsText,
    mrp: r.mrpText,
    euler: r.eulerText,
  };
  for (const id of FIELDS) {
    if (id === editing || (editing === 'axis' && id === 'angle') || (editing === 'angle' && id === 'axis'))
      continue;
    main.querySelector(`#cv-${id}`).value = values[id];
  }
  const unit = t(`converter.unit.${state.unit}`, lang);
  edgeNotes = {};
  if (r.halfTurn) {
    edgeNotes.axis = [t('converter.edge.halfTurn', lang, { axis: r.axisText })];
    edgeNotes.gibbs = [t('converter.edge.gibbsInfinite', lang)];
  }
  if (!r.euler.locked) {
    const inUnit = (a) => (state.unit === 'deg' ? radToDeg(a) : a);
    edgeNotes.euler = [
      t('converter.edge.otherTriple', lang, { angles: fieldList(r.euler.alternative.map(inUnit)), unit }),
    ];
  }
  if (r.euler.locked) {
    edgeNotes.euler = [
      t(`converter.edge.lock.${r.euler.family.relation}`, lang, {
        seq: r.euler.seq,
        kind: t(`converter.kind.${r.euler.kind}`, lang),
      }),
      t('converter.edge.lockFamily', lang, {
        first: r.euler.family.members[0],
        second: r.euler.family.members[1],
        unit,
      }),
    ];
  }
  showFeedback();
  main.querySelector('#cv-euler-convention').value = conventionId(state.euler.seq, state.euler.kind);
  main.querySelector('#cv-euler-rows').innerHTML = allEulerReadings(core, r.matrix, state.unit)
    .map(
      (
        row,
      ) => `<tr data-convention="${row.id}"${row.seq === state.euler.seq && row.kind === state.euler.kind ? ' class="cv-current"' : ''}>
        <th scope="row">${row.seq} ${t(`converter.kind.${row.kind}`, lang)}</th>
        <td><code>${esc(row.text)}</code>${row.locked ? ` <span class="cv-lock">${t('converter.locked', lang)}</span>` : ''}</td></tr>`,
    )
    .join('');
  main.querySelector('#cv-library-list').innerHTML = librarySnippets(core, state.q, state.euler, state.unit)
    .map(
      (s, i) => `<article class="cv-library" data-library="${esc(s.library)}">
        <h3>${esc(s.library)}</h3>
        <p>${esc(t(s.noteKey, lang, { seq: state.euler.seq, kind: t(`converter.kind.${state.euler.kind}`, lang) }))}</p>
        <pre id="cv-lib-${i}" tabindex="0"><code class="language-${s.language}">${esc(s.code)}</code></pre>
        <button type="button" class="cv-copy" data-copy-code="cv-lib-${i}">${t('converter.copy', lang)}</button>
      </article>`,
    )
    .join('');
  for (const button of main.querySelectorAll('[data-copy-code]')) {
    button.addEventListener('click', () =>
      copy(main.querySelector(`#${button.dataset.copyCode}`).textContent, button),
    );
  }
  view?.show(r.matrix);
  history.replaceState(null, '', encodeState(state));
}

// The page's words first (they come with it, not with every page), then the page, then the core's numbers.
await loadPageStrings('converter');
build();
getCore().then((loaded) => {
  core = loaded;
  view = mountConverterView(main.querySelector('.cv-scene'), t('converter.view', lang));
  main.dataset.ready = 'true';
  refresh();
  // what was pasted while the core was loading
  if (typed.paste) onInput('paste', typed.paste);
});
