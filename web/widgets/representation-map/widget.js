import { makeFramePair } from '../../scene/frame-pair.js';
import { makeArrow, pointArrow } from '../../scene/arrow.js';
import { setObjectRotation } from '../../scene/adapter.js';
import { ACCENT } from '../../scene/colors.js';
import { MatrixView } from '../../controls/matrix-view/matrix-view.js';
import { formatError, formatNumber } from '../../controls/format/format.js';
import {
  mountEulerAngles,
  formatDegrees,
  formatTriple,
} from '../../controls/euler-angle-input/euler-angle-input.js';
import { showPointers } from '../../controls/lesson-pointer/lesson-pointer.js';
import { degToRad, radToDeg } from '../../controls/format/units.js';
import { renderTex } from '../../content/tex.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { t } from '../../i18n/i18n.js';
import './representation-map.css';

/**
 * The cards of the map, in the order the prose walks them (9 → 3 → 3 → 4 → 4 numbers). `numbers` and `constraints`
 * are the counts the lesson teaches; everything else a card shows is computed live by the core.
 */
const CARDS = [
  { id: 'matrix', numbers: 9, constraints: 6, titleKey: 'map.matrix', limitKey: 'map.matrixLimit' },
  { id: 'euler', numbers: 3, constraints: 0, titleKey: 'map.euler', limitKey: 'map.eulerLimit' },
  { id: 'vector', numbers: 3, constraints: 0, titleKey: 'map.vector', limitKey: 'map.vectorLimit' },
  { id: 'axis-angle', numbers: 4, constraints: 1, titleKey: 'map.axisAngle', limitKey: 'map.axisAngleLimit' },
  {
    id: 'quaternion',
    numbers: 4,
    constraints: 1,
    titleKey: 'map.quaternion',
    limitKey: 'map.quaternionLimit',
  },
];

/**
 * The map of representations of ONE rotation the student sets (three Euler angles): the 9-number matrix (the
 * core's matrixFromEuler), the 3 Euler angles read back (eulerFromMatrix), the rotation vector θu
 * (rotationVectorFromMatrix, with the Gibbs vector and the modified Rodrigues parameters), axis and angle
 * (axisAngleFromMatrix) and the unit quaternion (quatFromMatrix), each with its count of numbers, constraints and
 * degrees of freedom, where it breaks down, and a pointer to the lesson that treats it.
 *
 * Props and their defaults: props.js. Saved: { angles }.
 */
