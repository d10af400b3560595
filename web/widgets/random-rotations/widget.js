import { Group } from 'three';
import { makePointCloud } from '../../scene/point-cloud.js';
import { makeUnitSphere } from '../../scene/unit-sphere.js';
import { makeTextSprite } from '../../scene/text-sprite.js';
import { Prediction } from '../../controls/prediction/prediction.js';
import { StepGoal } from '../../controls/step-goal/step-goal.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { formatNumber } from '../../controls/format/format.js';
import { t } from '../../i18n/i18n.js';
import { BINS, angleHistogram } from './histogram.js';
import './random-rotations.css';

const CLOUDS = ['A', 'B'];
/** the clouds' places in the scene: A on the left, B on the right */
const PLACES = { A: -1.2, B: 1.2 };
const COLORS = { A: 0x1f5fd6, B: 0xc2410c };
const CSS_COLORS = { A: '#1f5fd6', B: '#c2410c' };
/** the χ² a uniform draw stays under 99 times in 100 (11 degrees of freedom) */
const CHI_LIMIT = 25;
/** the histograms' drawing box (SVG user units) and margins */
const W = 300;
const H = 150;
const LEFT = 36;
const RIGHT = 8;
const TOP = 8;
const BOTTOM = 22;

/**
 * Random rotations, done right: two clouds of `count` rotations drawn with the same seed, one by three uniform Euler
 * angles (core.batch.randomQuatsEulerUniform, not uniform: it clumps where the middle angle's circles shrink), one
 * uniform over the rotations (core.batch.randomQuatsUniform, Shoemake). Which is A and which B changes with the seed.
 * Each rotation is drawn at θu/π in the ball (core.rotationVectorFromQuat) or at the stereographic image of its
 * quaternion with w ≥ 0 (core.quatCanonical, core.batch.stereographicFromQuats). The student first says which cloud
 * is uniform; then each cloud's histogram of θ against the true density (1 − cos θ)/π and its χ² decide
 * (histogram.js), and the answer is judged by those numbers.
 * Props and their defaults: props.js. Saved: { seed, view, done }.
 */
