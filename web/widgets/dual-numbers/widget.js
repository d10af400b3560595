import { CurvePlot } from '../../controls/curve-plot/curve-plot.js';
import { Prediction } from '../../controls/prediction/prediction.js';
import { StepGoal } from '../../controls/step-goal/step-goal.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { formatNumber } from '../../controls/format/format.js';
import { readTypedNumber, refusalWords } from '../../controls/number-reader/number-reader.js';
import { t } from '../../i18n/i18n.js';
import { FUNCTIONS } from './props.js';
import './dual-numbers.css';

/** the boxes of the widget: which dual number, which part, the letter it shows */
const FIELDS = [
  { name: 'left-a', number: 'left', part: 0, letter: 'a' },
  { name: 'left-b', number: 'left', part: 1, letter: 'b' },
  { name: 'right-c', number: 'right', part: 0, letter: 'c' },
  { name: 'right-d', number: 'right', part: 1, letter: 'd' },
  { name: 'at-a', number: 'at', part: 0, letter: 'a' },
  { name: 'at-b', number: 'at', part: 1, letter: 'b' },
];
/** the prediction's answers, by the ε part they stand for */
const ANSWERS = { zero: 0, one: 1, two: 2, four: 4 };
/** each function's name in the reader's language */
const FUNCTION_NAMES = {
  sin: 'dualNumbers.sin',
  cos: 'dualNumbers.cos',
  exp: 'dualNumbers.exp',
  sqrt: 'dualNumbers.sqrt',
  square: 'dualNumbers.square',
  inverse: 'dualNumbers.inverse',
};
/** the widget's fixed words, by their data-label */
const LABELS = {
  product: 'dualNumbers.product',
  function: 'dualNumbers.function',
  f: 'dualNumbers.f',
  caption: 'dualNumbers.caption',
  legendCurve: 'dualNumbers.legendCurve',
  legendTangent: 'dualNumbers.legendTangent',
};
/** points of f's graph in the plot */
const SAMPLES = 81;
/** how far the plot reaches on each side of a */
const REACH = 2;

/** f(x) written as the readouts write it */
const FORMULAS = {
  sin: (x) => `sin(${x})`,
  cos: (x) => `cos(${x})`,
  exp: (x) => `exp(${x})`,
  sqrt: (x) => `√(${x})`,
  square: (x) => `(${x})²`,
  inverse: (x) => `1/(${x})`,
};

/** a number with at most four decimals and no trailing zeros, in the reader's language */
function short(value, lang) {
  const text = formatNumber(value, lang, 4);
  return /[.,]/.test(text) ? text.replace(/0+$/, '').replace(/[.,]$/, '') : text;
}
/** a number as a factor: negative ones in brackets */
const factor = (value, lang) => (value < 0 ? `(${short(value, lang)})` : short(value, lang));
/** [x, y] as x + εy (x − ε|y| when y < 0) */
function dualText([x, y], lang) {
  return y < 0 ? `${short(x, lang)} − ε·${short(-y, lang)}` : `${short(x, lang)} + ε·${short(y, lang)}`;
}

/**
 * Dual numbers a + εb with ε² = 0, by computing with them: the product of two of them, the ε² term written out and
 * struck (`core.dualNumberProduct`; bd itself is the real part of the core's product of b and d), and a function of
 * one, f(a + εb) = f(a) + ε f′(a) b (`core.dualNumberApply`): the ε part carries the derivative, drawn as the tangent
 * line at a on f's graph, whose points are the core's f(x + ε·0) and whose slope is the ε part of f(a + ε·1). Every
 * typed number is read by the core's reader. The student first gives the ε part of (2 + ε)² (the core's, judged); the
 * results wait until then.
 * Props and their defaults: props.js. Saved: { left, right, f, at, done }.
 */
