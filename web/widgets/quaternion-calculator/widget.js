import { makeFrameAxes } from '../../scene/frame-axes.js';
import { makeAsymmetricBody } from '../../scene/body.js';
import { setObjectRotation } from '../../scene/adapter.js';
import { Prediction } from '../../controls/prediction/prediction.js';
import { StepGoal } from '../../controls/step-goal/step-goal.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { formatNumber } from '../../controls/format/format.js';
import { formatVector } from '../../controls/format/format-vector.js';
import { readTypedNumber, refusalWords } from '../../controls/number-reader/number-reader.js';
import { t } from '../../i18n/i18n.js';
import { OPERATIONS } from './props.js';
import './quaternion-calculator.css';

/** a hand result within this of the core's, in every component, is right */
const TOLERANCE = 0.005;
const NAMES = ['w', 'x', 'y', 'z'];
/** a quaternion shorter than this has no inverse */
const ZERO = 1e-12;

const gapOf = (a, b) => Math.max(...a.map((c, i) => Math.abs(c - b[i])));

/**
 * The operations on one quaternion, computed by hand and checked: the student types q and a result, the core
 * computes it (`core.quatConjugate`, `core.quatNorm`, `core.quatInverse`, `core.quatNormalize`) and judges the typed
 * one within 0.005 before showing its own; giving the conjugate for the inverse of a non-unit q is named. Every typed
 * number is read by the core's reader; q = 0 gets a message. The body is turned by q/‖q‖. The student first says
 * whether q⁻¹ = q* for this q (true exactly when ‖q‖ = 1, `core.isUnitQuat`); the comparison stays hidden until then.
 * Props and their defaults: props.js. Saved: { quat, operation, done }.
 */
