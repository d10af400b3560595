import { Group } from 'three';
import { makeFrameAxes } from '../../scene/frame-axes.js';
import { makeAsymmetricBody } from '../../scene/body.js';
import { makeArrow } from '../../scene/arrow.js';
import { disposeObject } from '../../scene/angle-arc.js';
import { ACCENT } from '../../scene/colors.js';
import { setObjectLinearMap } from '../../scene/adapter.js';
import { MatrixInput } from '../../controls/matrix-input/matrix-input.js';
import { mountAxisAngle } from '../../controls/axis-angle-input/axis-angle-input.js';
import { Prediction } from '../../controls/prediction/prediction.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { formatError, formatNumber } from '../../controls/format/format.js';
import { formatVector } from '../../controls/format/format-vector.js';
import { formatSignificant as significant } from '../../controls/format/significant.js';
import { t } from '../../i18n/i18n.js';
import './axis-angle-recovery.css';

/** the presets' angles, radians: near 0, small, ordinary, near π, π */
const PRESETS = {
  tiny: 1e-7,
  small: 1e-4,
  generic: Math.PI / 3,
  nearHalf: Math.PI - 1e-7,
  half: Math.PI,
};
const RECIPE_LABELS = { trace: 'recovery.trace', atan2: 'recovery.atan2' };
const RECIPES = Object.keys(RECIPE_LABELS);
const PRESET_LABELS = {
  tiny: 'recovery.preset.tiny',
  small: 'recovery.preset.small',
  generic: 'recovery.preset.generic',
  nearHalf: 'recovery.preset.nearHalf',
  half: 'recovery.preset.half',
};
const CHOICE_LABELS = {
  trace: 'recovery.choice.trace',
  atan2: 'recovery.choice.atan2',
  same: 'recovery.choice.same',
};
/** the words of the data-label elements */
const LABELS = {
  presets: 'recovery.presets',
  typed: 'recovery.typed',
  recipe: 'recovery.recipe',
  angle: 'recovery.angle',
  axis: 'recovery.axis',
  error: 'recovery.error',
  residual: 'recovery.residual',
};

const maxAbs = (m) => Math.max(...m.map(Math.abs));

/**
 * Back from a matrix M to (θ, u), two ways, both from the core: the naive recipe core.axisAngleByTrace
 * (θ = arccos((tr M − 1)/2), axis from the antisymmetric part divided by 2 sin θ, undefined where sin θ = 0) and the
 * robust core.axisAngleByAtan2 (θ = atan2(‖a‖, (tr M − 1)/2), axis from the symmetric part near π). M is a preset
 * R(θ, u) built by core.matrixFromAxisAngle (then the true θ is known and each recipe's relative error shows) or any
 * typed matrix (then only the residual ‖R(θ̂, û) − M‖ judges). The student first guesses which recipe fails near 0.
 * Props and their defaults: props.js. Saved: { axis, preset }.
 */
