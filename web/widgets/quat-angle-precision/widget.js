import { makeArrow, pointArrow } from '../../scene/arrow.js';
import { makePoint } from '../../scene/point-marker.js';
import { ACCENT } from '../../scene/colors.js';
import { makeFrameAxes } from '../../scene/frame-axes.js';
import { makeUnitSphere } from '../../scene/unit-sphere.js';
import { AngleInput } from '../../controls/angle-input/angle-input.js';
import { makeAxisInput } from '../../controls/axis-input/axis-input.js';
import { Prediction } from '../../controls/prediction/prediction.js';
import { StepGoal } from '../../controls/step-goal/step-goal.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { formatError, formatNumber } from '../../controls/format/format.js';
import { renderTex } from '../../content/tex.js';
import { t } from '../../i18n/i18n.js';
import './quat-angle-precision.css';

const RECIPES = ['acos', 'atan2'];
const RECIPE_LABELS = { acos: 'quatAngle.pickAcos', atan2: 'quatAngle.pickAtan2' };
const COLORS = { acos: '#c2410c', atan2: '#1f5fd6' };
const COLORS_3D = { acos: 0xc2410c, atan2: 0x1f5fd6 };
/** the plot's exponents: θ from 10⁻¹² to 1 */
const LOW = -12;
const HIGH = 0;
const SAMPLES = 61;
/** the plot's error scale: log₁₀ of the relative error, an exact reading drawn at the floor */
const FLOOR = -17;
const CEILING = 1;
/** where the answer is decided: θ = 10⁻⁶ */
const PROBE = 1e-6;
/** the plot's drawing box (SVG user units) and margins */
const W = 600;
const H = 200;
const LEFT = 52;
const RIGHT = 10;
const TOP = 10;
const BOTTOM = 26;

const SUPERSCRIPTS = {
  '-': '⁻',
  0: '⁰',
  1: '¹',
  2: '²',
  3: '³',
  4: '⁴',
  5: '⁵',
  6: '⁶',
  7: '⁷',
  8: '⁸',
  9: '⁹',
};
/** 10 to an integer power, as printed: 10⁻¹², 1 */
const powerOfTen = (e) => (e === 0 ? '1' : `10${[...String(e)].map((c) => SUPERSCRIPTS[c]).join('')}`);

/** a number with `digits` significant digits, in the readout's language */
function significant(value, lang, digits) {
  const text =
    value === 0
      ? '0'
      : Math.abs(value) >= 1e-3
        ? value.toFixed(Math.max(0, digits - 1 - Math.floor(Math.log10(Math.abs(value)))))
        : value.toExponential(digits - 1);
  return (lang === 'fr' ? text.replace('.', ',') : text).replace('-', '−');
}

/**
 * The slide's θ = 2 cos⁻¹ w next to θ = 2 atan2(|v|, w), near the identity: q = core.quatFromAxisAngle(u, θ) for
 * θ = 10^exponent, read back by core.angleFromQuatByAcos and core.angleFromQuatByAtan2. The relative errors show
 * now, and for every θ from 10⁻¹² to 1 on a log–log plot; the scene magnifies θu 1/θ times, so that the exact point
 * sits at u and each reading where it lands. The student first says which reading loses its digits; the readings
 * stay hidden until then, and the verdict is what the core's readings at θ = 10⁻⁶ say.
 * Props and their defaults: props.js. Saved: { axis, exponent, done }.
 */
