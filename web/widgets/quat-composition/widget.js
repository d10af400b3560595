import { makeFrameAxes } from '../../scene/frame-axes.js';
import { makeAsymmetricBody } from '../../scene/body.js';
import { makeGhostBody } from '../../scene/ghost.js';
import { setObjectRotation } from '../../scene/adapter.js';
import { AngleInput } from '../../controls/angle-input/angle-input.js';
import { makeAxisInput } from '../../controls/axis-input/axis-input.js';
import { MatrixView } from '../../controls/matrix-view/matrix-view.js';
import { Prediction } from '../../controls/prediction/prediction.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { degToRad, radToDeg } from '../../controls/format/units.js';
import { formatError, formatNumber } from '../../controls/format/format.js';
import { renderTex } from '../../content/tex.js';
import { t } from '../../i18n/i18n.js';
import './quat-composition.css';

/** the two products, the right order first */
const PRODUCTS = ['q2q1', 'q1q2'];
const PRODUCT_TEX = { q2q1: 'q_2 q_1', q1q2: 'q_1 q_2' };
/** below this (radians), two rotations are the same up to rounding */
const SAME = 1e-9;
const LABELS = {
  first: 'quatCompose.first',
  second: 'quatCompose.second',
  product: 'quatCompose.product',
  value: 'quatCompose.value',
  gap: 'quatCompose.gap',
};

const maxAbs = (values) => Math.max(...values.map(Math.abs));
const quatText = (q, lang) =>
  `[${q.map((c) => formatNumber(c, lang, 4)).join(lang === 'fr' ? ' ; ' : ', ')}]`;

/**
 * Composition by quaternions, checked against matrices, every number from the core: q₁ and q₂ from
 * core.quatFromAxisAngle, R₁ and R₂ from core.matrixFromQuat, the product q₂q₁ (core.quatMultiply) whose matrix is the
 * matrix product R₂R₁ (core.matMul): q₁ then q₂, the course's convention (docs/conventions.md). The other order q₁q₂
 * stands beside it, its matrix off R₂R₁, and the geodesic angle between the two (core.geodesicAngle). The scene turns
 * the body by q₁ (a ghost), then by q₂; the student first says which product that is, and the verdict is the core's.
 * Props and their defaults: props.js. Saved: { axis1, angle1, axis2, angle2 }.
 */
