import { makeFrameAxes } from '../../scene/frame-axes.js';
import { makeAsymmetricBody } from '../../scene/body.js';
import { makePolyline } from '../../scene/polyline.js';
import { setObjectRotation } from '../../scene/adapter.js';
import { mountEulerAngles } from '../../controls/euler-angle-input/euler-angle-input.js';
import { Prediction } from '../../controls/prediction/prediction.js';
import { StepGoal } from '../../controls/step-goal/step-goal.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { degToRad, radToDeg } from '../../controls/format/units.js';
import { formatNumber } from '../../controls/format/format.js';
import { t } from '../../i18n/i18n.js';
import './euler-detour.css';

/** the bodies' places in the scene */
const LEFT = [-0.95, 0, 0];
const RIGHT = [0.95, 0, 0];
/** the tip of the body's nose, in its own frame (body.js: the nose along +x, scaled by 1.25) */
const NOSE = [0.84, 0, 0];
/** small steps along a path: its length is the sum of the angles of the steps */
const STEPS = 240;
/** two path lengths closer than this (radians) are "as long" */
const SAME_LENGTH = degToRad(0.5);
const TRACE_COLORS = { euler: 0xd9480f, slerp: 0x1f6fd1 };
const PRESETS = {
  far: [
    [-40, 10, 0],
    [60, 10, 50],
  ],
  middle: [
    [-90, 60, 90],
    [90, 60, -90],
  ],
  lock: [
    [-90, 80, 90],
    [90, 80, -90],
  ],
};

const degrees = (radians, lang, digits = 1) => `${formatNumber(radToDeg(radians), lang, digits)}°`;

/**
 * Why interpolating Euler angles is awkward: two orientations set by Euler angles; one body follows the linear
 * interpolation of the three angles (core.quatFromEuler of (1 − t) a₀ + t a₁), the other core.slerp of the same two
 * quaternions, and the tip of each one's nose leaves its trace (core.quatRotate). How much each body turns on the way
 * is the length of its path of rotations, summed over small steps with core.geodesicAngle; SLERP's is the distance of
 * the two orientations, the angles' can be far longer, nearly a full turn near the lock. The student first says
 * which body turns less; the lengths stay hidden until then.
 * Props and their defaults: props.js. Saved: { angles0, angles1, t, done }.
 */
