import { makeAsymmetricBody } from '../../scene/body.js';
import { makeArrow, pointArrow } from '../../scene/arrow.js';
import { makeFrameAxes } from '../../scene/frame-axes.js';
import { ACCENT } from '../../scene/colors.js';
import { setObjectRotation } from '../../scene/adapter.js';
import { mountAxisAngle } from '../../controls/axis-angle-input/axis-angle-input.js';
import { Prediction } from '../../controls/prediction/prediction.js';
import { StepGoal } from '../../controls/step-goal/step-goal.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { formatNumber } from '../../controls/format/format.js';
import { degToRad } from '../../controls/format/units.js';
import { t } from '../../i18n/i18n.js';
import { codeText } from './code-text.js';
import './quat-glm-code.css';

/** below this, two norms are equal up to rounding */
const SAME = 1e-9;
/** the comments in the code, by the name code-text.js gives them */
const COMMENTS = {
  columns: 'glmCode.c.columns',
  constructor: 'glmCode.c.constructor',
  glRotate: 'glmCode.c.glRotate',
  memory: 'glmCode.c.memory',
  order: 'glmCode.c.order',
  radians: 'glmCode.c.radians',
  slideAxis: 'glmCode.c.slideAxis',
  slideTypos: 'glmCode.c.slideTypos',
  threeOrder: 'glmCode.c.threeOrder',
  threeRadians: 'glmCode.c.threeRadians',
  unit: 'glmCode.c.unit',
};
const LABELS = {
  slideHeading: 'glmCode.slideHeading',
  fixedHeading: 'glmCode.fixedHeading',
  threeHeading: 'glmCode.threeHeading',
};

/**
 * Quaternions in code, with the core's numbers: for the axis a and the angle the student sets, q =
 * core.quatFromAxisAngle(a, θ) (a normalized), its matrix core.matrixFromQuat(q), and the slide's quaternion
 * [cos θ/2, sin θ/2 a] whose norm core.quatNorm gives (not 1 unless |a| = 1). The code printed (code-text.js): the
 * slide's GLM lines with their errata marked, the corrected GLM code (a unit axis, radians, the w-first constructor
 * and the x, y, z, w memory order, the column-major value_ptr for glMultMatrixf, glRotatef in degrees), and three.js
 * (Quaternion(x, y, z, w)). The student first guesses the norm of the slide's quaternion; the verdict is the core's.
 * Props and their defaults: props.js. Saved: { axis, angleDeg, done } (done: the goal reached, once the corrected
 * code has been shown).
 */
export function mount(host, { core, props, lang, save, saved }) {
  let axis = props.axis;
  let angleDeg = props.angleDeg;
  let done = saved?.done === true;
  let language = lang;

  const shell = widgetShell(host, {
    name: 'quat-glm-code',
    title: 'glmCode.title',
    hint: 'glmCode.hint',
    sceneLabel: 'glmCode.scene',
    layout: `
    <div class="goal-box"></div>
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <div class="controls-readout">
      <div class="code-inputs"><div class="angle-slot"></div><div class="axis-slot"></div></div>
      <div class="readout-column"><div class="prediction-box"></div></div>
    </div>
    <div class="code-results" data-reveal="hidden">
      <p class="readout-line" data-readout="norm"></p>
      <p class="code-heading" data-label="slideHeading"></p>
      <pre class="code-block code-slide" data-code="slide"><code></code></pre>
      <p class="code-heading" data-label="fixedHeading"></p>
      <pre class="code-block" data-code="glm"><code></code></pre>
      <p class="code-heading" data-label="threeHeading"></p>
      <pre class="code-block" data-code="three"><code></code></pre>
    </div>`,
  });
  const results = shell.$('.code-results');

  const { view } = shell;
  const body = makeAsymmetricBody();
  const axisArrow = makeArrow([1, 0, 0], { length: 1.4, radius: 0.025, color: ACCENT });
  view.scene.add(makeFrameAxes({ labelHeight: 0.2, opacity: 0.35 }), body, axisArrow);

  const axisAngle = mountAxisAngle({
    lang,
    axis,
    axisSlot: shell.$('.axis-slot'),
    onAxis: (next) => {
      axis = next;
      update();
    },
    angleSlot: shell.$('.angle-slot'),
    angle: {
      labelHtml: 'θ',
      labelText: 'θ',
      spoken: (l) => t('glmCode.angleSpoken', l),
      value: angleDeg,
      name: 'angle',
    },
    onAngle: (degrees) => {
      angleDeg = degrees;
      update();
    },
  });

  const prediction = new Prediction({
    lang,
    name: 'slide-norm',
    question: 'glmCode.question',
    choices: [
      { value: 'one', label: 'glmCode.pickOne' },
      { value: 'axis', label: 'glmCode.pickAxis' },
      { value: 'between', label: 'glmCode.pickBetween' },
    ],
    onCommit: () => update(),
    onReset: () => update(),
  });
  shell.$('.prediction-box').append(prediction.element);
  const stepGoal = props.goal ? new StepGoal({ lang, text: props.goal }) : null;
  if (stepGoal) shell.$('.goal-box').append(stepGoal.element);

  function update() {
    const theta = degToRad(angleDeg);
    const q = core.quatFromAxisAngle(axis, theta);
    const matrix = core.matrixFromQuat(q);
    const axisNorm = core.quatNorm([0, ...axis]);
    const unitAxis = core.quatNormalize([0, ...axis]).slice(1);
    // what angleAxis makes of an axis it does not normalize: [cos θ/2, sin θ/2 a], i.e. q's vector part times |a|
    const slideQ = [q[0], ...q.slice(1).map((c) => c * axisNorm)];
    const slideNorm = core.quatNorm(slideQ);
    const expected =
      Math.abs(slideNorm - 1) < SAME ? 'one' : Math.abs(slideNorm - axisNorm) < SAME ? 'axis' : 'between';

    const code = codeText({ axis, angleDeg, unitAxis, q, matrix, slideNorm }, (comment, params) =>
      t(COMMENTS[comment], language, params),
    );
    for (const name of ['slide', 'glm', 'three'])
      shell.$(`[data-code="${name}"] code`).textContent = code[name];
    shell.$('[data-readout="norm"]').textContent = t('glmCode.norm', language, {
      norm: formatNumber(slideNorm, language, 4),
      axisNorm: formatNumber(axisNorm, language, 4),
      scale: formatNumber(slideNorm ** 2, language, 4),
    });

    setObjectRotation(body, matrix);
    pointArrow(axisArrow, unitAxis);
    view.requestRender();
    const shown = prediction.revealed;
    if (shown) prediction.judge(prediction.committed === expected);
    results.dataset.reveal = shown ? 'shown' : 'hidden';
    results.dataset.values = JSON.stringify({
      axis,
      angleDeg,
      q,
      matrix,
      unitAxis,
      axisNorm,
      slideNorm,
      answer: expected,
    });
    if (shown) done = true;
    stepGoal?.setDone(done);
    save({ axis: [...axis], angleDeg, done });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    for (const element of shell.$$('[data-label]'))
      element.textContent = t(LABELS[element.dataset.label], next);
    axisAngle.setLanguage(next);
    prediction.setLanguage(next);
    stepGoal?.setLanguage(next);
    update();
  }

  setLanguage(lang);
  return { setLanguage, destroy: shell.destroy };
}
