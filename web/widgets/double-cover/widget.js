import { makeFrameAxes } from '../../scene/frame-axes.js';
import { makeAsymmetricBody } from '../../scene/body.js';
import { setObjectRotation } from '../../scene/adapter.js';
import { AngleInput } from '../../controls/angle-input/angle-input.js';
import { GreatCircle } from '../../controls/great-circle/great-circle.js';
import { Prediction } from '../../controls/prediction/prediction.js';
import { StepGoal } from '../../controls/step-goal/step-goal.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { degToRad, radToDeg } from '../../controls/format/units.js';
import { formatError, formatNumber } from '../../controls/format/format.js';
import { formatVector } from '../../controls/format/format-vector.js';
import { renderTex } from '../../content/tex.js';
import { t } from '../../i18n/i18n.js';
import { PLATES, TURN_AXIS, beltQuats, plateQuat } from './belt-path.js';
import { BODY_X, makeBelt } from './belt.js';
import './double-cover.css';

const IDENTITY = [1, 0, 0, 0];
/** how many untwisting stages are tried to measure how far the body would move */
const UNTANGLE_SAMPLES = 33;
/** below this (radians, or a distance in R⁴), two rotations or two quaternions are the same */
const SAME = 1e-9;
/** playing turns the body at this rate (degrees per second); untwisting takes UNTANGLE_MS */
const TURN_RATE = 120;
const UNTANGLE_MS = 2500;
/** the answer the core's q after a full turn gives, by its w */
const answerOf = (w) => (w > 1 - SAME ? 'one' : w < -1 + SAME ? 'minusOne' : 'equator');

const reducedMotion = () => window.matchMedia?.('(prefers-reduced-motion: reduce)').matches ?? false;
const degrees = (radians, lang) => `${formatNumber(radToDeg(radians), lang, 1)}°`;

/**
 * The double cover of SO(3) by S³, lived through: a body turns about x by θ ∈ [0°, 720°], tied to a fixed wall by
 * a belt of plates (belt-path.js gives each plate its quaternion, from the core). Its quaternion q(θ) =
 * core.quatFromAxisAngle(x, θ) runs along the great circle of S³ through 1 and i at half the body's speed: at 360°
 * the body is back but q = −1; 720° brings q home. Untwisting the belt (half of each plate's turn about an axis that
 * tilts from x to −x) leaves the body still only when q = 1. The student first says where q is after 360°; the
 * circle and q's readouts stay hidden until then.
 * Props and their defaults: props.js. Saved: { angleDeg, done }.
 */