export function mount(host, { core, props, lang, saved, save }) {
  let done = saved?.done === true;
  const { sequence, kind } = props;
  let angles0 = props.angles0;
  let angles1 = props.angles1;
  let progress = props.t;
  let language = lang;

  const shell = widgetShell(host, {
    name: 'euler-detour',
    title: 'eulerDetour.title',
    hint: 'eulerDetour.hint',
    sceneLabel: 'eulerDetour.scene',
    camera: [0, -3.6, 1.8],
    layout: `
    <div class="goal-box"></div>
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <label class="detour-t"><span data-label="t"></span>
      <input type="range" data-input="t" min="0" max="100" step="1" value="0"></label>
    <p class="readout-line" data-readout="now"></p>
    <div class="detour-presets"><span data-label="presets"></span>${Object.keys(PRESETS)
      .map((name) => `<button type="button" data-preset="${name}"></button>`)
      .join('')}</div>
    <div class="detour-inputs">
      <div data-end="0"><p class="detour-heading" data-label="start"></p></div>
      <div data-end="1"><p class="detour-heading" data-label="end"></p></div>
    </div>
    <div class="prediction-box"></div>
    <div class="detour-lengths" data-reveal="hidden">
      <p class="readout-line" data-readout="distance"></p>
      <p class="readout-line" data-readout="euler"></p>
      <p class="readout-line" data-readout="slerp"></p>
      <p class="readout-line" data-readout="ratio"></p>
      <p class="readout-line" data-readout="gap"></p>
    </div>`,
  });
  const readout = (name) => shell.$(`[data-readout="${name}"]`);
  const lengths = shell.$('.detour-lengths');
  const tInput = shell.$('[data-input="t"]');

  const { view } = shell;
  const bodies = { euler: makeAsymmetricBody(), slerp: makeAsymmetricBody() };
  const frames = [LEFT, RIGHT].map((at) => {
    const axes = makeFrameAxes({ labelHeight: 0.18, opacity: 0.4 });
    axes.position.set(...at);
    return axes;
  });
  view.scene.add(...frames, bodies.euler, bodies.slerp);
  /** @type {Record<string, import('three').Line | null>} */
  const traces = { euler: null, slerp: null };

  const inputs = [0, 1].map((end) =>
    mountEulerAngles(
      shell.$(`[data-end="${end}"]`),
      { sequence, kind, angles: end ? angles1 : angles0, lang },
      (next) => {
        if (end) angles1 = next;
        else angles0 = next;
        update();
      },
    ),
  );

  const prediction = new Prediction({
    lang,
    name: 'shorter-path',
    question: 'eulerDetour.question',
    choices: [
      { value: 'euler', label: 'eulerDetour.euler' },
      { value: 'slerp', label: 'eulerDetour.slerp' },
      { value: 'same', label: 'eulerDetour.same' },
    ],
    onCommit: () => update(),
    onReset: () => update(),
  });
  shell.$('.prediction-box').append(prediction.element);
  // the step's goal, when the lesson gives it here: reached once the student has guessed and seen the result
  const stepGoal = props.goal ? new StepGoal({ lang, text: props.goal }) : null;
  if (stepGoal) shell.$('.goal-box').append(stepGoal.element);

  tInput.addEventListener('input', () => {
    progress = Number(tInput.value) / 100;
    update();
  });
  for (const button of shell.$$('[data-preset]')) {
    button.addEventListener('click', () => {
      const [a0, a1] = PRESETS[button.dataset.preset];
      inputs[0].show(a0);
      inputs[1].show(a1);
      angles0 = inputs[0].value;
      angles1 = inputs[1].value;
      prediction.reset();
    });
  }

  /** the triple part way, degrees: each angle interpolated on its own, as an animation of the angles would */
  const anglesAt = (s) => angles0.map((a, i) => (1 - s) * a + s * angles1[i]);
  const eulerQuat = (s) => core.quatFromEuler(sequence, kind, anglesAt(s).map(degToRad));

  /** The rotations of the angles' path at `steps` + 1 evenly spaced s in [0, upTo], and the path's length. */
  function eulerPath(upTo, steps) {
    const quats = [];
    let length = 0;
    for (let k = 0; k <= steps; k++) {
      quats.push(eulerQuat((upTo * k) / steps));
      if (k > 0) length += core.geodesicAngle(quats[k - 1], quats[k]);
    }
    return { quats, length };
  }

  function setTrace(name, quats, at) {
    if (traces[name]) {
      view.scene.remove(traces[name]);
      traces[name].geometry.dispose();
      traces[name].material.dispose();
    }
    const points = quats.map((q) => core.quatRotate(q, NOSE).map((c, i) => c + at[i]));
    traces[name] = makePolyline(points, { color: TRACE_COLORS[name] });
    view.scene.add(traces[name]);
  }

  function update() {
    const q0 = eulerQuat(0);
    const q1 = eulerQuat(1);
    const whole = eulerPath(1, STEPS);
    const sofar = eulerPath(progress, Math.max(1, Math.ceil(STEPS * progress)));
    const slerpQuats = Array.from({ length: STEPS + 1 }, (_, k) => core.slerp(q0, q1, k / STEPS));
    const distance = core.geodesicAngle(q0, q1);
    const qEuler = eulerQuat(progress);
    const qSlerp = core.slerp(q0, q1, progress);
    const slerpSoFar = core.geodesicAngle(q0, qSlerp);
    const gap = core.geodesicAngle(qEuler, qSlerp);

    setObjectRotation(bodies.euler, core.matrixFromQuat(qEuler), LEFT);
    setObjectRotation(bodies.slerp, core.matrixFromQuat(qSlerp), RIGHT);
    setTrace('euler', whole.quats, LEFT);
    setTrace('slerp', slerpQuats, RIGHT);

    tInput.value = String(Math.round(progress * 100));
    tInput.setAttribute('aria-valuetext', String(Math.round(progress * 100)));
    const tText = formatNumber(progress, language, 2);
    const now = anglesAt(progress).map((a) => `${formatNumber(a, language, 1)}°`);
    readout('now').textContent = t('eulerDetour.now', language, { t: tText, angles: `(${now.join(' ; ')})` });
    readout('distance').textContent = t('eulerDetour.distance', language, {
      distance: degrees(distance, language),
    });
    readout('euler').textContent = t('eulerDetour.eulerLength', language, {
      total: degrees(whole.length, language),
      sofar: degrees(sofar.length, language),
    });
    readout('slerp').textContent = t('eulerDetour.slerpLength', language, {
      total: degrees(distance, language),
      sofar: degrees(slerpSoFar, language),
    });
    readout('ratio').textContent =
      distance > SAME_LENGTH
        ? t('eulerDetour.ratio', language, { ratio: formatNumber(whole.length / distance, language, 2) })
        : '';
    readout('gap').textContent = t('eulerDetour.gap', language, { t: tText, gap: degrees(gap, language) });

    const answer =
      Math.abs(whole.length - distance) < SAME_LENGTH ? 'same' : whole.length < distance ? 'euler' : 'slerp';
    if (prediction.revealed) prediction.judge(prediction.committed === answer);
    lengths.dataset.reveal = prediction.revealed ? 'shown' : 'hidden';
    lengths.dataset.values = JSON.stringify({
      sequence,
      kind,
      angles0,
      angles1,
      t: progress,
      steps: STEPS,
      q0,
      q1,
      qEuler,
      qSlerp,
      distance,
      eulerLength: whole.length,
      eulerSoFar: sofar.length,
      slerpSoFar,
      gap,
      answer,
    });
    view.requestRender();
    if (prediction.revealed) done = true;
    stepGoal?.setDone(done);
    save({ angles0: [...angles0], angles1: [...angles1], t: progress, done });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    inputs.forEach((input) => input.setLanguage(next));
    prediction.setLanguage(next);
    stepGoal?.setLanguage(next);
    const labels = {
      presets: 'eulerDetour.presets',
      start: 'eulerDetour.start',
      end: 'eulerDetour.end',
      t: 'eulerDetour.tLabel',
    };
    for (const [name, key] of Object.entries(labels))
      shell.$(`[data-label="${name}"]`).textContent = t(key, next);
    const presetWords = {
      far: 'eulerDetour.preset.far',
      middle: 'eulerDetour.preset.middle',
      lock: 'eulerDetour.preset.lock',
    };
    for (const button of shell.$$('[data-preset]'))
      button.textContent = t(presetWords[button.dataset.preset], next);
    tInput.setAttribute('aria-label', t('eulerDetour.tSpoken', next));
    update();
  }

  shell.onDestroy(() => {
    for (const line of Object.values(traces)) {
      line?.geometry.dispose();
      line?.material.dispose();
    }
  });
  setLanguage(lang);
  return { setLanguage, destroy: shell.destroy };
}
