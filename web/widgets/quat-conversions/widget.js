import { makeAsymmetricBody } from '../../scene/body.js';
import { makeArrow, pointArrow } from '../../scene/arrow.js';
import { makeFrameAxes } from '../../scene/frame-axes.js';
import { ACCENT } from '../../scene/colors.js';
import { setObjectRotation } from '../../scene/adapter.js';
import { mountAxisAngle } from '../../controls/axis-angle-input/axis-angle-input.js';
import { MatrixView } from '../../controls/matrix-view/matrix-view.js';
import { Prediction } from '../../controls/prediction/prediction.js';
import { StepGoal } from '../../controls/step-goal/step-goal.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { formatError } from '../../controls/format/format.js';
import { formatSignificant as significant } from '../../controls/format/significant.js';
import { degToRad } from '../../controls/format/units.js';
import { renderTex } from '../../content/tex.js';
import { t } from '../../i18n/i18n.js';
import './quat-conversions.css';

/** R → q, three ways: the slide's w (wrong), the trace formula (right, unstable near 180°), Shepperd's branch */
const TO_QUAT = ['slide', 'trace', 'branch'];
/** q → θ, two ways: the slide's acos(w² − |v|²) and 2 atan2(|v|, w) */
const TO_ANGLE = ['acos', 'atan2'];
/** the buttons towards the half turn, degrees (and 270°, where w < 0) */
const PRESETS = [120, 179, 179.999, 180 - 1e-6, 180, 270];
/** where the prediction is judged: 10⁻³ degree short of the half turn */
const PROBE_DEG = 179.999;
/** the words of the data-label elements */
const LABELS = {
  presets: 'quatConv.presets',
  toQuat: 'quatConv.toQuat',
  formula: 'quatConv.formula',
  result: 'quatConv.result',
  error: 'quatConv.error',
  back: 'quatConv.back',
  formula2: 'quatConv.formula',
  angle: 'quatConv.angle',
  residual: 'quatConv.residual',
  why: 'quatConv.why',
};

const maxAbs = (values) => Math.max(...values.map(Math.abs));

const quatText = (q, lang, digits) =>
  `[${q.map((c) => significant(c, lang, digits)).join(lang === 'fr' ? ' ; ' : ', ')}]`;

/** a degree preset as its button reads: 180° − 10⁻⁶° */
function presetLabel(degrees, lang) {
  if (degrees === 180 - 1e-6) return '180° − 10⁻⁶°';
  const text = String(degrees);
  return `${lang === 'fr' ? text.replace('.', ',') : text}°`;
}

/**
 * Quaternion ↔ matrix, all from the core: q = core.quatFromAxisAngle(u, θ) and R = core.matrixFromQuat(q); R back to
 * a quaternion by the slide's w (core.quatFromMatrixBySlide, the erratum), by the trace (core.quatFromMatrixByTrace:
 * w = √(1 + tr R)/2, then a division by 4w) and by Shepperd's branch (core.quatFromMatrix, which divides by the
 * largest of w, x, y, z: core.quatFromMatrixBranch); each compared with ±q. Then q back to (θ, u = v/|v|): the slide's
 * acos(w² − |v|²) (core.angleFromQuatBySlide) and 2 atan2(|v|, w) (core.angleFromQuatByAtan2), each judged by how far
 * R(θ, u) (core.matrixFromAxisAngle) is from R. The student first says which right formula fails near 180°; the
 * verdict is what the core's errors 10⁻⁶° short of the half turn say.
 * Props and their defaults: props.js. Saved: { axis, angleDeg, done }.
 */