export function mount(host, { core, props, lang, saved, save }) {
  let done = saved?.done === true;
  const { count, sequence } = props;
  let { seed, view: shown } = props;
  let language = lang;
  /** @type {Record<string, { method: 'euler'|'uniform', ball: Float64Array, s3: Float64Array, histogram: any }>} */
  let clouds = {};

  const shell = widgetShell(host, {
    name: 'random-rotations',
    title: 'randomRotations.title',
    hint: 'randomRotations.hint',
    sceneLabel: 'randomRotations.sceneBall',
    camera: [0, -4.3, 1.7],
    layout: `
    <div class="goal-box"></div>
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <div class="random-controls">
      <fieldset class="random-view"><legend data-label="view"></legend>
        <label><input type="radio" name="view" value="ball"> <span data-label="ball"></span></label>
        <label><input type="radio" name="view" value="s3"> <span data-label="s3"></span></label>
      </fieldset>
      <button type="button" data-action="redraw"></button>
      <p class="readout-line" data-readout="draw"></p>
    </div>
    <div class="prediction-box"></div>
    <div class="random-results" data-reveal="hidden">
      ${CLOUDS.map(
        (name) => `<figure class="random-histogram" data-cloud="${name}">
          <p class="readout-line random-method" data-readout="method-${name}"></p>
          <svg viewBox="0 0 ${W} ${H}" role="img"></svg>
          <figcaption data-readout="caption-${name}"></figcaption>
          <p class="readout-line" data-readout="chi-${name}"></p>
          <p class="readout-line" data-readout="small-${name}"></p>
        </figure>`,
      ).join('')}
    </div>`,
  });
  const readout = (name) => shell.$(`[data-readout="${name}"]`);
  const results = shell.$('.random-results');
  const radios = shell.$$('input[name="view"]');
  // radio groups are per page: give this widget's group its own name
  const group = `view-${Math.random().toString(36).slice(2)}`;
  for (const radio of radios) radio.name = group;

  const { view } = shell;
  const points = {};
  for (const name of CLOUDS) {
    const place = new Group();
    place.position.x = PLACES[name];
    points[name] = makePointCloud(count, { color: COLORS[name], size: 0.028, opacity: 0.75 });
    const letter = makeTextSprite(name, CSS_COLORS[name], 0.3);
    letter.position.set(0, 0, 1.3);
    place.add(makeUnitSphere({ opacity: 0.12 }), points[name].object, letter);
    view.scene.add(place);
  }

  const prediction = new Prediction({
    lang,
    name: 'which-uniform',
    question: 'randomRotations.question',
    choices: [
      { value: 'A', label: () => 'A' },
      { value: 'B', label: () => 'B' },
      { value: 'both', label: 'randomRotations.pickBoth' },
    ],
    onCommit: () => update(),
    onReset: () => update(),
  });
  shell.$('.prediction-box').append(prediction.element);
  // the step's goal, when the lesson gives it here: reached once the student has guessed and seen the result
  const stepGoal = props.goal ? new StepGoal({ lang, text: props.goal }) : null;
  if (stepGoal) shell.$('.goal-box').append(stepGoal.element);

  for (const radio of radios) {
    radio.addEventListener('change', () => {
      shown = radio.value;
      update();
    });
  }
  shell.$('[data-action="redraw"]').addEventListener('click', () => {
    seed = seed >= 1000000 ? 1 : seed + 1;
    draw();
    prediction.reset();
  });

  /** Both clouds for the current seed, everything from the core: the quaternions, the ball and S³ places, θ. */
  function draw() {
    const drawn = {
      euler: core.batch.randomQuatsEulerUniform(count, seed, sequence),
      uniform: core.batch.randomQuatsUniform(count, seed),
    };
    // an odd seed puts the naive draw on the left
    const methods = seed % 2 === 1 ? { A: 'euler', B: 'uniform' } : { A: 'uniform', B: 'euler' };
    clouds = {};
    for (const name of CLOUDS) {
      const quats = drawn[methods[name]];
      const ball = new Float64Array(3 * count);
      const canonical = new Float64Array(4 * count);
      const angles = new Float64Array(count);
      for (let k = 0; k < count; k++) {
        const q = Array.from(quats.subarray(4 * k, 4 * k + 4));
        const v = core.rotationVectorFromQuat(q);
        const theta = Math.hypot(v[0], v[1], v[2]); // |θu| = θ ∈ [0, π]
        angles[k] = theta;
        ball.set(
          v.map((c) => c / Math.PI),
          3 * k,
        );
        canonical.set(core.quatCanonical(q), 4 * k);
      }
      clouds[name] = {
        method: methods[name],
        ball,
        s3: core.batch.stereographicFromQuats(canonical),
        histogram: angleHistogram(angles),
        quats,
      };
    }
  }

  function plot(svg, histogram) {
    const { observed, expectedDensity, width } = histogram;
    const n = observed.reduce((a, b) => a + b, 0);
    // densities per radian: a bar of height c/(n·width), the curve (1 − cos θ)/π
    const bars = observed.map((c) => c / (n * width));
    const curve = Array.from({ length: 61 }, (_, k) => (Math.PI * k) / 60);
    const top = Math.max(...bars, 2 / Math.PI) * 1.1;
    const x = (theta) => LEFT + ((W - LEFT - RIGHT) * theta) / Math.PI;
    const y = (d) => TOP + ((H - TOP - BOTTOM) * (top - d)) / top;
    svg.innerHTML = `
      <line class="grid" x1="${LEFT}" x2="${W - RIGHT}" y1="${y(0)}" y2="${y(0)}"/>
      <line class="grid" x1="${LEFT}" x2="${LEFT}" y1="${TOP}" y2="${y(0)}"/>
      ${bars
        .map(
          (d, b) =>
            `<rect class="bar" x="${(x(b * width) + 1).toFixed(1)}" y="${y(d).toFixed(1)}" width="${(x(width) - LEFT - 2).toFixed(1)}" height="${(y(0) - y(d)).toFixed(1)}"/>`,
        )
        .join('')}
      <polyline class="density" points="${curve
        .map((theta) => `${x(theta).toFixed(1)},${y(expectedDensity(theta)).toFixed(1)}`)
        .join(' ')}"/>
      <text x="${LEFT}" y="${H - 6}" text-anchor="middle">0</text>
      <text x="${x(Math.PI / 2)}" y="${H - 6}" text-anchor="middle">90°</text>
      <text x="${x(Math.PI)}" y="${H - 6}" text-anchor="end">180°</text>
      <text x="${LEFT - 4}" y="${y(2 / Math.PI) + 4}" text-anchor="end">2/π</text>`;
  }

  function update() {
    for (const name of CLOUDS) points[name].set(clouds[name][shown], count);
    for (const radio of radios) radio.checked = radio.value === shown;
    view.setLabel(
      t('scene.label', language, {
        what: t(shown === 'ball' ? 'randomRotations.sceneBall' : 'randomRotations.sceneS3', language),
      }),
    );
    readout('draw').textContent = t('randomRotations.draw', language, { seed, count });

    const uniformCloud = CLOUDS.reduce((best, name) =>
      clouds[name].histogram.chi < clouds[best].histogram.chi ? name : best,
    );
    for (const name of CLOUDS) {
      const { method, histogram } = clouds[name];
      readout(`method-${name}`).textContent = t(
        method === 'euler' ? 'randomRotations.euler' : 'randomRotations.uniform',
        language,
        { cloud: name, seq: sequence },
      );
      readout(`caption-${name}`).textContent = t('randomRotations.histogram', language, { cloud: name });
      shell
        .$(`[data-cloud="${name}"] svg`)
        .setAttribute('aria-label', t('randomRotations.histogram', language, { cloud: name }));
      readout(`chi-${name}`).textContent = t('randomRotations.chi', language, {
        chi: formatNumber(histogram.chi, language, 1),
        bins: BINS,
        dof: BINS - 1,
        limit: CHI_LIMIT,
      });
      readout(`small-${name}`).textContent = t('randomRotations.small', language, {
        observed: formatNumber(100 * histogram.belowSixty, language, 1),
        expected: formatNumber(100 * histogram.belowSixtyExpected, language, 1),
      });
      plot(shell.$(`[data-cloud="${name}"] svg`), histogram);
    }
    if (prediction.revealed) prediction.judge(prediction.committed === uniformCloud);
    results.dataset.reveal = prediction.revealed ? 'shown' : 'hidden';
    results.dataset.values = JSON.stringify({
      seed,
      view: shown,
      uniformCloud,
      clouds: Object.fromEntries(
        CLOUDS.map((name) => {
          const { method, histogram, quats, ball, s3 } = clouds[name];
          // the first few samples in full, for the test to recompute; the histogram of all
          const firstFew = (array, size) => Array.from(array.subarray(0, 8 * size));
          return [
            name,
            {
              method,
              observed: histogram.observed,
              chi: histogram.chi,
              quats: firstFew(quats, 4),
              ball: firstFew(ball, 3),
              s3: firstFew(s3, 3),
            },
          ];
        }),
      ),
    });
    view.requestRender();
    if (prediction.revealed) done = true;
    stepGoal?.setDone(done);
    save({ seed, view: shown, done });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    prediction.setLanguage(next);
    stepGoal?.setLanguage(next);
    const labels = { view: 'randomRotations.view', ball: 'randomRotations.ball', s3: 'randomRotations.s3' };
    for (const [name, key] of Object.entries(labels))
      shell.$(`[data-label="${name}"]`).textContent = t(key, next);
    shell.$('[data-action="redraw"]').textContent = t('randomRotations.redraw', next);
    update();
  }

  draw();
  setLanguage(lang);
  return { setLanguage, destroy: shell.destroy };
}
