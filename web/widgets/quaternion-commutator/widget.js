import { makeFrameAxes } from '../../scene/frame-axes.js';
import { makeAsymmetricBody } from '../../scene/body.js';
import { setObjectRotation } from '../../scene/adapter.js';
import { AngleInput } from '../../controls/angle-input/angle-input.js';
import { makeAxisInput } from '../../controls/axis-input/axis-input.js';
import { Prediction } from '../../controls/prediction/prediction.js';
import { StepGoal } from '../../controls/step-goal/step-goal.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { degToRad, radToDeg } from '../../controls/format/units.js';
import { formatNumber } from '../../controls/format/format.js';
import { formatVector } from '../../controls/format/format-vector.js';
import { renderTex } from '../../content/tex.js';
import { t } from '../../i18n/i18n.js';
import './quaternion-commutator.css';

const LEFT = [-0.95, 0, 0];
const RIGHT = [0.95, 0, 0];
/** below this the two orders give one rotation, or one quaternion */
const SAME = 1e-9;
const PRESETS = {
  quarter: {
    angles: [90, 90],
    axes: [
      [1, 0, 0],
      [0, 1, 0],
    ],
  },
  'same-axis': {
    angles: [90, 40],
    axes: [
      [1, 1, 0],
      [1, 1, 0],
    ],
  },
  half: {
    angles: [180, 180],
    axes: [
      [1, 0, 0],
      [0, 1, 0],
    ],
  },
};

const degrees = (value, lang) => `${formatNumber(value, lang, 2)}°`;

/**
 * Non-commutativity: two rotations q₁, q₂ (`core.quatFromAxisAngle`), a body turned by q₁q₂ (q₂ first) and one by
 * q₂q₁ (q₁ first), both products the core's (`core.quatMultiply`). The product splits into three parts: the scalar
 * w₁w₂ − v₁·v₂ and the symmetric w₁v₂ + w₂v₁ are the same in both orders, the cross product changes sign
 * (`core.quatProductParts`). The angle between the two orientations is `core.quatCommutatorAngle`. The student first says whether both orders give one orientation; the
 * second body and the numbers stay hidden until then.
 * Props and their defaults: props.js. Saved: { angle1, angle2, axis1, axis2, done }.
 */
