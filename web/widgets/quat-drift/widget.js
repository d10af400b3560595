import { makeAsymmetricBody } from '../../scene/body.js';
import { makeGhostBody } from '../../scene/ghost.js';
import { makeFrameAxes } from '../../scene/frame-axes.js';
import { setObjectLinearMap, setObjectRotation } from '../../scene/adapter.js';
import { AngleInput } from '../../controls/angle-input/angle-input.js';
import { makeAxisInput } from '../../controls/axis-input/axis-input.js';
import { Prediction } from '../../controls/prediction/prediction.js';
import { StepGoal } from '../../controls/step-goal/step-goal.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { formatError } from '../../controls/format/format.js';
import { degToRad } from '../../controls/format/units.js';
import { t } from '../../i18n/i18n.js';
import { VIEW_BOX, driftPlot } from './drift-plot.js';
import './quat-drift.css';

const STEP_CHOICES = [1000, 10000, 100000];
const EVERY_CHOICES = [0, 100, 1000, 10000];
/** the ways of renormalising the drifted result, side by side */
const FIXES = ['asIs', 'nearest', 'slide', 'quatAsIs', 'quatDivided'];
const FIX_LABELS = {
  asIs: 'drift.asIs',
  nearest: 'drift.nearest',
  slide: 'drift.slide',
  quatAsIs: 'drift.quatAsIs',
  quatDivided: 'drift.quatDivided',
};
/** a defect changed by less than this factor is "the same" */
const FACTOR = 1.5;
const LABELS = {
  steps: 'drift.steps',
  every: 'drift.every',
  plot: 'drift.plot',
  fix: 'drift.fix',
  what: 'drift.what',
  defect: 'drift.defect',
  why: 'drift.why',
};

const count = (n, lang) => n.toLocaleString(lang === 'fr' ? 'fr-FR' : 'en-US');
/** a signed small number in scientific notation, with a true minus sign */
const signedError = (value, lang) => `${value < 0 ? '−' : ''}${formatError(Math.abs(value), lang)}`;

/**
 * Drift, all from the core: the small rotation q = core.quatFromAxisAngle(u, δ) composed `steps` times in float by
 * core.compositionDriftFloat, as a quaternion and as its matrix, renormalised every k steps or never; |q| − 1 and
 * ‖RᵀR − I‖ plotted at the core's samples. The drifted float matrix R is then renormalised two ways side by side,
 * core.nearestRotation (R(RᵀR)^(−1/2)) and core.slideNormalization (the slide's R(RᵀR)^(1/2)), their defects by
 * core.rotationDefect, and the drifted quaternion by core.quatNormalize. The student first says what the slide's
 * formula does to the drifted matrix; the verdict is what the core's defects say.
 * Props and their defaults: props.js. Saved: { axis, stepDeg, steps, renormaliseEvery, done }.
 */
