import { makeFrameAxes } from '../../scene/frame-axes.js';
import { makePointCloud } from '../../scene/point-cloud.js';
import { makeUnitSphere } from '../../scene/unit-sphere.js';
import { Prediction } from '../../controls/prediction/prediction.js';
import { StepGoal } from '../../controls/step-goal/step-goal.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { formatNumber } from '../../controls/format/format.js';
import { t } from '../../i18n/i18n.js';
import { KERNELS, timeKernels } from './timing.js';
import './rotation-costs.css';

/** the sizes offered for a run, items per kernel */
const SIZES = [100_000, 1_000_000, 4_000_000];
/** the points of the scene: rotated vectors like the timed ones */
const SHOWN = 1500;
/** composing "about the same": the two times within this ratio of each other */
const SAME = 1.2;
const OPERATION_LABELS = { compose: 'costs.compose', rotate: 'costs.rotate' };
/** each row of core.operationCounts by `operation-form` */
const ROW_LABELS = {
  'compose-matrix': 'costs.row.compose-matrix',
  'compose-quaternion': 'costs.row.compose-quaternion',
  'rotate-matrix': 'costs.row.rotate-matrix',
  'rotate-cross-form': 'costs.row.rotate-cross-form',
  'rotate-hamilton-products': 'costs.row.rotate-hamilton-products',
};
const KERNEL_LABELS = {
  composeQuat: 'costs.kernel.composeQuat',
  composeMatrix: 'costs.kernel.composeMatrix',
  rotateQuat: 'costs.kernel.rotateQuat',
  rotateMatrix: 'costs.kernel.rotateMatrix',
};
const LABELS = {
  counts: 'costs.counts',
  form: 'costs.form',
  core: 'costs.core',
  slide: 'costs.slide',
  storage: 'costs.storage',
  size: 'costs.size',
  kernel: 'costs.kernel',
  items: 'costs.items',
  time: 'costs.time',
  perItem: 'costs.perItem',
  rate: 'costs.rate',
  caveat: 'costs.caveat',
};

/** n as the readouts write it: 1 000 000 in French, 1,000,000 in English */
const count = (n, lang) => n.toLocaleString(lang === 'fr' ? 'fr-FR' : 'en-US');

/** "9M 6A", as the slide writes a cost */
const cost = (c) => `${c.multiplications}M ${c.additions}A`;

/**
 * What rotations cost, counted then measured. The counts are the core's (core.operationCounts: the multiplications
 * and additions in its own code for composing two rotations and for rotating a vector, matrix vs quaternion, with
 * the slide's figure beside each, marked where it is wrong). The measurement runs the core's batch kernels over n
 * items each in this browser (timing.js: slices, the page keeps its hand), with a progress bar; it reports the time
 * per operation and the matrix/quaternion ratios of this machine. The student first guesses which composes faster;
 * the verdict is this machine's measured ratio (within 20 %: "about the same").
 * Props and their defaults: props.js. Saved: { n, done }.
 */