export function mount(host, { core, props, lang, saved, save }) {
  let done = saved?.done === true;
  let angleDeg = props.angleDeg;
  let untangle = 0;
  let language = lang;
  let frame = 0;

  const shell = widgetShell(host, {
    name: 'double-cover',
    title: 'doubleCover.title',
    hint: 'doubleCover.hint',
    sceneLabel: 'doubleCover.scene',
    camera: [0.1, -3.4, 1.4],
    layout: `
    <div class="goal-box"></div>
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <div class="cover-controls">
      <div class="angle-slot"></div>
      <button type="button" data-action="play" aria-pressed="false"></button>
      <label class="cover-untangle"><span data-label="untangle"></span>
        <input type="range" data-input="untangle" min="0" max="100" step="1" value="0"></label>
      <button type="button" data-action="untangle"></button>
    </div>
    <p class="readout-line" data-readout="body"></p>
    <div class="prediction-box"></div>
    <div class="cover-s3" data-reveal="hidden">
      <p class="readout-line cover-belt" data-readout="belt" aria-live="polite"></p>
      <figure class="cover-circle"><div class="circle-slot"></div><figcaption data-label="caption"></figcaption></figure>
      <div class="cover-numbers">
        <p class="readout-formula" data-readout="q"></p>
        <p class="readout-formula" data-readout="minus"></p>
        <p class="readout-line" data-readout="same"></p>
        <p class="readout-line" data-readout="home"></p>
      </div>
    </div>`,
  });
  const readout = (name) => shell.$(`[data-readout="${name}"]`);
  const s3 = shell.$('.cover-s3');
  const playButton = shell.$('[data-action="play"]');
  const untangleButton = shell.$('[data-action="untangle"]');
  const untangleInput = shell.$('[data-input="untangle"]');

  const { view } = shell;
  const body = makeAsymmetricBody();
  const belt = makeBelt();
  const axes = makeFrameAxes({ labelHeight: 0.2, opacity: 0.5 });
  axes.position.x = BODY_X;
  view.scene.add(axes, belt.group, body);

  const circle = new GreatCircle({ name: 'turn' });
  shell.$('.circle-slot').append(circle.element);

  const angleInput = new AngleInput({
    labelHtml: renderTex('\\theta'),
    labelText: 'θ',
    spoken: (l) => t('doubleCover.angle', l),
    lang,
    value: angleDeg,
    min: 0,
    max: 720,
    name: 'turn',
    onChange: (value) => {
      stop();
      setAngle(value);
    },
  });
  shell.$('.angle-slot').append(angleInput.element);

  const prediction = new Prediction({
    lang,
    name: 'after-full-turn',
    question: 'doubleCover.question',
    choices: [
      { value: 'one', label: 'doubleCover.atOne' },
      { value: 'minusOne', label: 'doubleCover.atMinusOne' },
      { value: 'equator', label: 'doubleCover.atEquator' },
    ],
    onCommit: () => update(),
    onReset: () => update(),
  });
  shell.$('.prediction-box').append(prediction.element);
  // the step's goal, when the lesson gives it here: reached once the student has guessed and seen the result
  const stepGoal = props.goal ? new StepGoal({ lang, text: props.goal }) : null;
  if (stepGoal) shell.$('.goal-box').append(stepGoal.element);

  untangleInput.addEventListener('input', () => {
    stop();
    untangle = Number(untangleInput.value) / 100;
    update();
  });
  playButton.addEventListener('click', () => (frame ? stop() : play()));
  untangleButton.addEventListener('click', () => {
    stop();
    animate(untangle, 1, UNTANGLE_MS * (1 - untangle), (u) => {
      untangle = u;
      update();
    });
  });

  /** A new turn resets the belt to its even twist. */
  function setAngle(value) {
    angleDeg = value;
    untangle = 0;
    update();
  }

  function play() {
    const from = angleDeg >= 720 ? 0 : angleDeg;
    animate(from, 720, ((720 - from) / TURN_RATE) * 1000, (value) => {
      setAngle(Math.round(value * 10) / 10);
      angleInput.show(angleDeg);
    });
    playButton.setAttribute('aria-pressed', 'true');
    playButton.textContent = t('doubleCover.pause', language);
  }

  /** Moves a value from `from` to `to` over `ms` (in eight jumps for a reader who asks for less motion). */
  function animate(from, to, ms, set) {
    const start = performance.now();
    const jumps = reducedMotion() ? 8 : 0;
    const tick = (now) => {
      let f = ms > 0 ? Math.min(1, (now - start) / ms) : 1;
      if (jumps) f = Math.min(1, Math.ceil(f * jumps) / jumps);
      set(from + (to - from) * f);
      frame = f < 1 ? requestAnimationFrame(tick) : (stop(), 0);
    };
    frame = requestAnimationFrame(tick);
  }

  function stop() {
    if (frame) cancelAnimationFrame(frame);
    frame = 0;
    playButton.setAttribute('aria-pressed', 'false');
    playButton.textContent = t('doubleCover.play', language);
  }
  shell.onDestroy(stop);

  function update() {
    const theta = degToRad(angleDeg);
    const plates = beltQuats(core, theta, untangle);
    belt.pose(core.batch.matrixFromQuat(plates));
    const end = Array.from(plates.slice(4 * (PLATES - 1)));
    setObjectRotation(body, core.matrixFromQuat(end), [BODY_X, 0, 0]);
    untangleInput.value = String(Math.round(untangle * 100));
    // the slider's name says the unit (percent); its value is spoken as a plain number, as every slider's
    untangleInput.setAttribute('aria-valuetext', String(Math.round(untangle * 100)));

    // the body's own rotation, and how far the untwisting moves it: the largest angle between the belt's end at
    // each untwisting stage and at none
    const q = core.quatFromAxisAngle(TURN_AXIS, theta);
    const turned = core.geodesicAngle(end, IDENTITY);
    let largest = 0;
    for (let k = 0; k < UNTANGLE_SAMPLES; k++) {
      const bodyAtStage = plateQuat(core, theta, k / (UNTANGLE_SAMPLES - 1));
      largest = Math.max(largest, core.geodesicAngle(bodyAtStage, q));
    }
    const home = core.quatNorm(core.quatAdd(q, [-1, 0, 0, 0]));
    const minusQ = q.map((c) => -c);
    const R = core.matrixFromQuat(q);
    const Rminus = core.matrixFromQuat(minusQ);
    const sameError = Math.max(...R.map((c, i) => Math.abs(c - Rminus[i])));
    const full = core.quatFromAxisAngle(TURN_AXIS, 2 * Math.PI);

    readout('body').textContent = t('doubleCover.body', language, { angle: degrees(turned, language) });
    const beltState = q[0] > 1 - SAME ? 'untangles' : q[0] < -1 + SAME ? 'stuck' : 'turned';
    const beltWords = {
      untangles: 'doubleCover.untangles',
      stuck: 'doubleCover.stuck',
      turned: 'doubleCover.turned',
    };
    readout('belt').textContent = t(beltWords[beltState], language, {
      max: beltState === 'untangles' ? formatError(largest, language) : degrees(largest, language),
    });

    // q on its great circle, plane coordinates (q·1, q·i) = (w, x) read off the core's quaternion
    const travelled = [{ from: 0, to: theta / 2, kind: 'path' }];
    circle.draw({
      axes: { e1: 'w', e2: 'x' },
      arcs: theta > 0 ? travelled : [],
      points: [
        { name: '1', at: [1, 0], kind: 'muted' },
        { name: '−1', at: [-1, 0], kind: 'muted' },
        { name: '−q', at: [minusQ[0], minusQ[1]], kind: 'hollow' },
        { name: 'q', at: [q[0], q[1]], kind: 'filled' },
      ],
    });
    readout('q').textContent = t('doubleCover.quat', language, { q: formatVector(q, language) });
    readout('minus').textContent = t('doubleCover.minus', language, { q: formatVector(minusQ, language) });
    readout('same').textContent = t('doubleCover.same', language, {
      error: formatError(sameError, language),
    });
    readout('home').textContent = t('doubleCover.home', language, { distance: formatNumber(home, language) });

    if (prediction.revealed) prediction.judge(prediction.committed === answerOf(full[0]));
    s3.dataset.reveal = prediction.revealed ? 'shown' : 'hidden';
    s3.dataset.values = JSON.stringify({
      angleDeg,
      untangle,
      q,
      minusQ,
      sameError,
      home,
      plates: Array.from(plates),
      bodyTurned: turned,
      largestBodyMotion: largest,
      beltState,
    });
    view.requestRender();
    if (prediction.revealed) done = true;
    stepGoal?.setDone(done);
    save({ angleDeg, done });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    angleInput.setLanguage(next);
    prediction.setLanguage(next);
    stepGoal?.setLanguage(next);
    shell.$('[data-label="untangle"]').textContent = t('doubleCover.untangleLabel', next);
    shell.$('[data-label="caption"]').textContent = t('doubleCover.circleCaption', next);
    untangleInput.setAttribute('aria-label', t('doubleCover.untangleSpoken', next));
    untangleButton.textContent = t('doubleCover.untangle', next);
    playButton.textContent = t(frame ? 'doubleCover.pause' : 'doubleCover.play', next);
    circle.setLabel(t('doubleCover.circle', next));
    update();
  }

  setLanguage(lang);
  if (!props.predict) {
    prediction.element.hidden = true;
    prediction.commit(answerOf(core.quatFromAxisAngle(TURN_AXIS, 2 * Math.PI)[0]));
  }
  return { setLanguage, destroy: shell.destroy };
}
