import { makeFrameAxes } from '../../scene/frame-axes.js';
import { makeAsymmetricBody } from '../../scene/body.js';
import { setObjectLinearMap, setObjectRotation } from '../../scene/adapter.js';
import { AngleInput } from '../../controls/angle-input/angle-input.js';
import { CurvePlot } from '../../controls/curve-plot/curve-plot.js';
import { GreatCircle } from '../../controls/great-circle/great-circle.js';
import { Prediction } from '../../controls/prediction/prediction.js';
import { StepGoal } from '../../controls/step-goal/step-goal.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { degToRad, radToDeg } from '../../controls/format/units.js';
import { formatNumber } from '../../controls/format/format.js';
import { renderTex } from '../../content/tex.js';
import { makeProjectedPaths } from './projected-paths.js';
import { t } from '../../i18n/i18n.js';
import './interpolation-racers.css';

const IDENTITY = [1, 0, 0, 0];
/** the racers' places in the scene: LERP, NLERP, SLERP */
const PLACES = [
  [-1.45, 0, 0],
  [0, 0, 0],
  [1.45, 0, 0],
];
/** points along t of each path, for the plot (and the extremes of NLERP's speed) */
const SAMPLES = 101;
/** the prediction's answers, by the ratio they stand for */
const ANSWERS = { one: 1, sqrt2: Math.SQRT2, two: 2, four: 4 };

const speedText = (radPerT, lang) => formatNumber(radToDeg(radPerT), lang, 1);

/**
 * Three racers from q₀ = 1 to q₁ = core.quatFromAxisAngle(axis, θ): LERP, NLERP and SLERP at the same t. Every path
 * comes from core.interpolationPath: its quaternions (LERP's as computed, its norm sagging), their norms and the
 * angular speed along t. The bodies are posed by those quaternions (LERP's by p ↦ q p q* = |q|² R, so it shrinks);
 * the great circle of q₀ and q₁ is drawn flat with LERP's chord and the arc; beside it, lesson 4's stereographic
 * projection of S³ shows the same arc with each method's equal-t ticks and the racers (projected-paths.js, which says
 * how LERP's points, off S³, are drawn honestly); the speeds are plotted against t. The
 * student first says how uneven NLERP's speed is at 180° (the core's max/min there); the readouts wait until then.
 * Props and their defaults: props.js. Saved: { angle, t, done }.
 */
