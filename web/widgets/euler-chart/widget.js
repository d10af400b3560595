import { BufferGeometry, Float32BufferAttribute, LineBasicMaterial, LineSegments } from 'three';
import { makeFrameAxes } from '../../scene/frame-axes.js';
import { makeUnitSphere } from '../../scene/unit-sphere.js';
import { makePoint } from '../../scene/point-marker.js';
import { makePointCloud } from '../../scene/point-cloud.js';
import { ACCENT } from '../../scene/colors.js';
import { AngleInput } from '../../controls/angle-input/angle-input.js';
import { Prediction } from '../../controls/prediction/prediction.js';
import { StepGoal } from '../../controls/step-goal/step-goal.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { degToRad, radToDeg } from '../../controls/format/units.js';
import { formatNumber } from '../../controls/format/format.js';
import { renderTex } from '../../content/tex.js';
import { PROPER_EULER_SEQUENCES } from '../../core/euler-sequences.js';
import { t } from '../../i18n/i18n.js';

/** the surface's grid: GRID × GRID pairs (φ, ψ) over [−180°, 180°) */
const GRID = 40;
/** the loop's samples over t ∈ [0, 360°] */
const LOOP = 361;
/** a step longer than this (ball units, radius 1) is the loop crossing the boundary to the antipode: not drawn */
const JUMP = 0.5;
/** below this (radians) the loop is one rotation */
const POINT = 1e-9;

const degrees = (value, lang) => `${formatNumber(value, lang, 1)}°`;

/**
 * Euler angles seen as coordinates on the space of rotations. Each rotation is drawn at θu/π in the ball
 * (core.rotationVectorFromMatrix). For a middle angle d away from its lock (0 for proper Euler sequences, 90° for
 * Tait–Bryan), every pair of outer angles gives the surface of grey points (core.batch.matrixFromEuler over a grid);
 * one circle of triples, (φ₀ + t, θ, ψ₀ ± t) with the sign that the lock leaves invariant (chosen by the core's
 * geodesic angle), gives the orange loop. As d → 0 the loop shrinks to one point and the surface to a line: a whole
 * circle of coordinates, one rotation. The student first says what the loop becomes; its size (core.geodesicAngle)
 * stays hidden until then.
 * Props and their defaults: props.js. Saved: { distanceDeg, done }.
 */