export function mount(host, { core, props, lang, saved, save }) {
  let done = saved?.done === true;
  let axis = props.axis;
  let angleDeg = props.angleDeg;
  let language = lang;

  const shell = widgetShell(host, {
    name: 'quat-conversions',
    title: 'quatConv.title',
    hint: 'quatConv.hint',
    sceneLabel: 'quatConv.scene',
    layout: `
    <div class="goal-box"></div>
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <div class="controls-readout">
      <div class="conv-inputs">
        <div class="angle-slot"></div>
        <p class="readout-line" data-label="presets"></p>
        <div class="conv-presets">${PRESETS.map(
          (d, i) => `<button type="button" data-preset="${i}"></button>`,
        ).join('')}</div>
        <div class="axis-slot"></div>
      </div>
      <div class="readout-column" aria-live="polite">
        <p class="readout-formula" data-readout="quat"></p>
        <div class="matrix-slot"></div>
      </div>
    </div>
    <div class="prediction-box"></div>
    <div class="conv-results" data-reveal="hidden">
      <p class="readout-line conv-heading" data-label="toQuat"></p>
      <div class="conv-table-box"><table class="conv-table" data-table="to-quat">
        <thead><tr><th scope="col" data-label="formula"></th><th scope="col" data-label="error"></th>
          <th scope="col" data-label="result"></th></tr></thead>
        <tbody>${TO_QUAT.map(
          (f) =>
            `<tr data-formula="${f}"><th scope="row"></th><td data-cell="error"></td><td data-cell="q"></td></tr>`,
        ).join('')}</tbody>
      </table></div>
      <p class="readout-line conv-heading" data-label="back"></p>
      <div class="conv-table-box"><table class="conv-table" data-table="to-angle">
        <thead><tr><th scope="col" data-label="formula2"></th><th scope="col" data-label="angle"></th>
          <th scope="col" data-label="residual"></th></tr></thead>
        <tbody>${TO_ANGLE.map(
          (f) => `<tr data-formula="${f}"><th scope="row"></th><td data-cell="angle"></td>
            <td data-cell="residual"></td></tr>`,
        ).join('')}</tbody>
      </table></div>
      <p class="readout-line" data-readout="noAxis" hidden></p>
      <p class="readout-line" data-label="why"></p>
    </div>`,
  });
  const readout = (name) => shell.$(`[data-readout="${name}"]`);
  const results = shell.$('.conv-results');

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
      labelHtml: renderTex('\\theta'),
      labelText: 'θ',
      spoken: (l) => t('quatConv.angleSpoken', l),
      value: angleDeg,
      min: 0,
      max: 360,
      step: 0.5,
      digits: 6,
      name: 'theta',
    },
    onAngle: (degrees) => {
      angleDeg = degrees;
      update();
    },
  });
  const { angleInput } = axisAngle;
  for (const button of shell.$$('[data-preset]'))
    button.addEventListener('click', () => {
      angleDeg = PRESETS[Number(button.dataset.preset)];
      angleInput.show(angleDeg);
      update();
    });

  const matrixView = new MatrixView({ nameTex: 'R', name: 'R', lang });
  shell.$('.matrix-slot').append(matrixView.element);

  const prediction = new Prediction({
    lang,
    name: 'unstable-formula',
    question: 'quatConv.question',
    choices: [
      { value: 'trace', label: 'quatConv.pickTrace' },
      { value: 'branch', label: 'quatConv.pickBranch' },
      { value: 'neither', label: 'quatConv.pickNeither' },
    ],
    onCommit: () => update(),
    onReset: () => update(),
  });
  shell.$('.prediction-box').append(prediction.element);
  const stepGoal = props.goal ? new StepGoal({ lang, text: props.goal }) : null;
  if (stepGoal) shell.$('.goal-box').append(stepGoal.element);

  /**
   * R back to a quaternion by one formula, and its distance to the nearer of ±q (R cannot tell them apart).
   * A formula may divide by zero (the trace one at 180°): the core then refuses or gives a non-finite number.
   */
  function toQuat(formula, R, q) {
    let result;
    try {
      result =
        formula === 'slide'
          ? core.quatFromMatrixBySlide(R)
          : formula === 'trace'
            ? core.quatFromMatrixByTrace(R)
            : core.quatFromMatrix(R);
    } catch (error) {
      return { q: null, error: null, refused: String(error.message ?? error) };
    }
    if (!result.every(Number.isFinite)) return { q: result, error: null, refused: 'notFinite' };
    const error = Math.min(maxAbs(result.map((c, i) => c - q[i])), maxAbs(result.map((c, i) => c + q[i])));
    return { q: result, error, refused: null };
  }

  /** every reading of the rotation by `degrees` about the axis */
  function read(degrees) {
    const q = core.quatFromAxisAngle(axis, degToRad(degrees));
    const R = core.matrixFromQuat(q);
    const toQuats = Object.fromEntries(TO_QUAT.map((f) => [f, toQuat(f, R, q)]));
    return { q, R, toQuats };
  }

  /** the right formula that fails near the half turn, by the core's errors 10⁻³° short of it */
  function answer() {
    const { toQuats } = read(PROBE_DEG);
    const bad = (r) => (r.error === null ? Infinity : r.error);
    const trace = bad(toQuats.trace);
    const branch = bad(toQuats.branch);
    if (trace > 1e3 * Math.max(branch, 1e-16)) return 'trace';
    if (branch > 1e3 * Math.max(trace, 1e-16)) return 'branch';
    return 'neither';
  }

  function update() {
    const { q, R, toQuats } = read(angleDeg);
    const trace = R[0] + R[4] + R[8];
    readout('quat').textContent = t('quatConv.quat', language, {
      q: quatText(q, language, 6),
      trace: significant(trace, language, 12),
    });
    matrixView.update(R);
    const branch = core.quatFromMatrixBranch(R);
    for (const f of TO_QUAT) {
      const row = shell.$(`[data-table="to-quat"] [data-formula="${f}"]`);
      const r = toQuats[f];
      if (f === 'branch')
        row.querySelector('th').textContent = t('quatConv.branch', language, { letter: branch });
      row.querySelector('[data-cell="q"]').textContent =
        r.refused === null
          ? quatText(r.q, language, 7)
          : r.refused === 'notFinite'
            ? t('quatConv.notFinite', language)
            : t('quatConv.refused', language);
      row.querySelector('[data-cell="error"]').textContent =
        r.error === null ? '—' : formatError(r.error, language);
    }

    // back to (θ, u): u = v/|v| from the core, when v is not zero
    const vNorm = core.quatNorm([0, q[1], q[2], q[3]]);
    const u = vNorm > 0 ? core.quatNormalize([0, q[1], q[2], q[3]]).slice(1) : null;
    const angles = { acos: core.angleFromQuatBySlide(q), atan2: core.angleFromQuatByAtan2(q) };
    const residuals = Object.fromEntries(
      TO_ANGLE.map((f) => [
        f,
        u === null ? null : maxAbs(core.matrixFromAxisAngle(u, angles[f]).map((c, i) => c - R[i])),
      ]),
    );
    for (const f of TO_ANGLE) {
      const row = shell.$(`[data-table="to-angle"] [data-formula="${f}"]`);
      row.querySelector('[data-cell="angle"]').textContent =
        `${significant((angles[f] * 180) / Math.PI, language, 9)}°`;
      row.querySelector('[data-cell="residual"]').textContent =
        residuals[f] === null ? '—' : formatError(residuals[f], language);
    }
    readout('noAxis').hidden = u !== null;

    setObjectRotation(body, R);
    if (u) pointArrow(axisArrow, u);
    axisArrow.visible = u !== null;
    view.requestRender();

    const shown = prediction.revealed;
    const expected = shown ? answer() : null;
    if (shown) prediction.judge(prediction.committed === expected);
    results.dataset.reveal = shown ? 'shown' : 'hidden';
    results.dataset.values = JSON.stringify({
      axis: [...axis],
      angleDeg,
      q,
      matrix: R,
      trace,
      toQuat: toQuats,
      branch,
      unitAxis: u,
      angles,
      residuals,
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
    for (const button of shell.$$('[data-preset]'))
      button.textContent = presetLabel(PRESETS[Number(button.dataset.preset)], next);
    shell.$('[data-table="to-quat"] [data-formula="slide"] th').textContent = t('quatConv.slide', next);
    shell.$('[data-table="to-quat"] [data-formula="trace"] th').textContent = t('quatConv.trace', next);
    shell.$('[data-table="to-angle"] [data-formula="acos"] th').textContent = t('quatConv.acos', next);
    shell.$('[data-table="to-angle"] [data-formula="atan2"] th').textContent = t('quatConv.atan2', next);
    readout('noAxis').textContent = t('quatConv.noAxis', next);
    axisAngle.setLanguage(next);
    matrixView.setLanguage(next);
    prediction.setLanguage(next);
    stepGoal?.setLanguage(next);
    update();
  }

  setLanguage(lang);
  return { setLanguage, destroy: shell.destroy };
}