export function mount(host, { core, props, lang, saved, save }) {
  let done = saved?.done === true;
  let quat = [...props.quat];
  let operation = props.operation;
  let language = lang;
  /** the last check: { operation, typed, expected, right, gap, conjugateForInverse } or null */
  let checked = null;

  const shell = widgetShell(host, {
    name: 'quaternion-calculator',
    title: 'quaternionCalculator.title',
    hint: 'quaternionCalculator.hint',
    sceneLabel: 'quaternionCalculator.scene',
    layout: `
    <div class="goal-box"></div>
    <fieldset class="calc-fields" data-fields="quat"><legend data-label="quat"></legend>${NAMES.map(
      (name) =>
        `<label><span>${name}</span><input type="text" inputmode="decimal" data-quat="${name}"></label>`,
    ).join('')}</fieldset>
    <p class="calc-error" data-error="quat" hidden></p>
    <fieldset class="calc-operations"><legend data-label="operation"></legend>${OPERATIONS.map(
      (name) =>
        `<label><input type="radio" name="calc-op" value="${name}"> <span data-op="${name}"></span></label>`,
    ).join('')}</fieldset>
    <fieldset class="calc-fields" data-fields="answer"><legend data-label="answer"></legend>${NAMES.map(
      (name) =>
        `<label data-answer-box="${name}"><span></span><input type="text" inputmode="decimal" data-answer="${name}"></label>`,
    ).join('')}<button type="button" data-action="check"></button></fieldset>
    <p class="calc-error" data-error="answer" hidden></p>
    <p class="calc-verdict" data-readout="verdict" aria-live="polite"></p>
    <p class="readout-formula" data-readout="core"></p>
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <div class="prediction-box"></div>
    <div class="calc-compare" data-reveal="hidden"><p class="readout-formula" data-readout="compare"></p></div>`,
  });
  const readout = (name) => shell.$(`[data-readout="${name}"]`);
  const compare = shell.$('.calc-compare');
  const quatFields = NAMES.map((name) => shell.$(`[data-quat="${name}"]`));
  const answerFields = NAMES.map((name) => shell.$(`[data-answer="${name}"]`));
  quatFields.forEach((field, i) => {
    field.value = lang === 'fr' ? String(quat[i]).replace('.', ',') : String(quat[i]);
    field.addEventListener('input', () => readQuat());
  });
  for (const radio of shell.$$('input[name="calc-op"]')) {
    radio.checked = radio.value === operation;
    radio.addEventListener('change', () => {
      operation = radio.value;
      checked = null;
      update();
    });
  }
  shell.$('[data-action="check"]').addEventListener('click', () => check());

  const { view } = shell;
  const body = makeAsymmetricBody();
  view.scene.add(makeFrameAxes({ labelHeight: 0.18, opacity: 0.45 }), body);

  const prediction = new Prediction({
    lang,
    name: 'inverse-is-conjugate',
    question: 'quaternionCalculator.question',
    choices: [
      { value: 'yes', label: 'quaternionCalculator.yes' },
      { value: 'no', label: 'quaternionCalculator.no' },
    ],
    onCommit: () => update(),
    onReset: () => update(),
  });
  shell.$('.prediction-box').append(prediction.element);
  const stepGoal = props.goal ? new StepGoal({ lang, text: props.goal }) : null;
  if (stepGoal) shell.$('.goal-box').append(stepGoal.element);

  /** Reads fields with the core's reader; a refusal is worded under them and the last good values stay. */
  function readFields(fields, errorName) {
    const error = shell.$(`[data-error="${errorName}"]`);
    const problems = [];
    const values = fields.map((field, i) => {
      const reading = readTypedNumber(field.value);
      if (reading.ok) {
        field.removeAttribute('aria-invalid');
        return reading.value;
      }
      field.setAttribute('aria-invalid', 'true');
      problems.push(
        t('quaternionCalculator.refused', language, { name: NAMES[i], why: refusalWords(reading, language) }),
      );
      return null;
    });
    error.textContent = problems.join(' ');
    error.hidden = problems.length === 0;
    return problems.length ? null : values;
  }

  const isZero = (q) => core.quatNorm(q) < ZERO;

  function readQuat() {
    const values = readFields(quatFields, 'quat');
    if (!values) return;
    if (isZero(values)) {
      const error = shell.$('[data-error="quat"]');
      error.textContent = t('quaternionCalculator.zero', language);
      error.hidden = false;
      return;
    }
    quat = values;
    checked = null;
    prediction.reset();
    update();
  }

  /** the core's result of `name` for q: four numbers, or one for the norm */
  function coreResult(name, q) {
    if (name === 'conjugate') return core.quatConjugate(q);
    if (name === 'norm') return [core.quatNorm(q)];
    if (name === 'inverse') return core.quatInverse(q);
    return core.quatNormalize(q);
  }

  function check() {
    const count = operation === 'norm' ? 1 : 4;
    const typed = readFields(answerFields.slice(0, count), 'answer');
    if (!typed) return;
    const expected = coreResult(operation, quat);
    const gap = gapOf(typed, expected);
    const conjugate = core.quatConjugate(quat);
    checked = {
      operation,
      typed,
      expected,
      gap,
      right: gap <= TOLERANCE,
      conjugateForInverse: operation === 'inverse' && gap > TOLERANCE && gapOf(typed, conjugate) <= TOLERANCE,
    };
    update();
  }

  function update() {
    const l = language;
    const unit = core.quatNormalize(quat);
    setObjectRotation(body, core.matrixFromQuat(unit));
    const count = operation === 'norm' ? 1 : 4;
    answerFields.forEach((field, i) => {
      const box = shell.$(`[data-answer-box="${NAMES[i]}"]`);
      box.hidden = i >= count;
      box.querySelector('span').textContent = count === 1 ? '‖q‖' : NAMES[i];
    });

    const verdict = readout('verdict');
    verdict.dataset.correct = checked ? String(checked.right) : '';
    const norm = core.quatNorm(quat);
    if (!checked) verdict.textContent = '';
    else if (checked.right) verdict.textContent = t('quaternionCalculator.right', l);
    else if (checked.conjugateForInverse)
      verdict.textContent = t('quaternionCalculator.conjugateForInverse', l, {
        norm2: formatNumber(norm * norm, l, 4),
      });
    else verdict.textContent = t('quaternionCalculator.wrong', l, { gap: formatNumber(checked.gap, l, 4) });
    // the core's value only once the student has checked one of their own
    readout('core').textContent = checked
      ? t('quaternionCalculator.coreValue', l, {
          value: count === 1 ? formatNumber(checked.expected[0], l, 4) : formatVector(checked.expected, l, 4),
        })
      : '';

    const conjugate = core.quatConjugate(quat);
    const inverse = core.quatInverse(quat);
    readout('compare').textContent = t('quaternionCalculator.compare', l, {
      conjugate: formatVector(conjugate, l, 4),
      inverse: formatVector(inverse, l, 4),
      norm2: formatNumber(norm * norm, l, 4),
    });
    const isUnit = core.isUnitQuat(quat, 1e-9);
    if (prediction.revealed) prediction.judge((prediction.committed === 'yes') === isUnit);
    compare.dataset.reveal = prediction.revealed ? 'shown' : 'hidden';
    compare.dataset.values = JSON.stringify({
      quat,
      operation,
      conjugate,
      norm,
      inverse,
      normalized: unit,
      isUnit,
      checked,
    });
    view.requestRender();
    if (prediction.revealed && checked?.right) done = true;
    stepGoal?.setDone(done);
    save({ quat: [...quat], operation, done });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    prediction.setLanguage(next);
    stepGoal?.setLanguage(next);
    const labels = {
      quat: 'quaternionCalculator.quat',
      operation: 'quaternionCalculator.operation',
      answer: 'quaternionCalculator.answer',
    };
    for (const [name, key] of Object.entries(labels))
      shell.$(`[data-label="${name}"]`).textContent = t(key, next);
    const operationWords = {
      conjugate: 'quaternionCalculator.op.conjugate',
      norm: 'quaternionCalculator.op.norm',
      inverse: 'quaternionCalculator.op.inverse',
      normalize: 'quaternionCalculator.op.normalize',
    };
    for (const name of OPERATIONS) shell.$(`[data-op="${name}"]`).textContent = t(operationWords[name], next);
    shell.$('[data-action="check"]').textContent = t('quaternionCalculator.check', next);
    update();
  }

  setLanguage(lang);
  return { setLanguage, destroy: shell.destroy };
}