export function mount(host, { core, props, lang, saved, save }) {
  let done = saved?.done === true;
  let axis = props.axis;
  let exponent = props.exponent;
  let language = lang;

  const shell = widgetShell(host, {
    name: 'quat-angle-precision',
    title: 'quatAngle.title',
    hint: 'quatAngle.hint',
    sceneLabel: 'quatAngle.scene',
    camera: [1.6, -2.6, 1.5],
    layout: `
    <div class="goal-box"></div>
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <div class="controls-readout">
      <div class="precision-inputs"><div class="exponent-slot"></div><div class="axis-slot"></div></div>
      <div class="readout-column"><p class="readout-formula" data-readout="truth"></p></div>
    </div>
    <div class="prediction-box"></div>
    <div class="precision-results" data-reveal="hidden">
      <table class="precision-table">
        <thead><tr><th scope="col" data-label="recipe"></th><th scope="col" data-label="value"></th>
          <th scope="col" data-label="error"></th><th scope="col" data-label="digits"></th></tr></thead>
        <tbody>${RECIPES.map(
          (recipe) => `<tr data-recipe="${recipe}"><th scope="row"></th><td data-cell="value"></td>
            <td data-cell="error"></td><td data-cell="digits"></td></tr>`,
        ).join('')}</tbody>
      </table>
      <figure class="precision-figure"><svg class="precision-plot" viewBox="0 0 ${W} ${H}" role="img"></svg>
        <figcaption data-label="plot"></figcaption></figure>
      <p class="readout-line" data-label="why"></p>
    </div>`,
  });
  const readout = (name) => shell.$(`[data-readout="${name}"]`);
  const results = shell.$('.precision-results');
  const svg = shell.$('.precision-plot');

  const { view } = shell;
  const axisArrow = makeArrow([1, 0, 0], { length: 1.5, radius: 0.02, color: ACCENT });
  const exact = makePoint({ label: 'θu', radius: 0.06 });
  // the readings a little larger than the exact point, so that a reading on it shows as a ring around it
  const readings = Object.fromEntries(
    RECIPES.map((recipe, i) => [recipe, makePoint({ color: COLORS_3D[recipe], radius: 0.085 + 0.03 * i })]),
  );
  for (const [i, r] of RECIPES.entries()) {
    readings[r].traverse((node) => {
      if (node.isMesh) {
        node.material.transparent = true;
        node.material.opacity = 0.45 - 0.1 * i;
        node.material.depthWrite = false;
      }
    });
  }
  view.scene.add(
    makeFrameAxes({ labelHeight: 0.18, opacity: 0.35 }),
    makeUnitSphere({ opacity: 0.1 }),
    axisArrow,
    exact,
    ...Object.values(readings),
  );

  const exponentInput = new AngleInput({
    labelHtml: renderTex('\\log_{10}\\theta'),
    labelText: 'log₁₀ θ',
    spoken: (l) => t('quatAngle.exponentSpoken', l),
    lang,
    value: exponent,
    min: LOW,
    max: HIGH,
    step: 0.1,
    digits: 1,
    unit: '',
    name: 'exponent',
    messages: { empty: 'quatAngle.empty', range: 'quatAngle.range', unit: 'quatAngle.unit' },
    onChange: (value) => {
      exponent = value;
      update();
    },
  });
  shell.$('.exponent-slot').append(exponentInput.element);
  const axisInput = makeAxisInput({
    lang,
    value: axis,
    onChange: (next) => {
      axis = next;
      update();
    },
  });
  shell.$('.axis-slot').append(axisInput.element);

  const prediction = new Prediction({
    lang,
    name: 'losing-recipe',
    question: 'quatAngle.question',
    choices: [
      { value: 'acos', label: 'quatAngle.pickAcos' },
      { value: 'atan2', label: 'quatAngle.pickAtan2' },
      { value: 'neither', label: 'quatAngle.pickNeither' },
    ],
    onCommit: () => update(),
    onReset: () => update(),
  });
  shell.$('.prediction-box').append(prediction.element);
  // the step's goal, when the lesson gives it here: reached once the student has guessed and seen the result
  const stepGoal = props.goal ? new StepGoal({ lang, text: props.goal }) : null;
  if (stepGoal) shell.$('.goal-box').append(stepGoal.element);

  /** both readings of the rotation by θ about the axis, and their relative errors */
  function read(theta) {
    const q = core.quatFromAxisAngle(axis, theta);
    const values = { acos: core.angleFromQuatByAcos(q), atan2: core.angleFromQuatByAtan2(q) };
    const errors = Object.fromEntries(RECIPES.map((r) => [r, Math.abs(values[r] - theta) / theta]));
    return { q, values, errors };
  }

  /** the reading that loses its digits near the identity, by the core's readings at θ = 10⁻⁶ */
  function answer() {
    const { errors } = read(PROBE);
    if (errors.acos > 1e3 * Math.max(errors.atan2, 1e-16)) return 'acos';
    if (errors.atan2 > 1e3 * Math.max(errors.acos, 1e-16)) return 'atan2';
    return 'neither';
  }

  function plot() {
    const x = (e) => LEFT + ((W - LEFT - RIGHT) * (e - LOW)) / (HIGH - LOW);
    const y = (logError) => TOP + ((H - TOP - BOTTOM) * (CEILING - logError)) / (CEILING - FLOOR);
    const series = Object.fromEntries(RECIPES.map((r) => [r, []]));
    for (let k = 0; k < SAMPLES; k++) {
      const e = LOW + ((HIGH - LOW) * k) / (SAMPLES - 1);
      const { errors } = read(10 ** e);
      for (const r of RECIPES) {
        const logError = errors[r] > 0 ? Math.max(FLOOR, Math.min(CEILING, Math.log10(errors[r]))) : FLOOR;
        series[r].push(`${x(e).toFixed(1)},${y(logError).toFixed(1)}`);
      }
    }
    const ticksX = [-12, -9, -6, -3, 0];
    const ticksY = [0, -4, -8, -12, -16];
    svg.innerHTML = `
      <line class="grid" x1="${LEFT}" x2="${LEFT}" y1="${TOP}" y2="${H - BOTTOM}"/>
      <line class="grid" x1="${LEFT}" x2="${W - RIGHT}" y1="${H - BOTTOM}" y2="${H - BOTTOM}"/>
      ${ticksX
        .map(
          (e) =>
            `<text x="${x(e)}" y="${H - 8}" text-anchor="${e === HIGH ? 'end' : 'middle'}">${powerOfTen(e)}</text>`,
        )
        .join('')}
      ${ticksY.map((l) => `<text x="${LEFT - 5}" y="${y(l) + 4}" text-anchor="end">${powerOfTen(l)}</text>`).join('')}
      ${RECIPES.map(
        (r, i) => `<polyline data-series="${r}" stroke="${COLORS[r]}" points="${series[r].join(' ')}"/>
          <text x="${W - RIGHT - 150}" y="${TOP + 16 + 16 * i}" style="fill:${COLORS[r]}">${t(RECIPE_LABELS[r], language)}</text>`,
      ).join('')}
      <line class="cursor" x1="${x(exponent)}" x2="${x(exponent)}" y1="${TOP}" y2="${H - BOTTOM}"/>`;
    svg.setAttribute('aria-label', t('quatAngle.plot', language));
  }

  function update() {
    const theta = 10 ** exponent;
    const { q, values, errors } = read(theta);
    const u = core.quatNormalize([0, ...axis]).slice(1); // the unit axis the core turned about
    const v = Math.hypot(q[1], q[2], q[3]);
    readout('truth').textContent = t('quatAngle.truth', language, {
      theta: significant(theta, language, 4),
      w: significant(q[0], language, 17),
      v: significant(v, language, 17),
    });

    // the scene, magnified 1/θ times: θu at u, each reading θ̂u at (θ̂/θ)u (kept within the picture)
    const shown = prediction.revealed;
    const along = (scale) => u.map((c) => c * Math.max(0, Math.min(2, scale)));
    exact.position.set(...u);
    for (const r of RECIPES) {
      readings[r].position.set(...along(values[r] / theta));
      readings[r].visible = shown;
    }
    pointArrow(axisArrow, u);

    for (const r of RECIPES) {
      const row = shell.$(`[data-recipe="${r}"]`);
      row.querySelector('[data-cell="value"]').textContent = significant(values[r], language, 12);
      row.querySelector('[data-cell="error"]').textContent = formatError(errors[r], language);
      const digits = errors[r] > 0 ? Math.max(0, -Math.log10(errors[r])) : 16;
      row.querySelector('[data-cell="digits"]').textContent =
        errors[r] > 0 ? formatNumber(digits, language, 0) : '≥ 16';
    }
    plot();
    if (shown) prediction.judge(prediction.committed === answer());
    results.dataset.reveal = shown ? 'shown' : 'hidden';
    results.dataset.values = JSON.stringify({
      axis: u,
      exponent,
      theta,
      q,
      values,
      errors,
      answer: answer(),
    });
    view.requestRender();
    if (prediction.revealed) done = true;
    stepGoal?.setDone(done);
    save({ axis: [...axis], exponent, done });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    const labels = {
      recipe: 'quatAngle.recipe',
      value: 'quatAngle.value',
      error: 'quatAngle.error',
      digits: 'quatAngle.digits',
      plot: 'quatAngle.plot',
      why: 'quatAngle.why',
    };
    for (const [name, key] of Object.entries(labels))
      shell.$(`[data-label="${name}"]`).textContent = t(key, next);
    for (const r of RECIPES) shell.$(`[data-recipe="${r}"] th`).textContent = t(RECIPE_LABELS[r], next);
    exponentInput.setLanguage(next);
    axisInput.setLanguage(next);
    prediction.setLanguage(next);
    stepGoal?.setLanguage(next);
    update();
  }

  setLanguage(lang);
  return { setLanguage, destroy: shell.destroy };
}