export function mount(host, { core, props, lang, saved, save }) {
  let done = saved?.done === true;
  let angleDeg = props.angle;
  let progress = props.t;
  let language = lang;
  const axis = props.axis;

  const shell = widgetShell(host, {
    name: 'interpolation-racers',
    title: 'racers.title',
    hint: 'racers.hint',
    sceneLabel: 'racers.scene',
    camera: [0, -4.4, 1.7],
    layout: `
    <div class="goal-box"></div>
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <div class="racers-controls">
      <div class="angle-slot"></div>
      <label class="racers-t"><span data-label="t"></span>
        <input type="range" data-input="t" min="0" max="100" step="1" value="0"></label>
    </div>
    <div class="racers-pictures">
      <figure class="racers-circle"><div class="circle-slot"></div><figcaption data-label="caption"></figcaption></figure>
      <figure class="racers-projection"><div class="scene-box"></div>
        <figcaption data-label="projectionCaption"></figcaption></figure>
      <figure class="racers-plot"><div class="plot-slot"></div>
        <ul class="curve-legend">
          <li class="series-a dashed" data-label="legendLerp"></li>
          <li class="series-b" data-label="legendNlerp"></li>
          <li class="series-c" data-label="legendSlerp"></li>
        </ul></figure>
    </div>
    <div class="prediction-box"></div>
    <div class="racers-numbers" data-reveal="hidden">
      <p class="readout-line" data-readout="norm"></p>
      <p class="readout-line" data-readout="speeds"></p>
      <p class="readout-line" data-readout="ratio"></p>
      <p class="readout-line" data-readout="ahead"></p>
      <p class="readout-line" data-readout="ticks"></p>
    </div>`,
  });
  const readout = (name) => shell.$(`[data-readout="${name}"]`);
  const numbers = shell.$('.racers-numbers');
  const tInput = shell.$('[data-input="t"]');

  const { view } = shell;
  const bodies = PLACES.map(() => makeAsymmetricBody());
  const frames = PLACES.map((at) => {
    const axes = makeFrameAxes({ labelHeight: 0.16, opacity: 0.35 });
    axes.scale.setScalar(0.75);
    axes.position.set(...at);
    return axes;
  });
  view.scene.add(...frames, ...bodies);

  // lesson 4's picture of S³, projected from −1: the great arc with each method's equal-t ticks, and the racers
  const projectionView = shell.addScene(shell.$('.racers-projection .scene-box'), (l) =>
    t('racers.projection', l),
  );
  const projected = makeProjectedPaths(core);
  projectionView.scene.add(projected.object);

  const circle = new GreatCircle({ name: 'slice' });
  shell.$('.circle-slot').append(circle.element);
  const plot = new CurvePlot({ name: 'speed' });
  shell.$('.plot-slot').append(plot.element);

  const angleInput = new AngleInput({
    labelHtml: renderTex('\\theta'),
    labelText: 'θ',
    spoken: (l) => t('racers.angleSpoken', l),
    lang,
    value: angleDeg,
    min: 1,
    max: 180,
    name: 'theta',
    onChange: (value) => {
      angleDeg = value;
      update();
    },
  });
  shell.$('.angle-slot').append(angleInput.element);
  tInput.addEventListener('input', () => {
    progress = Number(tInput.value) / 100;
    update();
  });

  const prediction = new Prediction({
    lang,
    name: 'nlerp-ratio',
    question: 'racers.question',
    choices: [
      { value: 'one', label: 'racers.one' },
      { value: 'sqrt2', label: 'racers.sqrt2' },
      { value: 'two', label: 'racers.two' },
      { value: 'four', label: 'racers.four' },
    ],
    onCommit: () => update(),
    onReset: () => update(),
  });
  shell.$('.prediction-box').append(prediction.element);
  // the step's goal, when the lesson gives it here: reached once the student has guessed and seen the result
  const stepGoal = props.goal ? new StepGoal({ lang, text: props.goal }) : null;
  if (stepGoal) shell.$('.goal-box').append(stepGoal.element);

  /** NLERP's fastest over its slowest speed along t, for a turn of `radians` */
  function nlerpRatio(radians) {
    const speeds = core.interpolationPath(
      'nlerp',
      IDENTITY,
      core.quatFromAxisAngle(axis, radians),
      SAMPLES,
      {},
    ).angularSpeed;
    return Math.max(...speeds) / Math.min(...speeds);
  }
  // the answer to the question, from the core at 180° whatever the angle set: the choice nearest its ratio
  const ratioAt180 = nlerpRatio(Math.PI);
  const answer = Object.keys(ANSWERS).reduce((best, key) =>
    Math.abs(ANSWERS[key] - ratioAt180) < Math.abs(ANSWERS[best] - ratioAt180) ? key : best,
  );

  const dot = (a, b) => a.reduce((sum, c, i) => sum + c * b[i], 0);

  function update() {
    const q0 = IDENTITY;
    const q1 = core.quatFromAxisAngle(axis, degToRad(angleDeg));
    const paths = ['lerp', 'nlerp', 'slerp'].map((method) =>
      core.interpolationPath(method, q0, q1, SAMPLES, {}),
    );
    const at = {
      lerp: core.lerp(q0, q1, progress),
      nlerp: core.nlerp(q0, q1, progress),
      slerp: core.slerp(q0, q1, progress),
    };
    const norm = core.quatNorm(at.lerp);
    // LERP applied as p ↦ q p q*: the rotation of q/|q| scaled by |q|²
    const lerpMap = core.matrixFromQuat(core.quatNormalize(at.lerp)).map((c) => c * norm * norm);
    setObjectLinearMap(bodies[0], lerpMap, PLACES[0]);
    setObjectRotation(bodies[1], core.matrixFromQuat(at.nlerp), PLACES[1]);
    setObjectRotation(bodies[2], core.matrixFromQuat(at.slerp), PLACES[2]);

    // the plane of q₀ and q₁: e₁ = q₀, e₂ the unit part of q₁ across q₀ (q₁ is not ±q₀: θ is at least 1°)
    const d = dot(q0, q1);
    const across = q1.map((c, i) => c - d * q0[i]);
    const acrossNorm = Math.hypot(...across);
    const e2 = across.map((c) => c / acrossNorm);
    const plane = (q) => [dot(q, q0), dot(q, e2)];
    const arcEnd = Math.atan2(acrossNorm, d);
    circle.draw({
      axes: { e1: '', e2: '' },
      arcs: [{ from: 0, to: arcEnd, kind: 'geodesic' }],
      chords: [{ from: plane(q0), to: plane(q1), kind: 'path' }],
      points: [
        { name: 'q₀', at: plane(q0), kind: 'muted' },
        { name: 'q₁', at: plane(q1), kind: 'muted' },
        { name: 'L', at: plane(at.lerp), kind: 'hollow' },
        { name: 'N', at: plane(at.nlerp), kind: 'filled' },
        { name: 'S', at: plane(at.slerp), kind: 'filled' },
      ],
    });

    const drawnOnS3 = projected.update(q0, q1, at);
    projectionView.requestRender();
    shell.$('.racers-projection').dataset.values = JSON.stringify(drawnOnS3);

    const ts = Array.from({ length: SAMPLES }, (_, k) => k / (SAMPLES - 1));
    const [lerpSpeed, nlerpSpeed, slerpSpeed] = paths.map((p) => Array.from(p.angularSpeed));
    const top = Math.max(...nlerpSpeed, ...slerpSpeed);
    const yMax = Math.max(90, Math.ceil(radToDeg(top) / 90) * 90);
    const yTicks = [0, yMax / 2, yMax].map((v) => ({ at: v, text: formatNumber(v, language, 0) }));
    plot.draw({
      x: {
        min: 0,
        max: 1,
        name: 't',
        ticks: [0, 0.5, 1].map((v) => ({ at: v, text: formatNumber(v, language, 1) })),
      },
      y: { min: 0, max: yMax, name: t('racers.speedAxis', language), ticks: yTicks },
      series: [
        { name: 'nlerp', kind: 'b', points: ts.map((s, k) => [s, radToDeg(nlerpSpeed[k])]) },
        { name: 'slerp', kind: 'c', points: ts.map((s, k) => [s, radToDeg(slerpSpeed[k])]) },
        { name: 'lerp', kind: 'a', dashed: true, points: ts.map((s, k) => [s, radToDeg(lerpSpeed[k])]) },
      ],
      marks: [progress],
    });

    const k = Math.round(progress * (SAMPLES - 1));
    const minSpeed = Math.min(...nlerpSpeed);
    const maxSpeed = Math.max(...nlerpSpeed);
    const gap = core.geodesicAngle(at.nlerp, at.slerp);
    const tText = formatNumber(progress, language, 2);
    readout('norm').textContent = t('racers.norm', language, {
      t: tText,
      norm: formatNumber(norm, language, 4),
      scale: formatNumber(norm * norm, language, 4),
    });
    readout('speeds').textContent = t('racers.speeds', language, {
      t: tText,
      nlerp: speedText(nlerpSpeed[k], language),
      slerp: speedText(slerpSpeed[k], language),
    });
    readout('ratio').textContent = t('racers.ratio', language, {
      min: speedText(minSpeed, language),
      max: speedText(maxSpeed, language),
      ratio: formatNumber(maxSpeed / minSpeed, language, 3),
      slerp: speedText(slerpSpeed[0], language),
    });
    readout('ahead').textContent = t('racers.ahead', language, {
      t: tText,
      gap: `${formatNumber(radToDeg(gap), language, 2)}°`,
    });

    const { steps, lerpNorms } = drawnOnS3.ticks;
    const degreesText = (radians) => `${formatNumber(radToDeg(radians), language, 2)}°`;
    readout('ticks').textContent = t('racers.ticks', language, {
      slerp: degreesText(steps.slerp[0]),
      ends: degreesText(steps.nlerp[0]),
      middle: degreesText(Math.max(...steps.nlerp)),
      norm: formatNumber(Math.min(...lerpNorms), language, 4),
    });

    tInput.value = String(Math.round(progress * 100));
    tInput.setAttribute('aria-valuetext', String(Math.round(progress * 100)));
    if (prediction.revealed) prediction.judge(prediction.committed === answer);
    numbers.dataset.reveal = prediction.revealed ? 'shown' : 'hidden';
    numbers.dataset.values = JSON.stringify({
      angleDeg,
      t: progress,
      q1,
      lerp: at.lerp,
      nlerp: at.nlerp,
      slerp: at.slerp,
      norm,
      speedsAtT: { lerp: lerpSpeed[k], nlerp: nlerpSpeed[k], slerp: slerpSpeed[k] },
      nlerpMin: minSpeed,
      nlerpMax: maxSpeed,
      slerpMin: Math.min(...slerpSpeed),
      slerpMax: Math.max(...slerpSpeed),
      lerpNormMin: Math.min(...paths[0].norms),
      gap,
      ratioAt180,
      answer,
    });
    view.requestRender();
    if (prediction.revealed) done = true;
    stepGoal?.setDone(done);
    save({ angle: angleDeg, t: progress, done });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    angleInput.setLanguage(next);
    prediction.setLanguage(next);
    stepGoal?.setLanguage(next);
    const labels = {
      t: 'racers.tLabel',
      caption: 'racers.caption',
      projectionCaption: 'racers.projectionCaption',
      legendLerp: 'racers.legendLerp',
      legendNlerp: 'racers.legendNlerp',
      legendSlerp: 'racers.legendSlerp',
    };
    for (const [name, key] of Object.entries(labels))
      shell.$(`[data-label="${name}"]`).textContent = t(key, next);
    tInput.setAttribute('aria-label', t('racers.tSpoken', next));
    circle.setLabel(t('racers.circle', next));
    plot.setLabel(t('racers.plot', next));
    update();
  }

  setLanguage(lang);
  // the projection's first view: on the arc, from beside it (the student may turn it from there)
  const { target, position } = projected.viewpoint();
  projectionView.controls.target.set(...target);
  projectionView.camera.position.set(...position);
  projectionView.controls.update();
  return { setLanguage, destroy: shell.destroy };
}
