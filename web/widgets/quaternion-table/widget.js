import { makeFrameAxes } from '../../scene/frame-axes.js';
import { makeAsymmetricBody } from '../../scene/body.js';
import { setObjectRotation } from '../../scene/adapter.js';
import { AngleInput } from '../../controls/angle-input/angle-input.js';
import { Prediction } from '../../controls/prediction/prediction.js';
import { StepGoal } from '../../controls/step-goal/step-goal.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { degToRad, radToDeg } from '../../controls/format/units.js';
import { formatNumber } from '../../controls/format/format.js';
import { formatVector } from '../../controls/format/format-vector.js';
import { renderTex } from '../../content/tex.js';
import { t } from '../../i18n/i18n.js';
import './quaternion-table.css';

/** the units, as quaternions [w, x, y, z] */
const UNITS = { 1: [1, 0, 0, 0], i: [0, 1, 0, 0], j: [0, 0, 1, 0], k: [0, 0, 0, 1] };
const NAMES = Object.keys(UNITS);
/** what a cell may hold: ± a unit */
const ANSWERS = NAMES.flatMap((name) => [name, `-${name}`]);
/** the plane view: its half width in plane units, and its size in SVG units */
const PLANE_EXTENT = 2.6;
const PLANE_SIZE = 200;
const ARC_SAMPLES = 24;

const signedQuat = (answer) => {
  const negative = answer.startsWith('-');
  return UNITS[negative ? answer.slice(1) : answer].map((c) => (negative ? -c : c));
};
/** the name ±u of a quaternion that is ± a unit (a product of two units always is) */
const nameOf = (q) => {
  const index = q.findIndex((c) => Math.abs(c) > 0.5);
  return `${q[index] < 0 ? '−' : ''}${NAMES[index]}`;
};
const spoken = (answer) => answer.replace('-', '−');

/**
 * The step from complex numbers to quaternions. The plane: z = a + b i turned by e^(iθ) = cos θ + i sin θ, which is
 * the quaternion [cos θ, (sin θ, 0, 0)] (`core.quatFromAxisAngle` about x by 2θ); the product is the core's
 * (`core.quatMultiply`): the complex numbers are the quaternions w + x i. Then Hamilton's table: the student picks
 * ±1, ±i, ±j, ±k for each cell a b, checked against `core.quatMultiply`; the body shows the rotation of the unit or
 * product chosen (`core.matrixFromQuat`, `core.axisAngleFromQuat`: i is the half turn about x). The student first
 * says what j i is; the answer and its rotation stay hidden until then.
 * Props and their defaults: props.js. Saved: { angleDeg, cells, done }.
 */