export function mount(host, { core, props, lang, saved, save }) {
  let done = saved?.done === true;
  let stepDeg = props.stepDeg;
  let steps = props.steps;
  let every = props.renormaliseEvery;
  let language = lang;

  const shell = widgetShell(host, {
    name: 'quat-drift',
    title: 'drift.title',
    hint: 'drift.hint',
    sceneLabel: 'drift.scene',
    layout: `
    <div class="goal-box"></div>
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <div class="controls-readout">
      <div class="drift-inputs">
        <div class="step-slot"></div>
        <label class="drift-choice"><span data-label="steps"></span>
          <select data-control="steps">${STEP_CHOICES.map((n) => `<option value="${n}"></option>`).join('')}</select></label>
        <label class="drift-choice"><span data-label="every"></span>
          <select data-control="every">${EVERY_CHOICES.map((n) => `<option value="${n}"></option>`).join('')}</select></label>
        <div class="axis-slot"></div>
      </div>
      <div class="readout-column"><div class="prediction-box"></div></div>
    </div>
    <p class="readout-line" data-readout="last" aria-live="polite"></p>
    <figure class="drift-figure"><svg class="drift-plot" viewBox="${VIEW_BOX}" role="img"></svg>
      <figcaption data-label="plot"></figcaption></figure>
    <div class="drift-results" data-reveal="hidden">
      <p class="readout-line drift-heading" data-label="fix"></p>
      <div class="drift-table-box"><table class="drift-table">
        <thead><tr><th scope="col" data-label="what"></th><th scope="col" data-label="defect"></th></tr></thead>
        <tbody>${FIXES.map((f) => `<tr data-fix="${f}"><th scope="row"></th><td></td></tr>`).join('')}</tbody>
      </table></div>
      <p class="readout-line" data-label="why"></p>
    </div>`,
  });
  const readout = (name) => shell.$(`[data-readout="${name}"]`);
  const results = shell.$('.drift-results');
  const svg = shell.$('.drift-plot');
  const stepsSelect = shell.$('[data-control="steps"]');
  const everySelect = shell.$('[data-control="every"]');
  stepsSelect.value = String(steps);
  everySelect.value = String(every);

  const { view } = shell;
  const body = makeAsymmetricBody();
  const exact = makeGhostBody({ color: 0x1f5fd6, opacity: 0.6, wireframe: true });
  view.scene.add(makeFrameAxes({ labelHeight: 0.2, opacity: 0.35 }), body, exact);

  const stepInput = new AngleInput({
    labelHtml: 'δ',
    labelText: 'δ',
    spoken: (l) => t('drift.stepSpoken', l),
    lang,
    value: stepDeg,
    min: 0.01,
    max: 10,
    step: 0.01,
    digits: 2,
    name: 'step',
    onChange: (degrees) => {
      stepDeg = degrees;
      update();
    },
  });
  shell.$('.step-slot').append(stepInput.element);
  let axis = props.axis; // as typed: the core normalizes it
  const axisInput = makeAxisInput({
    lang,
    value: axis,
    onChange: (next) => {
      axis = next;
      update();
    },
  });
  shell.$('.axis-slot').append(axisInput.element);
  stepsSelect.addEventListener('change', () => {
    steps = Number(stepsSelect.value);
    update();
  });
  everySelect.addEventListener('change', () => {
    every = Number(everySelect.value);
    update();
  });

  const prediction = new Prediction({
    lang,
    name: 'slide-normalisation',
    question: 'drift.question',
    choices: [
      { value: 'better', label: 'drift.pickBetter' },
      { value: 'same', label: 'drift.pickSame' },
      { value: 'worse', label: 'drift.pickWorse' },
    ],
    onCommit: () => update(),
    onReset: () => update(),
  });
  shell.$('.prediction-box').append(prediction.element);
  const stepGoal = props.goal ? new StepGoal({ lang, text: props.goal }) : null;
  if (stepGoal) shell.$('.goal-box').append(stepGoal.element);

  function update() {
    const q = core.quatFromAxisAngle(axis, degToRad(stepDeg));
    const drift = core.compositionDriftFloat(q, steps, every);
    const last = drift.steps.length - 1;
    readout('last').textContent = t('drift.last', language, {
      steps: count(steps, language),
      norm: signedError(drift.quatNormError[last], language),
      defect: formatError(drift.matrixDefect[last], language),
    });
    svg.innerHTML = driftPlot(
      drift.steps,
      [
        { name: 'quat', values: drift.quatNormError, label: t('drift.seriesQuat', language) },
        { name: 'matrix', values: drift.matrixDefect, label: t('drift.seriesMatrix', language) },
      ],
      (n) => count(n, language),
    );
    svg.setAttribute('aria-label', t('drift.plot', language));

    // the drifted results renormalised, each judged by the core
    const defects = {
      asIs: core.rotationDefect(drift.matrix).orthogonality,
      nearest: core.rotationDefect(core.nearestRotation(drift.matrix)).orthogonality,
      slide: core.rotationDefect(core.slideNormalization(drift.matrix)).orthogonality,
      quatAsIs: Math.abs(core.quatNorm(drift.quat) - 1),
      quatDivided: Math.abs(core.quatNorm(core.quatNormalize(drift.quat)) - 1),
    };
    for (const f of FIXES) shell.$(`[data-fix="${f}"] td`).textContent = formatError(defects[f], language);
    const expected =
      defects.slide > FACTOR * defects.asIs
        ? 'worse'
        : defects.slide * FACTOR < defects.asIs
          ? 'better'
          : 'same';

    setObjectLinearMap(body, drift.matrix);
    setObjectRotation(exact, core.matrixFromQuat(core.quatFromAxisAngle(axis, degToRad(stepDeg) * steps)));
    view.requestRender();
    const shown = prediction.revealed;
    if (shown) prediction.judge(prediction.committed === expected);
    results.dataset.reveal = shown ? 'shown' : 'hidden';
    results.dataset.values = JSON.stringify({
      axis: axis,
      stepDeg,
      steps,
      renormaliseEvery: every,
      drift,
      nearest: core.nearestRotation(drift.matrix),
      slide: core.slideNormalization(drift.matrix),
      defects,
      answer: shown ? expected : null,
    });
    if (shown) done = true;
    stepGoal?.setDone(done);
    save({ axis: [...axis], stepDeg, steps, renormaliseEvery: every, done });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    for (const element of shell.$$('[data-label]'))
      element.textContent = t(LABELS[element.dataset.label], next);
    for (const option of stepsSelect.options) option.textContent = count(Number(option.value), next);
    for (const option of everySelect.options) {
      const n = Number(option.value);
      option.textContent = n === 0 ? t('drift.never', next) : t('drift.everyN', next, { n: count(n, next) });
    }
    for (const f of FIXES) shell.$(`[data-fix="${f}"] th`).textContent = t(FIX_LABELS[f], next);
    stepInput.setLanguage(next);
    axisInput.setLanguage(next);
    prediction.setLanguage(next);
    stepGoal?.setLanguage(next);
    update();
  }

  setLanguage(lang);
  return { setLanguage, destroy: shell.destroy };
}
