import { Group } from 'three';
import { makeFrameAxes } from '../../scene/frame-axes.js';
import { makeAsymmetricBody } from '../../scene/body.js';
import { makeGhostBody } from '../../scene/ghost.js';
import { makeArrow } from '../../scene/arrow.js';
import { makeTextSprite } from '../../scene/text-sprite.js';
import { disposeObject } from '../../scene/angle-arc.js';
import { ACCENT } from '../../scene/colors.js';
import { setObjectRotation } from '../../scene/adapter.js';
import { AngleInput } from '../../controls/angle-input/angle-input.js';
import { makeAxisInput } from '../../controls/axis-input/axis-input.js';
import { Prediction } from '../../controls/prediction/prediction.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { degToRad, radToDeg } from '../../controls/format/units.js';
import { formatNumber } from '../../controls/format/format.js';
import { formatVector } from '../../controls/format/format-vector.js';
import { renderTex } from '../../content/tex.js';
import { t } from '../../i18n/i18n.js';
import './axis-angle-composition.css';

const COLORS = [0x6a3d9a, 0x00796b];
const CSS_COLORS = ['#6a3d9a', '#00796b'];
/** below this, a length or an angle (radians) is zero up to rounding */
const TINY = 1e-9;
const PRESETS = {
  quarters: { axis1: [1, 0, 0], angle1: 90, axis2: [0, 1, 0], angle2: 90 },
  halves: { axis1: [1, 0, 0], angle1: 180, axis2: [1, Math.sqrt(3), 0], angle2: 180 },
  sameAxis: { axis1: [1, 2, 2], angle1: 50, axis2: [1, 2, 2], angle2: 70 },
};
/** the answers and their words */
const CHOICE_LABELS = {
  u1: 'composition.choice.u1',
  u2: 'composition.choice.u2',
  plane: 'composition.choice.plane',
  out: 'composition.choice.out',
};
const CHOICES = Object.keys(CHOICE_LABELS);
const PRESET_LABELS = {
  quarters: 'composition.preset.quarters',
  halves: 'composition.preset.halves',
  sameAxis: 'composition.preset.sameAxis',
};

const norm = (v) => Math.hypot(v[0], v[1], v[2]);
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

/**
 * Composition in SO(3): R₁ = R(θ₁, u₁), then R₂ = R(θ₂, u₂). The student guesses where the axis of R₂R₁ lies
 * (along u₁, along u₂, elsewhere in their plane, out of it); then the core's axis and angle of R₂R₁ (matMul,
 * axisAngleFromMatrix) appear, with the other order R₁R₂ and the composition of Gibbs vectors
 * (g₂ + g₁ + g₂ × g₁)/(1 − g₂ · g₁) beside the core's Gibbs vector of R₂R₁.
 * Props and their defaults: props.js. Saved: { axis1, angle1, axis2, angle2 }.
 */
