import { makeFrameAxes } from '../../scene/frame-axes.js';
import { makeAsymmetricBody } from '../../scene/body.js';
import { makeGhostBody } from '../../scene/ghost.js';
import { setObjectRotation } from '../../scene/adapter.js';
import { CurvePlot } from '../../controls/curve-plot/curve-plot.js';
import { Prediction } from '../../controls/prediction/prediction.js';
import { StepGoal } from '../../controls/step-goal/step-goal.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { formatError, formatNumber } from '../../controls/format/format.js';
import { t } from '../../i18n/i18n.js';
import './interpolation-formula.css';

/** q₀, a rotation of 1 rad about x: not the identity, so that q₀·q₁ is rounded like any sum of products */
const START_AXIS = [1, 0, 0];
const START_ANGLE = 1;
/** the slider's and the plot's exponents of θ: 10⁻¹² to 1 rad, by halves */
const LOW = -12;
const HIGH = 0;
const STEP = 0.5;
/** the plot's error scale: log₁₀ of the relative error, an exact result drawn at the floor */
const FLOOR = -17;
/** the prediction's answers, by the exponent they stand for */
const ANSWERS = { e4: -4, e8: -8, e12: -12 };

const exponents = Array.from({ length: (HIGH - LOW) / STEP + 1 }, (_, k) => LOW + k * STEP);

/**
 * SLERP's two forms, and its degenerate case: q₀ fixed, q₁ = q₀·core.quatFromAxisAngle(axis, θ) with θ = 10^e rad.
 * At t, the sine formula as it stands (core.slerpNaive: Ω = arccos(q₀·q₁), no small-angle care), the lecture's power
 * form (core.slerpByPower) and the core's slerp (which falls back to NLERP for a tiny Ω) are each compared with the
 * exact point q₀·quatFromAxisAngle(axis, tθ), made without any cancellation; their errors are shown relative to the
 * distance |q₁ − q₀|: all stay at the level of the rounding of q₁ itself while the sine formula gives a result, since
 * sin(tΩ)/sin Ω hardly depends on Ω when Ω is small. What collapses is Ω as the formula reads it, arccos(q₀·q₁), beside
 * the core's atan2 (core.geodesicAngle / 2): both relative errors now and on a log–log plot over θ. The student first says from which θ the sine formula gives
 * no result (where core.slerpNaive refuses 0/0); the numbers wait until then.
 * Props and their defaults: props.js. Saved: { exponent, done }.
 */