export function mount(host, { core, props, lang, saved, save }) {
  let done = saved?.done === true;
  let angleDeg = props.angleDeg;
  /** @type {Record<string, string>} cell 'a·b' → the student's answer */
  const cells = {};
  for (const [key, value] of Object.entries(saved?.cells ?? {}))
    if (ANSWERS.includes(value) && /^[1ijk]·[1ijk]$/.test(key)) cells[key] = value;
  let shown = 'i';
  let language = lang;

  const header = (name) => `<th scope="col">${name}</th>`;
  const shell = widgetShell(host, {
    name: 'quaternion-table',
    title: 'quaternionTable.title',
    hint: 'quaternionTable.hint',
    sceneLabel: 'quaternionTable.scene',
    layout: `
    <div class="goal-box"></div>
    <div class="qtable-views">
      <figure class="qtable-plane">
        <svg class="qtable-svg" viewBox="${-PLANE_SIZE / 2} ${-PLANE_SIZE / 2} ${PLANE_SIZE} ${PLANE_SIZE}" role="img">
          <title data-label="plane"></title>
          <line class="qtable-axis" x1="${-PLANE_SIZE / 2}" y1="0" x2="${PLANE_SIZE / 2}" y2="0"></line>
          <line class="qtable-axis" x1="0" y1="${-PLANE_SIZE / 2}" x2="0" y2="${PLANE_SIZE / 2}"></line>
          <text class="qtable-axis-label" x="${PLANE_SIZE / 2 - 14}" y="-6">1</text>
          <text class="qtable-axis-label" x="6" y="${-PLANE_SIZE / 2 + 14}">i</text>
          <polyline class="qtable-arc" points=""></polyline>
          <line class="qtable-z" x1="0" y1="0" x2="0" y2="0"></line>
          <line class="qtable-image" x1="0" y1="0" x2="0" y2="0"></line>
          <circle class="qtable-z-point" r="4"></circle>
          <circle class="qtable-image-point" r="4"></circle>
        </svg>
        <figcaption data-label="planeHeading"></figcaption>
      </figure>
      <div class="qtable-body"><div class="scene-box"></div></div>
    </div>
    <p class="scene-hint"></p>
    <div class="qtable-angle"></div>
    <p class="readout-formula" data-readout="complex"></p>
    <p class="qtable-show"><span data-label="show"></span>${NAMES.map(
      (name) => `<button type="button" data-show="${name}">${name}</button>`,
    ).join('')}</p>
    <p class="readout-line" data-readout="rotation"></p>
    <p class="qtable-heading" data-label="tableHeading"></p>
    <table class="qtable-table">
      <thead><tr><th scope="col">a \\ b</th>${NAMES.map(header).join('')}</tr></thead>
      <tbody>${NAMES.map(
        (a) =>
          `<tr><th scope="row">${a}</th>${NAMES.map(
            (b) =>
              `<td><select data-cell="${a}·${b}"><option value="">?</option>${ANSWERS.map(
                (answer) => `<option value="${answer}">${spoken(answer)}</option>`,
              ).join('')}</select></td>`,
          ).join('')}</tr>`,
      ).join('')}</tbody>
    </table>
    <p class="readout-line" data-readout="progress"></p>
    <div class="prediction-box"></div>
    <div class="qtable-ji" data-reveal="hidden"><p class="readout-line" data-readout="ji"></p></div>`,
  });
  const readout = (name) => shell.$(`[data-readout="${name}"]`);
  const revealBox = shell.$('.qtable-ji');
  const svg = {
    arc: shell.$('.qtable-arc'),
    z: shell.$('.qtable-z'),
    image: shell.$('.qtable-image'),
    zPoint: shell.$('.qtable-z-point'),
    imagePoint: shell.$('.qtable-image-point'),
  };

  const { view } = shell;
  const body = makeAsymmetricBody();
  view.scene.add(makeFrameAxes({ labelHeight: 0.18, opacity: 0.45 }), body);

  const angleInput = new AngleInput({
    labelHtml: renderTex('\\theta'),
    labelText: 'θ',
    lang,
    value: angleDeg,
    name: 'theta',
    onChange: (value) => {
      angleDeg = value;
      update();
    },
  });
  shell.$('.qtable-angle').append(angleInput.element);

  for (const select of shell.$$('select[data-cell]')) {
    select.value = cells[select.dataset.cell] ?? '';
    select.addEventListener('change', () => {
      if (select.value) cells[select.dataset.cell] = select.value;
      else delete cells[select.dataset.cell];
      shown = select.dataset.cell;
      update();
    });
  }
  for (const button of shell.$$('[data-show]'))
    button.addEventListener('click', () => {
      shown = button.dataset.show;
      update();
    });

  const prediction = new Prediction({
    lang,
    name: 'j-times-i',
    question: 'quaternionTable.question',
    choices: ['k', '-k', '1', '-1'].map((value) => ({ value, label: () => spoken(value) })),
    onCommit: () => {
      shown = 'j·i';
      update();
    },
    onReset: () => update(),
  });
  shell.$('.prediction-box').append(prediction.element);
  const stepGoal = props.goal ? new StepGoal({ lang, text: props.goal }) : null;
  if (stepGoal) shell.$('.goal-box').append(stepGoal.element);

  /** the core's product of the units a and b */
  const product = (a, b) => core.quatMultiply(UNITS[a], UNITS[b]);
  /** a point of the plane in SVG units (y up) */
  const toSvg = ([x, y]) => [(x / PLANE_EXTENT) * (PLANE_SIZE / 2), (-y / PLANE_EXTENT) * (PLANE_SIZE / 2)];
  const setLine = (line, [x, y]) => {
    line.setAttribute('x2', x.toFixed(2));
    line.setAttribute('y2', y.toFixed(2));
  };

  function update() {
    const l = language;
    // the plane: e^(iθ) is the quaternion cos θ + i sin θ, the turn by 2θ about x
    const theta = degToRad(angleDeg);
    const e = core.quatFromAxisAngle([1, 0, 0], 2 * theta);
    const z = [props.point[0], props.point[1], 0, 0];
    const image = core.quatMultiply(e, z);
    const arc = [];
    for (let s = 0; s <= ARC_SAMPLES; s++)
      arc.push(core.quatMultiply(core.quatFromAxisAngle([1, 0, 0], (2 * theta * s) / ARC_SAMPLES), z));
    svg.arc.setAttribute(
      'points',
      arc
        .map((q) =>
          toSvg([q[0], q[1]])
            .map((c) => c.toFixed(2))
            .join(','),
        )
        .join(' '),
    );
    const zAt = toSvg([z[0], z[1]]);
    const imageAt = toSvg([image[0], image[1]]);
    setLine(svg.z, zAt);
    setLine(svg.image, imageAt);
    svg.zPoint.setAttribute('cx', zAt[0].toFixed(2));
    svg.zPoint.setAttribute('cy', zAt[1].toFixed(2));
    svg.imagePoint.setAttribute('cx', imageAt[0].toFixed(2));
    svg.imagePoint.setAttribute('cy', imageAt[1].toFixed(2));
    const complex = (q) =>
      `${formatNumber(q[0], l, 4)} ${q[1] < 0 ? '−' : '+'} ${formatNumber(Math.abs(q[1]), l, 4)} i`;
    readout('complex').textContent = t('quaternionTable.complex', l, {
      e: complex(e),
      z: complex(z),
      image: complex(image),
      before: formatNumber(core.quatNorm(z), l, 4),
      after: formatNumber(core.quatNorm(image), l, 4),
    });

    // the table: each filled cell judged by the core's product
    const judged = {};
    for (const select of shell.$$('select[data-cell]')) {
      const [a, b] = select.dataset.cell.split('·');
      const answer = cells[select.dataset.cell];
      const right = answer
        ? Math.max(...signedQuat(answer).map((c, i) => Math.abs(c - product(a, b)[i]))) < 1e-12
        : null;
      select.closest('td').dataset.state = right === null ? 'empty' : right ? 'right' : 'wrong';
      select.setAttribute('aria-label', t('quaternionTable.cellSpoken', l, { a, b }));
      judged[select.dataset.cell] = right;
    }
    const rightCount = Object.values(judged).filter((r) => r === true).length;
    readout('progress').textContent = t('quaternionTable.progress', l, { right: rightCount });

    // the rotation shown: a unit, or the product of a cell (the core's, whatever the student typed)
    const [a, b] = shown.includes('·') ? shown.split('·') : [shown, '1'];
    const q = product(a, b);
    const name = shown.includes('·') ? `${a} ${b} = ${nameOf(q)}` : shown;
    setObjectRotation(body, core.matrixFromQuat(q));
    const { axis, angle } = core.axisAngleFromQuat(q);
    readout('rotation').textContent =
      angle < 1e-12
        ? t('quaternionTable.identity', l, { name, q: formatVector(q, l, 0) })
        : t('quaternionTable.rotation', l, {
            name,
            q: formatVector(q, l, 0),
            angle: `${formatNumber(radToDeg(angle), l, 0)}°`,
            axis: formatVector(axis, l, 0),
          });

    const ji = product('j', 'i');
    const ij = product('i', 'j');
    readout('ji').textContent = t('quaternionTable.jiResult', l, { ji: nameOf(ji), ij: nameOf(ij) });
    if (prediction.revealed)
      prediction.judge(
        Math.max(...signedQuat(prediction.committed).map((c, i) => Math.abs(c - ji[i]))) < 1e-12,
      );
    revealBox.dataset.reveal = prediction.revealed ? 'shown' : 'hidden';
    revealBox.dataset.values = JSON.stringify({
      angleDeg,
      e,
      z,
      image,
      cells,
      judged,
      shown,
      q,
      axis,
      angle,
      ji,
      ij,
    });
    view.requestRender();
    if (prediction.revealed && rightCount === 16) done = true;
    stepGoal?.setDone(done);
    save({ angleDeg, cells: { ...cells }, done });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    angleInput.setLanguage(next);
    prediction.setLanguage(next);
    stepGoal?.setLanguage(next);
    const labels = {
      planeHeading: 'quaternionTable.planeHeading',
      plane: 'quaternionTable.plane',
      tableHeading: 'quaternionTable.tableHeading',
      show: 'quaternionTable.show',
    };
    for (const [name, key] of Object.entries(labels))
      shell.$(`[data-label="${name}"]`).textContent = t(key, next);
    update();
  }

  setLanguage(lang);
  return { setLanguage, destroy: shell.destroy };
}