export function mount(host, { core, props, lang, saved, save }) {
  let done = saved?.done === true;
  let angles = [props.angle1, props.angle2];
  let axes = [[...props.axis1], [...props.axis2]];
  let language = lang;

  const shell = widgetShell(host, {
    name: 'quaternion-commutator',
    title: 'quaternionCommutator.title',
    hint: 'quaternionCommutator.hint',
    sceneLabel: 'quaternionCommutator.scene',
    camera: [0, -3.6, 1.6],
    layout: `
    <div class="goal-box"></div>
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <div class="commutator-presets"><span data-label="presets"></span>${Object.keys(PRESETS)
      .map((name) => `<button type="button" data-preset="${name}"></button>`)
      .join('')}</div>
    <div class="commutator-inputs">
      <div data-rotation="1"><p class="commutator-heading" data-label="first"></p></div>
      <div data-rotation="2"><p class="commutator-heading" data-label="second"></p></div>
    </div>
    <p class="readout-formula" data-readout="quats"></p>
    <div class="prediction-box"></div>
    <div class="commutator-result" data-reveal="hidden">
      <p class="readout-formula" data-readout="products"></p>
      <p class="readout-line" data-readout="scalar"></p>
      <p class="readout-line" data-readout="symmetric"></p>
      <p class="readout-line" data-readout="cross"></p>
      <p class="readout-line" data-readout="angle"></p>
      <p class="readout-line" data-readout="remark"></p>
    </div>`,
  });
  const readout = (name) => shell.$(`[data-readout="${name}"]`);
  const result = shell.$('.commutator-result');

  const { view } = shell;
  const bodies = [makeAsymmetricBody(), makeAsymmetricBody()];
  const frames = [LEFT, RIGHT].map((at) => {
    const axesObject = makeFrameAxes({ labelHeight: 0.18, opacity: 0.45 });
    axesObject.position.set(...at);
    return axesObject;
  });
  view.scene.add(...frames, ...bodies);

  const controls = [0, 1].map((i) => {
    const box = shell.$(`[data-rotation="${i + 1}"]`);
    const angleInput = new AngleInput({
      labelHtml: renderTex(`\\theta_{${i + 1}}`),
      labelText: `θ${i + 1}`,
      lang,
      value: angles[i],
      name: `theta-${i + 1}`,
      onChange: (value) => {
        angles = angles.map((old, j) => (j === i ? value : old));
        update();
      },
    });
    const axisInput = makeAxisInput({
      lang,
      value: axes[i],
      name: `axis${i + 1}`,
      index: String(i + 1),
      onChange: (next) => {
        axes = axes.map((old, j) => (j === i ? next : old));
        update();
      },
    });
    box.append(angleInput.element, axisInput.element);
    return { angleInput, axisInput };
  });

  const prediction = new Prediction({
    lang,
    name: 'same-orientation',
    question: 'quaternionCommutator.question',
    choices: [
      { value: 'same', label: 'quaternionCommutator.yes' },
      { value: 'different', label: 'quaternionCommutator.no' },
    ],
    onCommit: () => update(),
    onReset: () => update(),
  });
  shell.$('.prediction-box').append(prediction.element);
  const stepGoal = props.goal ? new StepGoal({ lang, text: props.goal }) : null;
  if (stepGoal) shell.$('.goal-box').append(stepGoal.element);

  for (const button of shell.$$('[data-preset]')) {
    button.addEventListener('click', () => {
      const preset = PRESETS[button.dataset.preset];
      angles = [...preset.angles];
      axes = preset.axes.map((a) => [...a]);
      controls.forEach(({ angleInput, axisInput }, i) => {
        angleInput.show(angles[i]);
        axisInput.show(axes[i]);
      });
      prediction.reset();
    });
  }

  function update() {
    const [q1, q2] = [0, 1].map((i) => core.quatFromAxisAngle(axes[i], degToRad(angles[i])));
    const q12 = core.quatMultiply(q1, q2);
    const q21 = core.quatMultiply(q2, q1);
    // the three parts of q₁q₂: q₂q₁ has the same scalar and symmetric parts and the opposite cross product
    const { scalar, sym: symmetric, cross } = core.quatProductParts(q1, q2);
    const angle = core.quatCommutatorAngle(q1, q2);
    const difference = core.quatAdd(
      q12,
      q21.map((c) => -c),
    ); // [0, 2 v₁ × v₂]
    const sum = core.quatAdd(q12, q21);
    const quatGap = Math.hypot(...difference);
    const opposite = Math.hypot(...sum) < SAME;

    setObjectRotation(bodies[0], core.matrixFromQuat(q12), LEFT);
    setObjectRotation(bodies[1], core.matrixFromQuat(q21), RIGHT);
    bodies[1].visible = prediction.revealed;

    const l = language;
    readout('quats').textContent = t('quaternionCommutator.quats', l, {
      q1: formatVector(q1, l, 4),
      q2: formatVector(q2, l, 4),
    });
    readout('products').textContent = t('quaternionCommutator.products', l, {
      q12: formatVector(q12, l, 4),
      q21: formatVector(q21, l, 4),
    });
    readout('scalar').textContent = t('quaternionCommutator.scalar', l, {
      scalar: formatNumber(scalar, l, 4),
    });
    readout('symmetric').textContent = t('quaternionCommutator.symmetric', l, {
      symmetric: formatVector(symmetric, l, 4),
    });
    readout('cross').textContent = t('quaternionCommutator.cross', l, { cross: formatVector(cross, l, 4) });
    readout('angle').textContent = t('quaternionCommutator.angle', l, { angle: degrees(radToDeg(angle), l) });
    readout('remark').textContent = opposite
      ? t('quaternionCommutator.opposite', l)
      : quatGap < SAME
        ? t('quaternionCommutator.commute', l)
        : '';

    if (prediction.revealed) prediction.judge((prediction.committed === 'same') === angle < SAME);
    result.dataset.reveal = prediction.revealed ? 'shown' : 'hidden';
    result.dataset.values = JSON.stringify({
      angles,
      axes,
      q1,
      q2,
      q12,
      q21,
      scalar,
      symmetric,
      cross,
      angle,
    });
    view.requestRender();
    if (prediction.revealed) done = true;
    stepGoal?.setDone(done);
    save({ angle1: angles[0], angle2: angles[1], axis1: [...axes[0]], axis2: [...axes[1]], done });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    controls.forEach(({ angleInput, axisInput }) => {
      angleInput.setLanguage(next);
      axisInput.setLanguage(next);
    });
    prediction.setLanguage(next);
    stepGoal?.setLanguage(next);
    const labels = {
      presets: 'quaternionCommutator.presets',
      first: 'quaternionCommutator.first',
      second: 'quaternionCommutator.second',
    };
    for (const [name, key] of Object.entries(labels))
      shell.$(`[data-label="${name}"]`).textContent = t(key, next);
    const presetWords = {
      quarter: 'quaternionCommutator.preset.quarter',
      'same-axis': 'quaternionCommutator.preset.same-axis',
      half: 'quaternionCommutator.preset.half',
    };
    for (const button of shell.$$('[data-preset]'))
      button.textContent = t(presetWords[button.dataset.preset], next);
    update();
  }

  setLanguage(lang);
  return { setLanguage, destroy: shell.destroy };
}