export function mount(host, { core, props, lang, saved, save }) {
  let done = saved?.done === true;
  let n = props.n;
  let language = lang;
  /** @type {Awaited<ReturnType<typeof timeKernels>> | null} */
  let measured = null;
  let running = false;
  let failure = null;
  let run = 0; // the run in progress; a new run or destroy makes the old one stop
  let destroyed = false;
  const sizes = SIZES.includes(n) ? SIZES : [...SIZES, n].sort((a, b) => a - b);
  const counts = core.operationCounts();

  const shell = widgetShell(host, {
    name: 'rotation-costs',
    title: 'costs.title',
    hint: 'costs.hint',
    sceneLabel: 'costs.scene',
    layout: `
    <div class="goal-box"></div>
    <p class="readout-line costs-heading" data-label="counts"></p>
    <div class="costs-table-box"><table class="costs-table" data-table="counts">
      <thead><tr><th scope="col" data-label="form"></th>
        <th scope="col" data-label="core"></th><th scope="col" data-label="slide"></th></tr></thead>
      <tbody></tbody>
    </table></div>
    <p class="readout-line" data-label="storage"></p>
    <div class="controls-readout">
      <div class="scene-column"><div class="scene-box"></div><p class="scene-hint"></p></div>
      <div class="readout-column">
        <div class="prediction-box"></div>
        <label class="costs-size"><span data-label="size"></span>
          <select data-control="n">${sizes.map((s) => `<option value="${s}"></option>`).join('')}</select></label>
        <button type="button" class="costs-run"></button>
        <progress class="costs-progress" max="1" value="0"></progress>
        <p class="readout-line" data-readout="status" aria-live="polite"></p>
      </div>
    </div>
    <div class="costs-results" data-reveal="hidden">
      <div class="costs-table-box"><table class="costs-table" data-table="times">
        <thead><tr><th scope="col" data-label="kernel"></th><th scope="col" data-label="items"></th>
          <th scope="col" data-label="time"></th>
          <th scope="col" data-label="perItem"></th><th scope="col" data-label="rate"></th></tr></thead>
        <tbody>${KERNELS.map(
          (
            k,
          ) => `<tr data-kernel="${k.id}"><th scope="row"></th><td data-cell="items"></td><td data-cell="time"></td>
            <td data-cell="perItem"></td><td data-cell="rate"></td></tr>`,
        ).join('')}</tbody>
      </table></div>
      <p class="readout-line" data-readout="ratios"></p>
      <p class="readout-line" data-label="caveat"></p>
    </div>`,
  });
  const readout = (name) => shell.$(`[data-readout="${name}"]`);
  const results = shell.$('.costs-results');
  const runButton = shell.$('.costs-run');
  const progress = shell.$('.costs-progress');
  const sizeSelect = shell.$('[data-control="n"]');
  sizeSelect.value = String(n);

  // the scene: vectors p and their images q p q*, each by its own rotation, all from the core
  const { view } = shell;
  const quats = core.batch.randomQuatsUniform(SHOWN, 7);
  const vectors = new Float64Array(3 * SHOWN);
  const others = core.batch.randomQuatsUniform(SHOWN, 8);
  for (let k = 0; k < SHOWN; k++) {
    const v = others.subarray(4 * k + 1, 4 * k + 4);
    const norm = Math.hypot(...v) || 1;
    vectors.set([v[0] / norm, v[1] / norm, v[2] / norm], 3 * k); // on the unit sphere, to read the turn
  }
  const rotated = core.batch.quatRotate(quats, vectors);
  const before = makePointCloud(SHOWN, { color: 0x8a8a8a, size: 0.03, opacity: 0.6 });
  const after = makePointCloud(SHOWN, { color: 0x1f5fd6, size: 0.035, opacity: 0.9 });
  before.set(vectors);
  after.set(rotated);
  view.scene.add(makeFrameAxes({ labelHeight: 0.2, opacity: 0.35 }), makeUnitSphere({ opacity: 0.08 }));
  view.scene.add(before.object, after.object);

  const prediction = new Prediction({
    lang,
    name: 'faster-composition',
    question: 'costs.question',
    choices: [
      { value: 'quaternion', label: 'costs.pickQuat' },
      { value: 'matrix', label: 'costs.pickMatrix' },
      { value: 'same', label: 'costs.pickSame' },
    ],
    onCommit: () => update(),
    onReset: () => update(),
  });
  shell.$('.prediction-box').append(prediction.element);
  const stepGoal = props.goal ? new StepGoal({ lang, text: props.goal }) : null;
  if (stepGoal) shell.$('.goal-box').append(stepGoal.element);

  sizeSelect.addEventListener('change', () => {
    n = Number(sizeSelect.value);
    save({ n, done });
  });
  runButton.addEventListener('click', () => startRun());

  async function startRun() {
    const mine = ++run;
    running = true;
    failure = null;
    measured = null;
    progress.value = 0;
    update();
    try {
      const result = await timeKernels(core, {
        n,
        onProgress: (fraction) => {
          if (mine === run) progress.value = fraction;
        },
        cancelled: () => destroyed || mine !== run,
      });
      if (result === null || mine !== run) return;
      measured = result;
    } catch (error) {
      if (mine !== run) return;
      failure = String(error?.message ?? error);
    }
    running = false;
    update();
  }

  /** this machine's answer: which composed faster, by the measured ratio */
  function answer() {
    const ratio = measured.results.composeMatrix.nsPerItem / measured.results.composeQuat.nsPerItem;
    if (ratio > SAME) return 'quaternion';
    if (ratio < 1 / SAME) return 'matrix';
    return 'same';
  }

  /** the core's counts, with the slide's figure beside each (crossed out where it differs) */
  function renderCounts() {
    const rows = [];
    counts.forEach((row, i) => {
      // one heading row per operation, then its forms
      if (i === 0 || counts[i - 1].operation !== row.operation)
        rows.push(
          `<tr class="costs-group"><th scope="colgroup" colspan="3">${t(OPERATION_LABELS[row.operation], language)}</th></tr>`,
        );
      const key = `${row.operation}-${row.form}`;
      const slide = props.slide[key];
      const slideCost = slide ? cost({ multiplications: slide[0], additions: slide[1] }) : null;
      const wrong = slideCost !== null && slideCost !== cost(row);
      rows.push(`<tr data-count="${key}"><td>${t(ROW_LABELS[key], language)}</td>
        <td data-cell="core">${cost(row)}</td>
        <td data-cell="slide"${wrong ? ' class="costs-wrong"' : ''}>${
          slideCost === null ? '—' : wrong ? slideCost : `${slideCost} (${t('costs.sameAsCore', language)})`
        }</td></tr>`);
    });
    shell.$('[data-table="counts"] tbody').innerHTML = rows.join('');
  }

  function update() {
    const shown = prediction.revealed;
    runButton.disabled = running;
    runButton.textContent = t(running ? 'costs.running' : 'costs.run', language);
    readout('status').textContent = failure
      ? t('costs.failed', language, { reason: failure })
      : measured || running
        ? ''
        : t('costs.notRun', language);
    let expected = null;
    if (measured) {
      for (const kernel of KERNELS) {
        const r = measured.results[kernel.id];
        const row = shell.$(`[data-kernel="${kernel.id}"]`);
        row.querySelector('[data-cell="items"]').textContent = count(r.items, language);
        row.querySelector('[data-cell="time"]').textContent = `${formatNumber(r.ms, language, 1)} ms`;
        row.querySelector('[data-cell="perItem"]').textContent =
          `${formatNumber(r.nsPerItem, language, 1)} ns`;
        row.querySelector('[data-cell="rate"]').textContent = formatNumber(1e3 / r.nsPerItem, language, 0);
      }
      const { composeMatrix, composeQuat, rotateMatrix, rotateQuat } = measured.results;
      readout('ratios').textContent = t('costs.ratios', language, {
        compose: formatNumber(composeMatrix.nsPerItem / composeQuat.nsPerItem, language, 2),
        rotate: formatNumber(rotateMatrix.nsPerItem / rotateQuat.nsPerItem, language, 2),
      });
      expected = answer();
      if (shown) prediction.judge(prediction.committed === expected);
    }
    results.hidden = !measured;
    results.dataset.reveal = shown ? 'shown' : 'hidden';
    results.dataset.values = JSON.stringify({
      n,
      counts,
      measured,
      answer: shown ? expected : null,
    });
    view.requestRender();
    if (shown && measured) done = true;
    stepGoal?.setDone(done);
    save({ n, done });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    for (const element of shell.$$('[data-label]'))
      element.textContent = t(LABELS[element.dataset.label], next);
    for (const option of sizeSelect.options) option.textContent = count(Number(option.value), next);
    for (const kernel of KERNELS)
      shell.$(`[data-kernel="${kernel.id}"] th`).textContent = t(KERNEL_LABELS[kernel.id], next);
    progress.setAttribute('aria-label', t('costs.progress', next));
    renderCounts();
    prediction.setLanguage(next);
    stepGoal?.setLanguage(next);
    update();
  }

  setLanguage(lang);
  return {
    setLanguage,
    destroy() {
      destroyed = true;
      shell.destroy();
    },
  };
}