export function mount(host, { core, props, lang, save }) {
  const { sequence, kind } = props;
  let { angles } = props;
  let language = lang;

  const shell = widgetShell(host, {
    name: 'representation-map',
    title: 'map.title',
    hint: 'map.hint',
    sceneLabel: 'map.scene',
    layout: `
    <div class="map-top">
      <div class="scene-box"></div>
      <div class="angles-slot"></div>
    </div>
    <p class="scene-hint"></p>
    <ol class="map-cards">
      ${CARDS.map(
        (card) => `
        <li class="map-card" data-card="${card.id}">
          <h4 class="card-title"></h4>
          <p class="card-count"></p>
          <div class="card-value" data-readout="${card.id}"></div>
          <p class="card-limit"></p>
          <p class="card-pointer"></p>
        </li>`,
      ).join('')}
    </ol>`,
  });
  const { $ } = shell;
  const card = (id, part) => host.querySelector(`[data-card="${id}"] ${part}`);

  const { view } = shell;
  const { frame0, frame1: turned } = makeFramePair();
  const axisArrow = makeArrow([1, 0, 0], { length: 1.5, radius: 0.03, color: ACCENT, opacity: 0.7 });
  view.scene.add(frame0, turned, axisArrow);

  const triple = mountEulerAngles($('.angles-slot'), { lang, sequence, kind, angles }, (values) => {
    angles = values;
    update();
  });
  const matrix = new MatrixView({ nameTex: 'R', name: 'R', lang });
  card('matrix', '.card-value').append(matrix.element);
  const matrixCheck = document.createElement('p');
  matrixCheck.className = 'readout-check';
  card('matrix', '.card-value').append(matrixCheck);

  const vector = (v) => `(${v.map((c) => formatNumber(c, language)).join(language === 'fr' ? ' ; ' : ', ')})`;

  function update() {
    const R = core.matrixFromEuler(sequence, kind, angles.map(degToRad));
    setObjectRotation(turned, R);
    matrix.update(R);
    const defect = core.rotationDefect(R);
    matrixCheck.textContent = t('matrix.isRotation', language, {
      orth: formatError(defect.orthogonality, language),
      det: formatNumber(defect.determinant, language, 6),
    });

    const euler = core.eulerFromMatrix(sequence, kind, R);
    card('euler', '.card-value').innerHTML = `<p>${t('map.eulerValue', language, {
      seq: sequence,
      kind: t(kind === 'intrinsic' ? 'euler.intrinsic' : 'euler.extrinsic', language),
      angles: `<strong>${formatTriple(euler.angles, language)}</strong>`,
    })}</p>`;
    card('euler', '.card-value').dataset.values = JSON.stringify(euler.angles);
    $('[data-card=euler]').classList.toggle('singular', euler.gimbalLock);

    const rotationVector = core.rotationVectorFromMatrix(R);
    const q = core.quatFromMatrix(R);
    let gibbs;
    try {
      gibbs = vector(core.gibbsVectorFromQuat(q));
    } catch {
      gibbs = '∞'; // tan(θ/2) at θ = 180°: the core refuses, the Gibbs vector does not exist there
    }
    card('vector', '.card-value').innerHTML = `
      <p>${renderTex('\\theta\\,\\mathbf{u}')} = <strong>${vector(rotationVector)}</strong></p>
      <p class="readout-note">${renderTex('\\tan(\\theta/2)\\,\\mathbf{u}')} = ${gibbs} · ${renderTex(
        '\\tan(\\theta/4)\\,\\mathbf{u}',
      )} = ${vector(core.mrpFromQuat(q))}</p>`;
    card('vector', '.card-value').dataset.values = JSON.stringify(rotationVector);

    const { axis, angle } = core.axisAngleFromMatrix(R);
    pointArrow(axisArrow, axis);
    axisArrow.visible = angle > 1e-6;
    card('axis-angle', '.card-value').innerHTML = `
      <p>${renderTex('\\mathbf{u}')} = <strong>${vector(axis)}</strong>, ${renderTex('\\theta')} =
        <strong>${formatDegrees(radToDeg(angle), language)}</strong></p>`;
    card('axis-angle', '.card-value').dataset.values = JSON.stringify({ axis, angle });
    $('[data-card=vector]').classList.toggle('singular', Math.PI - angle < 1e-6);
    $('[data-card=axis-angle]').classList.toggle('singular', angle < 1e-6);

    card('quaternion', '.card-value').innerHTML = `
      <p>${renderTex('q = [w, x, y, z]')} = <strong>${vector(q)}</strong></p>
      <p class="readout-check">${t('map.quatNorm', language, {
        norm: formatNumber(core.quatNorm(q), language, 6),
      })}</p>`;
    card('quaternion', '.card-value').dataset.values = JSON.stringify(q);
    view.requestRender();
    save({ angles: [...angles] });
  }

  /** Where each representation is treated: lesson.json's pointers, by card. */
  function pointers(lang) {
    for (const id of ['matrix', 'euler', 'vector', 'axis-angle', 'quaternion']) {
      showPointers(card(id, '.card-pointer'), t('map.more', lang), props.pointers[id] ?? [], lang);
    }
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    for (const { id, numbers, constraints, titleKey, limitKey } of CARDS) {
      card(id, '.card-title').textContent = t(titleKey, next);
      const countKey = constraints === 0 ? 'map.countNone' : constraints === 1 ? 'map.countOne' : 'map.count';
      card(id, '.card-count').textContent = t(countKey, next, {
        numbers,
        constraints,
        dof: numbers - constraints,
      });
      card(id, '.card-limit').textContent = t(limitKey, next);
    }
    pointers(next);
    triple.setLanguage(next);
    matrix.setLanguage(next);
    update();
  }

  setLanguage(lang);
  return { setLanguage, destroy: shell.destroy };
}