export function mount(host, { core, props, lang, saved, save }) {
  let done = saved?.done === true;
  const values = { left: [...props.left], right: [...props.right], at: [...props.at] };
  let fName = props.f;
  let language = lang;

  // a dual number's two boxes as it is written, (□ + ε□); the letter of each box is its name for screen readers
  const box = (field) =>
    `<input type="text" inputmode="decimal" data-field="${field.name}" aria-label="${field.letter}" title="${field.letter}">`;
  const boxes = (number) => {
    const [real, dual] = FIELDS.filter((field) => field.number === number);
    return `<span class="dual-number">(${box(real)} + ε${box(dual)})</span>`;
  };
  const shell = widgetShell(host, {
    name: 'dual-numbers',
    title: 'dualNumbers.title',
    hint: null,
    layout: `
    <div class="goal-box"></div>
    <section class="dual-part" data-part="product">
      <p class="dual-heading" data-label="product"></p>
      <div class="dual-fields">${boxes('left')}${boxes('right')}</div>
      <p class="dual-error" data-error="product" hidden></p>
      <p class="readout-formula" data-readout="product" data-reveal="hidden"></p>
    </section>
    <section class="dual-part" data-part="function">
      <p class="dual-heading" data-label="function"></p>
      <div class="dual-fields">
        <label class="dual-box"><span data-label="f"></span><select data-input="f">${FUNCTIONS.map(
          (name) => `<option value="${name}"></option>`,
        ).join('')}</select></label>${boxes('at')}
      </div>
      <p class="dual-error" data-error="function" hidden></p>
      <div class="dual-results" data-reveal="hidden">
        <p class="readout-formula" data-readout="apply"></p>
        <p class="readout-line" data-readout="derivative"></p>
      </div>
      <figure class="dual-plot"><div class="plot-slot"></div>
        <ul class="curve-legend">
          <li class="series-a" data-label="legendCurve"></li>
          <li class="series-b dashed" data-label="legendTangent"></li>
        </ul>
        <figcaption data-label="caption"></figcaption></figure>
    </section>
    <div class="prediction-box"></div>`,
  });
  const readout = (name) => shell.$(`[data-readout="${name}"]`);
  const fSelect = shell.$('[data-input="f"]');
  fSelect.value = fName;

  const plot = new CurvePlot({ name: 'tangent' });
  shell.$('.plot-slot').append(plot.element);

  for (const field of FIELDS) {
    const input = shell.$(`[data-field="${field.name}"]`);
    input.value = short(values[field.number][field.part], lang).replace('−', '-');
    input.addEventListener('input', () => readFields(field.number === 'at' ? 'function' : 'product'));
  }
  fSelect.addEventListener('change', () => {
    fName = fSelect.value;
    update();
  });

  const prediction = new Prediction({
    lang,
    name: 'eps-of-square',
    question: 'dualNumbers.question',
    choices: Object.keys(ANSWERS).map((value) => ({
      value,
      label: (l) => short(ANSWERS[value], l),
    })),
    onCommit: () => update(),
    onReset: () => update(),
  });
  shell.$('.prediction-box').append(prediction.element);
  const stepGoal = props.goal ? new StepGoal({ lang, text: props.goal }) : null;
  if (stepGoal) shell.$('.goal-box').append(stepGoal.element);

  // the answer to the question, from the core: the ε part of (2 + ε)²
  const epsOfSquare = core.dualNumberApply('square', [2, 1])[1];
  const answer = Object.keys(ANSWERS).find((key) => Math.abs(ANSWERS[key] - epsOfSquare) < 1e-12) ?? null;

  /** Reads the boxes of one part with the core's reader; a refusal is worded under them, the last good values stay. */
  function readFields(part) {
    const numbers = part === 'product' ? ['left', 'right'] : ['at'];
    const problems = [];
    const read = {};
    for (const field of FIELDS.filter((f) => numbers.includes(f.number))) {
      const input = shell.$(`[data-field="${field.name}"]`);
      const reading = readTypedNumber(input.value);
      if (reading.ok) {
        input.removeAttribute('aria-invalid');
        (read[field.number] ??= [...values[field.number]])[field.part] = reading.value;
      } else {
        input.setAttribute('aria-invalid', 'true');
        problems.push(
          t('dualNumbers.refused', language, { name: field.letter, why: refusalWords(reading, language) }),
        );
      }
    }
    const error = shell.$(`[data-error="${part}"]`);
    error.textContent = problems.join(' ');
    error.hidden = problems.length === 0;
    if (problems.length) return;
    Object.assign(values, read);
    update();
  }

  /** f at a + εb by the core, or null where f has no derivative at a (the core refuses it) */
  function apply(name, dual) {
    try {
      return core.dualNumberApply(name, dual);
    } catch {
      return null;
    }
  }

  function showProduct(l) {
    const [a, b] = values.left;
    const [c, d] = values.right;
    const product = core.dualNumberProduct(values.left, values.right);
    // bd, the coefficient of ε² that ε² = 0 wipes out: the real part of the product of b and d
    const epsSquared = core.dualNumberProduct([b, 0], [d, 0])[0];
    const struck = document.createElement('s');
    struck.className = 'dual-struck';
    struck.title = t('dualNumbers.struck', l);
    struck.textContent = `ε²·${factor(b, l)}·${factor(d, l)}`;
    const note = document.createElement('span');
    note.className = 'dual-struck-note';
    note.textContent = ` (${t('dualNumbers.struck', l)})`;
    readout('product').replaceChildren(
      `(${dualText([a, b], l)})(${dualText([c, d], l)}) = ${factor(a, l)}·${factor(c, l)} + ε·(${factor(a, l)}·${factor(d, l)} + ${factor(b, l)}·${factor(c, l)}) + `,
      struck,
      note,
      ` = ${dualText(product, l)}`,
    );
    return { product, epsSquared };
  }

  function showFunction(l) {
    const [a, b] = values.at;
    const result = apply(fName, values.at);
    const slope = apply(fName, [a, 1])?.[1];
    const error = shell.$('[data-error="function"]');
    const label = t(FUNCTION_NAMES[fName], l);
    if (!result || !Number.isFinite(slope)) {
      error.textContent = t('dualNumbers.outside', l, { f: label, a: short(a, l) });
      error.hidden = false;
      readout('apply').textContent = '';
      readout('derivative').textContent = '';
      plot.draw({
        x: { min: 0, max: 1, name: 'x', ticks: [] },
        y: { min: 0, max: 1, name: 'y', ticks: [] },
        series: [],
      });
      return { result: null, slope: null };
    }
    error.hidden = true;
    readout('apply').textContent = `${FORMULAS[fName](dualText([a, b], l))} = ${dualText(result, l)}`;
    readout('derivative').textContent = t('dualNumbers.derivative', l, {
      slope: short(slope, l),
      b: short(b, l),
    });
    drawPlot(a, result[0], slope, l);
    return { result, slope };
  }

  /** f's graph near a (the core's f(x + ε·0)), kept on a's side of 0 where f is not defined or not smooth at 0 */
  function drawPlot(a, fa, slope, l) {
    let low = a - REACH;
    let high = a + REACH;
    if (fName === 'sqrt') low = Math.max(low, a / 8);
    if (fName === 'inverse') {
      if (a > 0) low = Math.max(low, a / 4);
      else high = Math.min(high, a / 4);
    }
    const xs = Array.from({ length: SAMPLES }, (_, k) => low + ((high - low) * k) / (SAMPLES - 1));
    const curve = xs.map((x) => [x, apply(fName, [x, 0])?.[0] ?? NaN]);
    const ys = curve.map(([, y]) => y).filter(Number.isFinite);
    let yMin = Math.min(...ys, fa);
    let yMax = Math.max(...ys, fa);
    // a little room above and below, the ends rounded to a tenth (or a unit on a tall plot) so that they read well
    const pad = Math.max((yMax - yMin) * 0.1, 0.1);
    const unit = yMax - yMin > 4 ? 1 : 0.1;
    yMin = Math.floor((yMin - pad) / unit) * unit;
    yMax = Math.ceil((yMax + pad) / unit) * unit;
    // the tangent y = f(a) + f′(a)(x − a), left out where it leaves the picture (a straight line stays one piece)
    const tangent = xs.map((x) => {
      const y = fa + slope * (x - a);
      return [x, y >= yMin && y <= yMax ? y : NaN];
    });
    const tick = (v) => ({ at: v, text: short(v, l) });
    plot.draw({
      x: { min: low, max: high, name: 'x', ticks: [tick(low), tick(a), tick(high)] },
      y: { min: yMin, max: yMax, name: 'y', ticks: [tick(yMin), tick(fa), tick(yMax)] },
      series: [
        { name: 'curve', kind: 'a', points: curve },
        { name: 'tangent', kind: 'b', dashed: true, points: tangent },
      ],
      cursor: a,
    });
  }

  function update() {
    const l = language;
    const { product, epsSquared } = showProduct(l);
    const { result, slope } = showFunction(l);
    const shown = prediction.revealed ? 'shown' : 'hidden';
    readout('product').dataset.reveal = shown;
    shell.$('.dual-results').dataset.reveal = shown;
    if (prediction.revealed) prediction.judge(prediction.committed === answer);
    shell.$('.dual-results').dataset.values = JSON.stringify({
      left: values.left,
      right: values.right,
      product,
      epsSquared,
      f: fName,
      at: values.at,
      result,
      slope,
      epsOfSquare,
      answer,
    });
    if (prediction.revealed) done = true;
    stepGoal?.setDone(done);
    save({ left: values.left, right: values.right, f: fName, at: values.at, done });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    prediction.setLanguage(next);
    stepGoal?.setLanguage(next);
    for (const [name, key] of Object.entries(LABELS))
      shell.$(`[data-label="${name}"]`).textContent = t(key, next);
    for (const option of fSelect.options) option.textContent = t(FUNCTION_NAMES[option.value], next);
    plot.setLabel(t('dualNumbers.plot', next));
    update();
  }

  setLanguage(lang);
  return { setLanguage, destroy: shell.destroy };
}