export function mount(host, { core, props, lang, save }) {
  const state = { axis1: props.axis1, angle1: props.angle1, axis2: props.axis2, angle2: props.angle2 };
  let language = lang;

  const shell = widgetShell(host, {
    name: 'quat-composition',
    title: 'quatCompose.title',
    hint: 'quatCompose.hint',
    sceneLabel: 'quatCompose.scene',
    camera: [3.0, 2.2, 1.8],
    layout: `
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <div class="compose-inputs">
      <div class="rotation-1"><p class="compose-label" data-label="first"></p></div>
      <div class="rotation-2"><p class="compose-label" data-label="second"></p></div>
    </div>
    <p class="readout-line" data-readout="q1"></p>
    <p class="readout-line" data-readout="q2"></p>
    <div class="prediction-box"></div>
    <div class="compose-results" data-reveal="hidden">
      <div class="compose-matrix"></div>
      <div class="compose-table-box"><table class="compose-table">
        <thead><tr><th scope="col" data-label="product"></th><th scope="col" data-label="value"></th>
          <th scope="col" data-label="gap"></th></tr></thead>
        <tbody>${PRODUCTS.map(
          (
            p,
          ) => `<tr data-product="${p}"><th scope="row">${renderTex(PRODUCT_TEX[p])}</th><td data-cell="q"></td>
            <td data-cell="gap"></td></tr>`,
        ).join('')}</tbody>
      </table></div>
      <p class="readout-line" data-readout="difference"></p>
    </div>`,
  });
  const readout = (name) => shell.$(`[data-readout="${name}"]`);
  const results = shell.$('.compose-results');

  const { view } = shell;
  const body = makeAsymmetricBody();
  const afterFirst = makeGhostBody({ color: 0x6a3d9a, opacity: 0.3 });
  const wrongOrder = makeGhostBody({ color: 0xe08a00, opacity: 0.45, wireframe: true });
  view.scene.add(makeFrameAxes({ labelHeight: 0.2, opacity: 0.4 }), afterFirst, body, wrongOrder);

  const inputs = [1, 2].map((index) => {
    const box = shell.$(`.rotation-${index}`);
    const angle = new AngleInput({
      labelHtml: renderTex(`\\theta_${index}`),
      labelText: `θ${index}`,
      spoken: (l) => t('quatCompose.angleSpoken', l, { index }),
      lang,
      value: state[`angle${index}`],
      name: `angle${index}`,
      onChange: (degrees) => {
        state[`angle${index}`] = degrees;
        update();
      },
    });
    const axis = makeAxisInput({
      lang,
      value: state[`axis${index}`],
      name: `axis${index}`,
      index: String(index),
      onChange: (next) => {
        state[`axis${index}`] = next;
        update();
      },
    });
    box.append(angle.element, axis.element);
    return { angle, axis };
  });

  const matrixView = new MatrixView({ nameTex: 'R_2 R_1', name: 'R₂R₁', lang });
  shell.$('.compose-matrix').append(matrixView.element);

  const prediction = new Prediction({
    lang,
    name: 'composition-order',
    question: 'quatCompose.question',
    choices: [
      { value: 'q2q1', label: 'quatCompose.pickQ2Q1' },
      { value: 'q1q2', label: 'quatCompose.pickQ1Q2' },
      { value: 'both', label: 'quatCompose.pickBoth' },
    ],
    onCommit: () => update(),
    onReset: () => update(),
  });
  shell.$('.prediction-box').append(prediction.element);

  function update() {
    const q1 = core.quatFromAxisAngle(state.axis1, degToRad(state.angle1));
    const q2 = core.quatFromAxisAngle(state.axis2, degToRad(state.angle2));
    const R1 = core.matrixFromQuat(q1);
    const R2 = core.matrixFromQuat(q2);
    const R2R1 = core.matMul(R2, R1);
    const products = { q2q1: core.quatMultiply(q2, q1), q1q2: core.quatMultiply(q1, q2) };
    const gaps = Object.fromEntries(
      PRODUCTS.map((p) => [p, maxAbs(core.matrixFromQuat(products[p]).map((c, i) => c - R2R1[i]))]),
    );
    const between = core.geodesicAngle(products.q2q1, products.q1q2);
    // the core's verdict: which products turn the body as R₂R₁ does
    const right = PRODUCTS.filter(
      (p) => core.geodesicAngleMatrices(core.matrixFromQuat(products[p]), R2R1) < SAME,
    );
    const expected = right.length === 2 ? 'both' : right[0];

    readout('q1').textContent = `q₁ = ${quatText(q1, language)}`;
    readout('q2').textContent = `q₂ = ${quatText(q2, language)}`;
    matrixView.update(R2R1);
    for (const p of PRODUCTS) {
      const row = shell.$(`[data-product="${p}"]`);
      row.querySelector('[data-cell="q"]').textContent = quatText(products[p], language);
      row.querySelector('[data-cell="gap"]').textContent = formatError(gaps[p], language);
    }
    readout('difference').textContent =
      between < SAME
        ? t('quatCompose.commute', language)
        : t('quatCompose.differ', language, { angle: `${formatNumber(radToDeg(between), language, 1)}°` });

    const shown = prediction.revealed;
    setObjectRotation(afterFirst, R1);
    setObjectRotation(body, R2R1);
    setObjectRotation(wrongOrder, core.matrixFromQuat(products.q1q2));
    wrongOrder.visible = shown;
    view.requestRender();
    if (shown) prediction.judge(prediction.committed === expected);
    results.dataset.reveal = shown ? 'shown' : 'hidden';
    results.dataset.values = JSON.stringify({
      q1,
      q2,
      R1,
      R2,
      R2R1,
      products,
      gaps,
      between,
      answer: expected,
    });
    save({ axis1: [...state.axis1], angle1: state.angle1, axis2: [...state.axis2], angle2: state.angle2 });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    for (const element of shell.$$('[data-label]'))
      element.textContent = t(LABELS[element.dataset.label], next);
    for (const { angle, axis } of inputs) {
      angle.setLanguage(next);
      axis.setLanguage(next);
    }
    matrixView.setLanguage(next);
    prediction.setLanguage(next);
    update();
  }

  setLanguage(lang);
  return { setLanguage, destroy: shell.destroy };
}