export function mount(host, { core, props, lang, saved, save }) {
  let done = saved?.done === true;
  let exponent = props.exponent;
  let language = lang;
  const { axis, t: progress } = props;

  const shell = widgetShell(host, {
    name: 'interpolation-formula',
    title: 'slerpFormula.title',
    hint: 'slerpFormula.hint',
    sceneLabel: 'slerpFormula.scene',
    camera: [2.4, -2.2, 1.5],
    layout: `
    <div class="goal-box"></div>
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <label class="formula-exponent"><span data-label="exponent"></span>
      <input type="range" data-input="exponent" min="${LOW}" max="${HIGH}" step="${STEP}"></label>
    <p class="readout-line" data-readout="setting"></p>
    <div class="prediction-box"></div>
    <div class="formula-results" data-reveal="hidden">
      <p class="readout-line" data-readout="naive"></p>
      <p class="readout-line" data-readout="power"></p>
      <p class="readout-line" data-readout="core"></p>
      <p class="readout-line" data-readout="omegaAcos"></p>
      <p class="readout-line" data-readout="omegaAtan2"></p>
      <figure class="formula-plot"><div class="plot-slot"></div>
        <ul class="curve-legend">
          <li class="series-a" data-label="legendAcos"></li>
          <li class="series-c" data-label="legendAtan2"></li>
        </ul></figure>
    </div>`,
  });
  const readout = (name) => shell.$(`[data-readout="${name}"]`);
  const results = shell.$('.formula-results');
  const exponentInput = shell.$('[data-input="exponent"]');

  const { view } = shell;
  const body = makeAsymmetricBody();
  const ghost = makeGhostBody({ color: 0x1f6fd1 });
  view.scene.add(makeFrameAxes({ labelHeight: 0.18, opacity: 0.45 }), body, ghost);

  const plot = new CurvePlot({ name: 'errors' });
  shell.$('.plot-slot').append(plot.element);

  const prediction = new Prediction({
    lang,
    name: 'formula-fails',
    question: 'slerpFormula.question',
    choices: [
      { value: 'e4', label: 'slerpFormula.e4' },
      { value: 'e8', label: 'slerpFormula.e8' },
      { value: 'e12', label: 'slerpFormula.e12' },
      { value: 'never', label: 'slerpFormula.never' },
    ],
    onCommit: () => update(),
    onReset: () => update(),
  });
  shell.$('.prediction-box').append(prediction.element);
  // the step's goal, when the lesson gives it here: reached once the student has guessed and seen the result
  const stepGoal = props.goal ? new StepGoal({ lang, text: props.goal }) : null;
  if (stepGoal) shell.$('.goal-box').append(stepGoal.element);

  exponentInput.addEventListener('input', () => {
    exponent = Number(exponentInput.value);
    update();
  });

  const q0 = core.quatFromAxisAngle(START_AXIS, START_ANGLE);
  const minus = (a, b) =>
    core.quatAdd(
      a,
      b.map((c) => -c),
    );
  /** the textbook formula at this pair, or null where it refuses 0/0 */
  const naiveAt = (q1, s) => {
    try {
      return core.slerpNaive(q0, q1, s);
    } catch {
      return null;
    }
  };

  /** Every number at θ = 10^e: the three results, their errors relative to |q₁ − q₀|, Ω read both ways. */
  function measure(e) {
    const theta = 10 ** e;
    const q1 = core.quatMultiply(q0, core.quatFromAxisAngle(axis, theta));
    const exact = core.quatMultiply(q0, core.quatFromAxisAngle(axis, progress * theta));
    const distance = core.quatNorm(minus(q1, q0));
    const error = (q) => (q === null ? null : core.quatNorm(minus(q, exact)));
    const naive = naiveAt(q1, progress);
    const power = core.slerpByPower(q0, q1, progress);
    const slerp = core.slerp(q0, q1, progress);
    // q₀·q₁ is the w of q₀* q₁, the turn from q₀ to q₁: its angle by 2 arccos w is 2Ω
    const omegaAcos = core.angleFromQuatByAcos(core.quatMultiply(core.quatConjugate(q0), q1)) / 2;
    const omegaAtan2 = core.geodesicAngle(q0, q1) / 2;
    return {
      exponent: e,
      theta,
      q1,
      exact,
      distance,
      naive,
      power,
      slerp,
      errors: { naive: error(naive), power: error(power), slerp: error(slerp) },
      omegaAcos,
      omegaAtan2,
    };
  }

  const curve = exponents.map(measure);
  // the answer, from the core: the largest θ of the slider's range at which the sine formula refuses 0/0
  const failing = curve.filter((m) => m.naive === null).map((m) => m.exponent);
  const firstFailure = failing.length ? Math.max(...failing) : null;
  const answer =
    firstFailure === null
      ? 'never'
      : Object.keys(ANSWERS).reduce((best, key) =>
          Math.abs(ANSWERS[key] - firstFailure) < Math.abs(ANSWERS[best] - firstFailure) ? key : best,
        );
  /** log₁₀ of Ω's relative error read one way, an exact reading drawn at the floor */
  const logOmegaError = (m, which) => {
    const omega = m.theta / 2;
    const err = Math.abs(m[which] - omega) / omega;
    return Math.max(FLOOR, err > 0 ? Math.log10(err) : FLOOR);
  };

  function update() {
    const m = measure(exponent);
    setObjectRotation(body, core.matrixFromQuat(m.slerp));
    setObjectRotation(ghost, core.matrixFromQuat(m.q1));
    exponentInput.value = String(exponent);
    exponentInput.setAttribute('aria-valuetext', String(exponent));
    const omega = m.theta / 2;
    const relativeText = (err) => formatError(err / m.distance, language);
    readout('setting').textContent = t('slerpFormula.setting', language, {
      theta: formatError(m.theta, language),
      omega: formatError(omega, language),
      t: formatNumber(progress, language, 2),
    });
    readout('naive').textContent =
      m.naive === null
        ? t('slerpFormula.naiveFails', language)
        : t('slerpFormula.naive', language, {
            error: formatError(m.errors.naive, language),
            relative: relativeText(m.errors.naive),
          });
    readout('power').textContent = t('slerpFormula.power', language, {
      error: formatError(m.errors.power, language),
      relative: relativeText(m.errors.power),
    });
    readout('core').textContent = t('slerpFormula.core', language, {
      error: formatError(m.errors.slerp, language),
      relative: relativeText(m.errors.slerp),
    });
    readout('omegaAcos').textContent = t('slerpFormula.omegaAcos', language, {
      value: formatError(m.omegaAcos, language),
      error: formatError(Math.abs(m.omegaAcos - omega) / omega, language),
    });
    readout('omegaAtan2').textContent = t('slerpFormula.omegaAtan2', language, {
      value: formatError(m.omegaAtan2, language),
      error: formatError(Math.abs(m.omegaAtan2 - omega) / omega, language),
    });
    plot.draw({
      x: {
        min: LOW,
        max: HIGH,
        name: t('slerpFormula.thetaAxis', language),
        ticks: [-12, -8, -4, 0].map((v) => ({ at: v, text: formatNumber(v, language, 0) })),
      },
      y: {
        min: FLOOR,
        max: 0,
        name: t('slerpFormula.errorAxis', language),
        ticks: [-16, -12, -8, -4, 0].map((v) => ({
          at: v,
          text: formatNumber(v, language, 0),
        })),
      },
      series: [
        { name: 'acos', kind: 'a', points: curve.map((c) => [c.exponent, logOmegaError(c, 'omegaAcos')]) },
        { name: 'atan2', kind: 'c', points: curve.map((c) => [c.exponent, logOmegaError(c, 'omegaAtan2')]) },
      ],
      marks: [exponent],
    });

    if (prediction.revealed) prediction.judge(prediction.committed === answer);
    results.dataset.reveal = prediction.revealed ? 'shown' : 'hidden';
    results.dataset.values = JSON.stringify({
      ...m,
      t: progress,
      q0,
      firstFailure,
      answer,
      omegaErrors: curve.map((c) => ({
        exponent: c.exponent,
        acos: Math.abs(c.omegaAcos - c.theta / 2) / (c.theta / 2),
        atan2: Math.abs(c.omegaAtan2 - c.theta / 2) / (c.theta / 2),
      })),
    });
    view.requestRender();
    if (prediction.revealed) done = true;
    stepGoal?.setDone(done);
    save({ exponent, done });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    prediction.setLanguage(next);
    stepGoal?.setLanguage(next);
    shell.$('[data-label="exponent"]').textContent = t('slerpFormula.exponentLabel', next);
    shell.$('[data-label="legendAcos"]').textContent = t('slerpFormula.legendAcos', next);
    shell.$('[data-label="legendAtan2"]').textContent = t('slerpFormula.legendAtan2', next);
    exponentInput.setAttribute('aria-label', t('slerpFormula.exponentSpoken', next));
    plot.setLabel(t('slerpFormula.plot', next));
    update();
  }

  setLanguage(lang);
  return { setLanguage, destroy: shell.destroy };
}