export function mount(host, { core, props, lang, save }) {
  let axis = props.axis;
  let preset = props.preset;
  let language = lang;
  /** @type {number | null} the true angle of M, when a preset built it */
  let truth = PRESETS[preset];
  let M = core.matrixFromAxisAngle(axis, truth);

  const shell = widgetShell(host, {
    name: 'axis-angle-recovery',
    title: 'recovery.title',
    sceneLabel: 'recovery.scene',
    layout: `
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <div class="controls-readout">
      <div class="recovery-inputs">
        <p class="readout-line" data-label="presets"></p>
        <div class="recovery-presets">${Object.keys(PRESETS)
          .map((name) => `<button type="button" data-preset="${name}"></button>`)
          .join('')}</div>
        <div class="axis-box"></div>
      </div>
      <div class="readout-column" aria-live="polite">
        <p class="readout-formula" data-readout="parts"></p>
        <div class="prediction-box"></div>
      </div>
    </div>
    <div class="recovery-typed">
      <p class="readout-line" data-label="typed"></p>
      <div class="matrix-box"></div>
      <p class="readout-line recovery-warning" data-readout="defect" hidden></p>
    </div>
    <div class="recovery-results" data-reveal="hidden">
      <table class="recovery-table">
        <thead><tr><th scope="col" data-label="recipe"></th><th scope="col" data-label="angle"></th>
          <th scope="col" data-label="axis"></th><th scope="col" data-label="error"></th>
          <th scope="col" data-label="residual"></th></tr></thead>
        <tbody>${RECIPES.map(
          (recipe) => `<tr data-recipe="${recipe}"><th scope="row"></th><td data-cell="angle"></td>
            <td data-cell="axis"></td><td data-cell="error"></td><td data-cell="residual"></td></tr>`,
        ).join('')}</tbody>
      </table>
    </div>`,
  });
  const results = shell.$('.recovery-results');
  const { view } = shell;
  const body = makeAsymmetricBody();
  const turnedFrame = makeFrameAxes({ index: '′', labelHeight: 0.2 });
  const drawn = new Group();
  view.scene.add(makeFrameAxes({ labelHeight: 0.2, opacity: 0.35, labels: false }), turnedFrame, body, drawn);
  const readout = (name) => shell.$(`[data-readout="${name}"]`);

  const matrixInput = new MatrixInput({
    lang,
    value: M,
    name: 'M',
    onChange: (next) => {
      M = next;
      truth = null;
      preset = null;
      update();
    },
  });
  shell.$('.matrix-box').append(matrixInput.element);
  const { axisInput } = mountAxisAngle({
    lang,
    axis,
    axisSlot: shell.$('.axis-box'),
    onAxis: (next) => {
      axis = next;
      if (preset) choose(preset);
    },
  });

  const prediction = new Prediction({
    lang,
    name: 'worse-recipe',
    question: 'recovery.question',
    choices: Object.entries(CHOICE_LABELS).map(([value, label]) => ({ value, label })),
    onCommit: () => update(),
    onReset: () => update(),
  });
  shell.$('.prediction-box').append(prediction.element);

  /** @param {keyof PRESETS} name */
  function choose(name) {
    preset = name;
    truth = PRESETS[name];
    M = core.matrixFromAxisAngle(axis, truth);
    matrixInput.show(M);
    update();
  }
  for (const button of shell.$$('[data-preset]'))
    button.addEventListener('click', () => choose(button.dataset.preset));

  function update() {
    const defect = core.rotationDefect(M);
    const warning = readout('defect');
    warning.hidden = defect.isRotation;
    warning.textContent = t('recovery.notRotation', language, {
      orth: formatError(defect.orthogonality, language),
      det: formatNumber(defect.determinant, language, 4),
    });
    if (!defect.isRotation) return;
    const trace = M[0] + M[4] + M[8];
    const sinPart = Math.hypot(M[7] - M[5], M[2] - M[6], M[3] - M[1]) / 2;
    readout('parts').textContent = t('recovery.parts', language, {
      trace: significant(trace, language, 16),
      cos: significant((trace - 1) / 2, language, 16),
      sin: significant(sinPart, language, 10),
    });

    const byTrace = core.axisAngleByTrace(M);
    const byAtan2 = core.axisAngleByAtan2(M);
    const readings = { trace: { ...byTrace }, atan2: { ...byAtan2, axisDefined: true } };
    for (const recipe of RECIPES) {
      const r = readings[recipe];
      r.error = truth === null ? null : Math.abs(r.angle - truth) / truth;
      r.residual = r.axisDefined
        ? maxAbs(core.matrixFromAxisAngle(r.axis, r.angle).map((c, i) => c - M[i]))
        : null;
      const row = shell.$(`[data-recipe="${recipe}"]`);
      row.querySelector('[data-cell="angle"]').textContent = significant(r.angle, language, 12);
      row.querySelector('[data-cell="axis"]').textContent = r.axisDefined
        ? formatVector(r.axis, language)
        : t('recovery.undefined', language);
      row.querySelector('[data-cell="error"]').textContent =
        r.error === null ? t('recovery.unknown', language) : formatError(r.error, language);
      row.querySelector('[data-cell="residual"]').textContent =
        r.residual === null ? '—' : formatError(r.residual, language);
    }
    if (prediction.revealed) prediction.judge(prediction.committed === 'trace');
    // the body and frame as M moves them (any linear map), the robust axis, and the naive one once revealed
    setObjectLinearMap(body, M);
    setObjectLinearMap(turnedFrame, M);
    for (const child of [...drawn.children]) {
      drawn.remove(child);
      disposeObject(child);
    }
    if (readings.atan2.angle > 1e-12)
      drawn.add(makeArrow(readings.atan2.axis, { length: 1.35, radius: 0.03, color: ACCENT }));
    if (prediction.revealed && readings.trace.axisDefined && Math.hypot(...readings.trace.axis) > 1e-12)
      drawn.add(makeArrow(readings.trace.axis, { length: 1.2, radius: 0.018, color: 0x6a3d9a }));
    view.requestRender();
    results.dataset.reveal = prediction.revealed ? 'shown' : 'hidden';
    for (const button of shell.$$('[data-preset]'))
      button.setAttribute('aria-pressed', String(button.dataset.preset === preset));
    results.dataset.values = JSON.stringify({ matrix: M, truth, preset, readings, defect });
    save(preset ? { axis: [...axis], preset } : { axis: [...axis] });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    for (const element of shell.$$('[data-label]'))
      element.textContent = t(LABELS[element.dataset.label], next);
    for (const button of shell.$$('[data-preset]'))
      button.textContent = t(PRESET_LABELS[button.dataset.preset], next);
    for (const recipe of RECIPES)
      shell.$(`[data-recipe="${recipe}"] th`).textContent = t(RECIPE_LABELS[recipe], next);
    matrixInput.setLanguage(next);
    axisInput.setLanguage(next);
    prediction.setLanguage(next);
    update();
  }

  setLanguage(lang);
  return { setLanguage, destroy: shell.destroy };
}