export function mount(host, { core, props, lang, save }) {
  const state = { axis1: props.axis1, angle1: props.angle1, axis2: props.axis2, angle2: props.angle2 };
  let language = lang;

  const shell = widgetShell(host, {
    name: 'axis-angle-composition',
    title: 'composition.title',
    sceneLabel: 'composition.scene',
    camera: [3.0, 2.2, 1.8],
    layout: `
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <div class="controls-readout">
      <div class="composition-inputs">
        <div class="rotation-1"><p class="composition-label" data-label="first"></p></div>
        <div class="rotation-2"><p class="composition-label" data-label="second"></p></div>
      </div>
      <div class="readout-column" aria-live="polite">
        <p class="readout-line" data-label="presets"></p>
        <div class="composition-presets">${Object.keys(PRESETS)
          .map((name) => `<button type="button" data-preset="${name}"></button>`)
          .join('')}</div>
        <div class="prediction-box"></div>
        <div class="revealed" data-reveal="hidden">
          <p class="readout-formula" data-readout="result"></p>
          <p class="readout-line" data-readout="where"></p>
          <p class="readout-line" data-readout="other"></p>
          <p class="readout-line" data-readout="gibbs"></p>
        </div>
      </div>
    </div>`,
  });
  const revealed = shell.$('.revealed');
  const readout = (name) => shell.$(`[data-readout="${name}"]`);

  const { view } = shell;
  const body = makeAsymmetricBody();
  const afterFirst = makeGhostBody({ color: COLORS[0], opacity: 0.3, wireframe: true });
  const drawn = new Group();
  view.scene.add(makeFrameAxes({ labelHeight: 0.24, opacity: 0.6 }), afterFirst, body, drawn);

  const inputs = [1, 2].map((n) => {
    const axis = makeAxisInput({
      lang,
      value: state[`axis${n}`],
      name: `axis${n}`,
      index: String(n),
      onChange: (next) => {
        state[`axis${n}`] = next;
        update();
      },
    });
    const angle = new AngleInput({
      labelHtml: renderTex(`\\theta_${n}`),
      labelText: `θ${n}`,
      spoken: (l) => t('composition.angleSpoken', l, { n }),
      lang,
      value: state[`angle${n}`],
      name: `theta${n}`,
      onChange: (degrees) => {
        state[`angle${n}`] = degrees;
        update();
      },
    });
    shell.$(`.rotation-${n}`).append(axis.element, angle.element);
    return { axis, angle };
  });

  const prediction = new Prediction({
    lang,
    name: 'composed-axis',
    question: 'composition.question',
    choices: CHOICES.map((value) => ({ value, label: CHOICE_LABELS[value] })),
    onCommit: () => update(),
    onReset: () => update(),
  });
  shell.$('.prediction-box').append(prediction.element);

  for (const button of shell.$$('[data-preset]'))
    button.addEventListener('click', () => {
      Object.assign(state, PRESETS[button.dataset.preset]);
      inputs.forEach(({ axis, angle }, i) => {
        axis.show(state[`axis${i + 1}`]);
        angle.show(state[`angle${i + 1}`]);
      });
      prediction.reset();
    });

  /** The Gibbs vector tan(θ/2) u of a matrix, from the core, or null at a half turn (where it is infinite). */
  function gibbs(m) {
    const q = core.quatFromMatrix(m);
    return Math.abs(q[0]) < TINY ? null : core.gibbsVectorFromQuat(q);
  }

  /** Which of CHOICES the axis u of R₂R₁ fits (every one that fits, for parallel axes or the identity). */
  function placesOf(u, u1, u2, angle) {
    if (angle < TINY) return CHOICES;
    const along = (a) => norm(core.matApply(core.crossMatrix(a), u)) < TINY;
    const normal = core.matApply(core.crossMatrix(u1), u2);
    const places = [];
    if (along(u1)) places.push('u1');
    if (along(u2)) places.push('u2');
    if (norm(normal) < TINY) return places;
    const out = dot(u, normal) / norm(normal);
    if (places.length === 0) places.push(Math.abs(out) < TINY ? 'plane' : 'out');
    return places;
  }

  function update() {
    const R1 = core.matrixFromAxisAngle(state.axis1, degToRad(state.angle1));
    const R2 = core.matrixFromAxisAngle(state.axis2, degToRad(state.angle2));
    const R21 = core.matMul(R2, R1);
    const R12 = core.matMul(R1, R2);
    const composed = core.axisAngleFromMatrix(R21);
    const other = core.axisAngleFromMatrix(R12);
    // the unit axes as the core normalizes them: the vector part of the half-turn quaternion [0, u]
    const u1 = core.quatFromAxisAngle(state.axis1, Math.PI).slice(1);
    const u2 = core.quatFromAxisAngle(state.axis2, Math.PI).slice(1);
    setObjectRotation(body, R21);
    setObjectRotation(afterFirst, R1);

    const places = placesOf(composed.axis, u1, u2, composed.angle);
    if (prediction.revealed) prediction.judge(places.includes(prediction.committed));
    revealed.dataset.reveal = prediction.revealed ? 'shown' : 'hidden';

    for (const child of [...drawn.children]) {
      drawn.remove(child);
      disposeObject(child);
    }
    [u1, u2].forEach((u, i) => {
      drawn.add(makeArrow(u, { length: 1.2, radius: 0.025, color: COLORS[i] }));
      const label = makeTextSprite(`u${'₁₂'[i]}`, CSS_COLORS[i], 0.22);
      label.position.set(...u.map((c) => c * 1.38));
      drawn.add(label);
    });
    if (prediction.revealed) {
      drawn.add(makeArrow(composed.axis, { length: 1.2, radius: 0.035, color: ACCENT }));
      const label = makeTextSprite('u', '#a35f00', 0.24);
      label.position.set(...composed.axis.map((c) => c * 1.36));
      drawn.add(label);
    }

    const angleText = (a) => `${formatNumber(radToDeg(a), language, 2)}°`;
    readout('result').textContent = t('composition.result', language, {
      angle: angleText(composed.angle),
      axis: formatVector(composed.axis, language),
    });
    const normal = core.matApply(core.crossMatrix(u1), u2);
    const out = norm(normal) < TINY ? 0 : dot(composed.axis, normal) / norm(normal);
    readout('where').textContent = t('composition.where', language, { out: formatNumber(out, language) });
    readout('other').textContent = t('composition.other', language, {
      angle: angleText(other.angle),
      axis: formatVector(other.axis, language),
    });
    const [g1, g2, g21] = [R1, R2, R21].map(gibbs);
    let formula = null;
    if (g1 && g2 && g21) {
      const cross = core.matApply(core.crossMatrix(g2), g1);
      const denominator = 1 - dot(g2, g1);
      formula = g1.map((c, i) => (g2[i] + c + cross[i]) / denominator);
      readout('gibbs').textContent = t('composition.gibbs', language, {
        formula: formatVector(formula, language),
        core: formatVector(g21, language),
      });
    } else readout('gibbs').textContent = t('composition.gibbsInfinite', language);

    revealed.dataset.values = JSON.stringify({
      R21,
      R12,
      composed,
      other,
      places,
      out,
      gibbs: { formula, core: g21 },
    });
    view.requestRender();
    save({ ...state, axis1: [...state.axis1], axis2: [...state.axis2] });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    shell.$('[data-label="first"]').textContent = t('composition.first', next);
    shell.$('[data-label="second"]').textContent = t('composition.second', next);
    shell.$('[data-label="presets"]').textContent = t('composition.presets', next);
    for (const button of shell.$$('[data-preset]'))
      button.textContent = t(PRESET_LABELS[button.dataset.preset], next);
    inputs.forEach(({ axis, angle }) => {
      axis.setLanguage(next);
      angle.setLanguage(next);
    });
    prediction.setLanguage(next);
    update();
  }

  setLanguage(lang);
  return { setLanguage, destroy: shell.destroy };
}