export function mount(host, { core, props, lang, saved, save }) {
  let done = saved?.done === true;
  const { sequence, kind, outer } = props;
  const proper = PROPER_EULER_SEQUENCES.includes(sequence);
  let distanceDeg = props.distanceDeg;
  let language = lang;

  const shell = widgetShell(host, {
    name: 'euler-chart',
    title: 'eulerChart.title',
    hint: 'eulerChart.hint',
    sceneLabel: 'eulerChart.scene',
    camera: [2.2, -2.2, 1.3],
    layout: `
    <div class="goal-box"></div>
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <div class="distance-slot"></div>
    <p class="readout-line" data-readout="middle"></p>
    <p class="readout-line" data-readout="family"></p>
    <div class="prediction-box"></div>
    <div class="chart-results" data-reveal="hidden">
      <p class="readout-line" data-readout="spread"></p>
      <p class="readout-line" data-readout="collapsed"></p>
      <p class="readout-line" data-readout="flaw"></p>
    </div>`,
  });
  const readout = (name) => shell.$(`[data-readout="${name}"]`);
  const results = shell.$('.chart-results');

  const { view } = shell;
  const surface = makePointCloud(GRID * GRID, { color: 0x6b7078, size: 0.022, opacity: 0.6 });
  const loopGeometry = new BufferGeometry();
  const loop = new LineSegments(loopGeometry, new LineBasicMaterial({ color: ACCENT }));
  // the loop as thick dots as well as a line (WebGL lines are one pixel wide)
  const loopDots = makePointCloud(LOOP, { color: ACCENT, size: 0.035, opacity: 1 });
  const start = makePoint({ radius: 0.04, color: 0x1d1d22 });
  view.scene.add(
    makeFrameAxes({ labelHeight: 0.18, opacity: 0.4 }),
    makeUnitSphere({ opacity: 0.1 }),
    surface.object,
    loop,
    loopDots.object,
    start,
  );

  const distanceInput = new AngleInput({
    labelHtml: renderTex('d'),
    labelText: 'd',
    spoken: (l) => t('eulerChart.distance', l),
    lang,
    value: distanceDeg,
    min: 0,
    max: 90,
    step: 0.5,
    name: 'distance',
    onChange: (value) => {
      distanceDeg = value;
      update();
    },
  });
  shell.$('.distance-slot').append(distanceInput.element);

  const prediction = new Prediction({
    lang,
    name: 'loop-at-lock',
    question: 'eulerChart.question',
    choices: [
      { value: 'point', label: 'eulerChart.point' },
      { value: 'same', label: 'eulerChart.same' },
      { value: 'grows', label: 'eulerChart.grows' },
    ],
    onCommit: () => update(),
    onReset: () => update(),
  });
  shell.$('.prediction-box').append(prediction.element);
  // the step's goal, when the lesson gives it here: reached once the student has guessed and seen the result
  const stepGoal = props.goal ? new StepGoal({ lang, text: props.goal }) : null;
  if (stepGoal) shell.$('.goal-box').append(stepGoal.element);

  /** the middle angle d away from the lock, degrees */
  const middleAt = (d) => (proper ? d : 90 - d);
  const quat = (angles) => core.quatFromEuler(sequence, kind, angles.map(degToRad));
  /** the sign s of the circle (φ₀ + t, θ, ψ₀ + s t) that the lock maps to one rotation */
  const sign = (() => {
    const lock = middleAt(0);
    const at = (s) =>
      core.geodesicAngle(quat([outer[0], lock, outer[1]]), quat([outer[0] + 30, lock, outer[1] + 30 * s]));
    return at(1) < at(-1) ? 1 : -1;
  })();
  const family = (middle, tDeg) => [outer[0] + tDeg, middle, outer[1] + sign * tDeg];

  /** how far the loop of the circle of triples reaches from its start, radians (core.geodesicAngle) */
  function spreadAt(middle) {
    const first = quat(family(middle, 0));
    let largest = 0;
    for (let k = 1; k < LOOP; k++) {
      largest = Math.max(largest, core.geodesicAngle(first, quat(family(middle, (360 * k) / (LOOP - 1)))));
    }
    return largest;
  }

  /** the loop's size at the lock itself, which decides the answer */
  const atLock = spreadAt(middleAt(0));
  const toBall = (m) => core.rotationVectorFromMatrix(m).map((c) => c / Math.PI);

  function update() {
    const middle = middleAt(distanceDeg);
    // the surface: every (φ, ψ) of the grid with this middle angle
    const angles = new Float64Array(3 * GRID * GRID);
    for (let i = 0; i < GRID; i++) {
      for (let j = 0; j < GRID; j++) {
        angles.set(
          [-Math.PI + (2 * Math.PI * i) / GRID, degToRad(middle), -Math.PI + (2 * Math.PI * j) / GRID],
          3 * (GRID * i + j),
        );
      }
    }
    const matrices = core.batch.matrixFromEuler(sequence, kind, angles);
    const places = new Float64Array(3 * GRID * GRID);
    for (let k = 0; k < GRID * GRID; k++)
      places.set(toBall(Array.from(matrices.subarray(9 * k, 9 * k + 9))), 3 * k);
    surface.set(places);

    // the loop, without the steps that jump across the ball's boundary to the antipode
    const loopPlaces = Array.from({ length: LOOP }, (_, k) =>
      toBall(core.matrixFromEuler(sequence, kind, family(middle, (360 * k) / (LOOP - 1)).map(degToRad))),
    );
    const segments = [];
    for (let k = 1; k < LOOP; k++) {
      const [a, b] = [loopPlaces[k - 1], loopPlaces[k]];
      if (Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]) < JUMP) segments.push(...a, ...b);
    }
    loopGeometry.setAttribute('position', new Float32BufferAttribute(segments, 3));
    loopGeometry.computeBoundingSphere();
    loopDots.set(loopPlaces.flat());
    start.position.set(...loopPlaces[0]);

    const spread = spreadAt(middle);
    const now = readout('middle');
    now.textContent = t('eulerChart.middle', language, {
      seq: sequence,
      kind: t(kind === 'intrinsic' ? 'eulerChart.intrinsic' : 'eulerChart.extrinsic', language),
      middle: degrees(middle, language),
      distance: degrees(distanceDeg, language),
    });
    readout('family').textContent = t('eulerChart.family', language, {
      sign: sign > 0 ? '+' : '−',
      length: degrees(360 * Math.SQRT2, language),
    });
    readout('spread').textContent = t('eulerChart.spread', language, {
      spread: degrees(radToDeg(spread), language),
    });
    const collapsed = readout('collapsed');
    collapsed.textContent = t('eulerChart.collapsed', language);
    collapsed.hidden = spread >= POINT;
    readout('flaw').textContent = t('eulerChart.flaw', language);

    if (prediction.revealed) prediction.judge((prediction.committed === 'point') === atLock < POINT);
    results.dataset.reveal = prediction.revealed ? 'shown' : 'hidden';
    results.dataset.values = JSON.stringify({
      distanceDeg,
      middle,
      sign,
      spread,
      atLock,
      loop: loopPlaces.slice(0, 6),
      surface: Array.from(places.subarray(0, 3 * 6)),
      grid: GRID,
    });
    view.requestRender();
    if (prediction.revealed) done = true;
    stepGoal?.setDone(done);
    save({ distanceDeg, done });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    distanceInput.setLanguage(next);
    prediction.setLanguage(next);
    stepGoal?.setLanguage(next);
    update();
  }

  setLanguage(lang);
  return { setLanguage, destroy: shell.destroy };
}
