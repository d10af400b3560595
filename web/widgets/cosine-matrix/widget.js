import { Group } from 'three';
import { makeFramePair } from '../../scene/frame-pair.js';
import { makeArrow } from '../../scene/arrow.js';
import { makeAngleArc, disposeObject } from '../../scene/angle-arc.js';
import { angleBetween } from '../../scene/angle-between.js';
import { setObjectRotation } from '../../scene/adapter.js';
import { AXIS_COLORS } from '../../scene/colors.js';
import { mountFrameSetting } from '../../controls/frame-turn/frame-setting.js';
import { MatrixView } from '../../controls/matrix-view/matrix-view.js';
import { radToDeg } from '../../controls/format/units.js';
import { formatNumber } from '../../controls/format/format.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { t } from '../../i18n/i18n.js';
import { frameAxisNames } from '../../controls/format/format-vector.js';
import './cosine-matrix.css';

const AXES = ['x', 'y', 'z'];
const UNIT = [
  [1, 0, 0],
  [0, 1, 0],
  [0, 0, 1],
];

/**
 * The cosine form of ⁰R₁: entry (r, c) = e⁰_r · e¹_c = cos(e⁰_r, e¹_c) (conventions claim 7: the COLUMNS are frame
 * 1's axes in frame 0, so row r pairs with axis r of frame 0, column c with axis c of frame 1). The student sets the
 * rotation by elementary turns about frame 0's axes (web/controls/frame-turn; or, with control 'euler', three Euler
 * angles); hovering, clicking or focusing an entry (Tab, then the arrow keys) lights up
 * the two axes and draws the angle between them, read by the core (angleBetween), next to the entry.
 *
 * Props and their defaults: props.js. Saved: { angles | axis, angleDeg, kept, entry: [r, c] } (entry from 0).
 */
export function mount(host, { core, props, lang, saved, save }) {
  const { axisLetters: letters } = props;
  const { names0, names1 } = frameAxisNames(letters);
  let selected = validEntry(saved?.entry) ?? props.entry.map((n) => n - 1);
  let language = lang;
  let R = null;

  const shell = widgetShell(host, {
    name: 'cosine-matrix',
    title: 'cosine.title',
    sceneLabel: 'cosine.scene',
    camera: [2.5, 1.2, 2.9],
    layout: `
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <div class="controls-readout">
      <div class="angles-box"></div>
      <div class="readout-column">
        <div class="readout"></div>
        <p class="readout-note" data-readout="how"></p>
        <p class="cosine-readout" data-readout="cosine" aria-live="polite"></p>
        <p class="readout-note" data-readout="rows"></p>
      </div>
    </div>`,
  });
  const how = host.querySelector('[data-readout="how"]');
  const cosine = host.querySelector('[data-readout="cosine"]');
  const rowsNote = host.querySelector('[data-readout="rows"]');

  const { view } = shell;
  const { frame0, frame1 } = makeFramePair({ letters, body: false });
  const highlight = new Group(); // the two chosen axes and their angle
  view.scene.add(frame0, frame1, highlight);

  const matrix = new MatrixView({
    nameTex: '{}^{0}R_{1}',
    name: '⁰R₁',
    lang,
    columns: AXES.map((axis, i) => ({ text: names1[i], axis })),
  });
  host.querySelector('.readout').append(matrix.element);
  matrix.element.classList.add('cosine-entries');
  matrix.cells.forEach((cell, i) => {
    const entry = [Math.floor(i / 3), i % 3];
    cell.tabIndex = i === 3 * selected[0] + selected[1] ? 0 : -1; // one Tab stop; arrows move inside
    cell.addEventListener('mouseenter', () => choose(entry));
    cell.addEventListener('focus', () => choose(entry));
    cell.addEventListener('click', () => choose(entry));
    cell.addEventListener('keydown', (event) => {
      const step = { ArrowUp: [-1, 0], ArrowDown: [1, 0], ArrowLeft: [0, -1], ArrowRight: [0, 1] }[event.key];
      if (!step) return;
      event.preventDefault();
      const r = (entry[0] + step[0] + 3) % 3;
      const c = (entry[1] + step[1] + 3) % 3;
      matrix.cells[3 * r + c].focus();
    });
  });

  const frame = mountFrameSetting(host.querySelector('.angles-box'), {
    core,
    lang,
    letters,
    props,
    saved,
    onChange: () => update(),
  });
  /** what the student set, saved: the turns, or the Euler angles */
  const setting = () => frame.state();

  function choose(entry) {
    if (entry[0] === selected[0] && entry[1] === selected[1]) return;
    selected = entry;
    showEntry();
    save({ ...setting(), entry: [...selected] });
  }

  function update() {
    R = frame.matrix();
    matrix.setNameTex(frame.nameTex());
    setObjectRotation(frame1, R);
    matrix.update(R);
    showEntry();
    save({ ...setting(), entry: [...selected] });
  }

  /** Lights up axis r of frame 0 and axis c of frame 1 and draws their angle, whose cosine is the entry. */
  function showEntry() {
    const [r, c] = selected;
    matrix.cells.forEach((cell, i) => {
      const on = i === 3 * r + c;
      cell.classList.toggle('selected', on);
      cell.tabIndex = on ? 0 : -1;
    });
    const a = UNIT[r]; // e⁰_r in frame 0
    const b = core.matApply(R, UNIT[c]); // e¹_c in frame 0: column c of ⁰R₁
    const entry = R[3 * r + c];
    const { angle, axis } = angleBetween(core, a, b, UNIT[(r + 1) % 3]);
    const degrees = radToDeg(angle);

    for (const child of [...highlight.children]) {
      highlight.remove(child);
      disposeObject(child);
    }
    const arrow0 = makeArrow(a, { length: 1.25, radius: 0.04, color: AXIS_COLORS[AXES[r]] });
    const arrow1 = makeArrow(b, { length: 1, radius: 0.05, color: AXIS_COLORS[AXES[c]] });
    const arc = makeAngleArc((theta) => core.matrixFromAxisAngle(axis, theta), core.matApply, {
      from: a,
      angle,
      radius: 0.8,
      label: `${formatNumber(degrees, language, 1)}°`,
    });
    highlight.add(arrow0, arrow1, arc);

    cosine.dataset.entry = JSON.stringify({ r, c, value: entry, degrees });
    cosine.textContent = t('cosine.entry', language, {
      r: r + 1,
      c: c + 1,
      a: names0[r],
      b: names1[c],
      angle: formatNumber(degrees, language, 1),
      value: formatNumber(entry, language),
    });
    rowsNote.textContent = t('cosine.rows', language, {
      r: r + 1,
      a: names0[r],
      c: c + 1,
      b: names1[c],
    });
    view.requestRender();
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    how.textContent = t('cosine.how', next);
    frame.setLanguage(next);
    matrix.setLanguage(next);
    update();
  }

  setLanguage(language);
  return { setLanguage, destroy: shell.destroy };
}

function validEntry(value) {
  return Array.isArray(value) &&
    value.length === 2 &&
    value.every((n) => Number.isInteger(n) && n >= 0 && n < 3)
    ? [...value]
    : null;
}
