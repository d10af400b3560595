import { makeFrameAxes } from '../../scene/frame-axes.js';
import { makeAsymmetricBody } from '../../scene/body.js';
import { makePoint } from '../../scene/point-marker.js';
import { makePolyline } from '../../scene/polyline.js';
import { setObjectRotation } from '../../scene/adapter.js';
import { mountEulerAngles } from '../../controls/euler-angle-input/euler-angle-input.js';
import { CurvePlot } from '../../controls/curve-plot/curve-plot.js';
import { Prediction } from '../../controls/prediction/prediction.js';
import { StepGoal } from '../../controls/step-goal/step-goal.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { degToRad } from '../../controls/format/units.js';
import { formatError, formatNumber } from '../../controls/format/format.js';
import { TPlayer } from '../../controls/t-player/t-player.js';
import { formatVector } from '../../controls/format/format-vector.js';
import { t } from '../../i18n/i18n.js';
import { PRESETS, PRESET_NAMES } from './presets.js';
import './keyframes.css';

/** the bodies' places in the scene: piecewise SLERP on the left, SQUAD on the right */
const PLACES = [
  [-0.95, 0, 0],
  [0.95, 0, 0],
];
const METHODS = ['piecewise-slerp', 'squad'];
/** samples of each curve along t: 240 steps, so that the keys of four or five fall on samples */
const SAMPLES = 241;
/** the point of the body whose trail is drawn: the tip of its nose (body.js), scene units */
const NOSE = [0.72, 0, 0];
/** a jump of ω smaller than this (rad per unit t) is no jerk: SQUAD's sides agree to about 1e-6 (docs/core-api.md) */
const NO_JUMP = 1e-4;
const PLAY_MS = 4000;
const SEQUENCE = 'ZYX';
const TRAIL_COLORS = [0xe08a00, 0x1f6fd1];
const PRESET_WORDS = {
  zigzag: 'keyframes.preset.zigzag',
  oneAxis: 'keyframes.preset.oneAxis',
  tumble: 'keyframes.preset.tumble',
};

/**
 * Several keyframes, and what joining them costs. Piecewise SLERP runs each segment at its own constant angular
 * velocity, so at an inner key ω jumps (a new axis, a new speed): the motion jerks. SQUAD (Shoemake's spherical
 * quadrangle, with the control points core.squadControlPoints makes) goes through the same keys with ω continuous.
 * Both curves, their angular speeds and the velocities either side of each key come from the core
 * (`core.keyframePath`, `core.keyframeAngularVelocity`); the trails of the bodies' noses are `core.batch.quatRotate`
 * of the curve's quaternions. The student first says where piecewise SLERP jerks; the speeds, the trails and the
 * t slider stay hidden until then.
 * Props and their defaults: props.js. Saved: { keys, t, done }.
 */
export function mount(host, { core, props, lang, saved, save }) {
  let done = saved?.done === true;
  let keys = props.keys.map((k) => [...k]);
  let along = props.t;
  let selected = 0;
  let language = lang;

  const shell = widgetShell(host, {
    name: 'keyframes',
    title: 'keyframes.title',
    hint: 'keyframes.hint',
    sceneLabel: 'keyframes.scene',
    camera: [0, -3.1, 1.5],
    layout: `
    <div class="goal-box"></div>
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <div class="key-presets"><span data-label="presets"></span>${PRESET_NAMES.map(
      (name) => `<button type="button" data-preset="${name}"></button>`,
    ).join('')}</div>
    <div class="key-picker"><span data-label="keys"></span><span class="key-buttons"></span></div>
    <div class="key-angles"></div>
    <p class="readout-formula" data-readout="key"></p>
    <div class="prediction-box"></div>
    <div class="key-result" data-reveal="hidden">
      <div class="key-time">
        <label class="key-along"><span data-label="t"></span>
          <input type="range" data-input="t" min="0" max="100" step="1" value="0"></label>
        <button type="button" data-action="play" aria-pressed="false"></button>
      </div>
      <figure class="key-plot"><div class="plot-slot"></div>
        <ul class="curve-legend"><li class="series-a" data-legend="piecewise"></li>
          <li class="series-b" data-legend="squad"></li></ul>
        <figcaption data-label="plotCaption"></figcaption></figure>
      <p class="readout-line" data-readout="jumps"></p>
      <p class="readout-line key-verdict" data-readout="verdict"></p>
    </div>`,
  });
  const readout = (name) => shell.$(`[data-readout="${name}"]`);
  const result = shell.$('.key-result');
  const alongInput = shell.$('[data-input="t"]');
  const playButton = shell.$('[data-action="play"]');

  const { view } = shell;
  const bodies = METHODS.map(() => makeAsymmetricBody());
  const axes = PLACES.map((at) => {
    const frameAxes = makeFrameAxes({ labelHeight: 0.18, opacity: 0.35 });
    frameAxes.position.set(...at);
    return frameAxes;
  });
  view.scene.add(...axes, ...bodies);
  /** what update() rebuilds: the trails and the keys' dots */
  let drawn = [];
  /** the keys, selection and reveal `drawn` was made for */
  let drawnFor = '';

  const plot = new CurvePlot({ name: 'angular-speed' });
  shell.$('.plot-slot').append(plot.element);

  const keyButtons = shell.$('.key-buttons');
  keyButtons.innerHTML = keys
    .map((_, i) => `<button type="button" data-key="${i}" aria-pressed="false">${i + 1}</button>`)
    .join('');
  const anglesInput = mountEulerAngles(
    shell.$('.key-angles'),
    { sequence: SEQUENCE, kind: 'intrinsic', angles: keys[selected], lang },
    (next) => {
      keys[selected] = [...next];
      update();
    },
  );

  const prediction = new Prediction({
    lang,
    name: 'where-jerk',
    question: 'keyframes.question',
    choices: [
      { value: 'keys', label: 'keyframes.atKeys' },
      { value: 'midway', label: 'keyframes.midway' },
      { value: 'nowhere', label: 'keyframes.nowhere' },
    ],
    onCommit: () => update(),
    onReset: () => update(),
  });
  shell.$('.prediction-box').append(prediction.element);
  const stepGoal = props.goal ? new StepGoal({ lang, text: props.goal }) : null;
  if (stepGoal) shell.$('.goal-box').append(stepGoal.element);

  for (const button of shell.$$('[data-key]')) {
    button.addEventListener('click', () => {
      selected = Number(button.dataset.key);
      anglesInput.show(keys[selected]);
      update();
    });
  }
  for (const button of shell.$$('[data-preset]')) {
    button.addEventListener('click', () => {
      // every preset has five keys; a lesson that asks for four takes the first four
      keys = PRESETS[button.dataset.preset].slice(0, keys.length).map((k) => [...k]);
      anglesInput.show(keys[selected]);
      // new keys, a new question (unless the lesson asks for none)
      if (props.predict) prediction.reset();
      else update();
    });
  }
  const player = new TPlayer({
    input: alongInput,
    button: playButton,
    durationMs: PLAY_MS,
    current: () => along,
    onChange: (value) => {
      along = value;
      update();
    },
    words: { play: 'keyframes.play', pause: 'keyframes.pause', spoken: 'keyframes.tSpoken' },
  });

  function clearDrawn() {
    for (const object of drawn) {
      view.scene.remove(object);
      object.traverse((node) => {
        node.geometry?.dispose();
        node.material?.dispose();
      });
    }
    drawn = [];
  }
  shell.onDestroy(() => {
    player.stop();
    clearDrawn();
  });

  /** the trail of the nose along a curve of `count` quaternions, moved to the body's place */
  function trail(quats, count, at) {
    const nose = new Float64Array(3 * count);
    for (let i = 0; i < count; i++) nose.set(NOSE, 3 * i);
    const tips = core.batch.quatRotate(quats, nose);
    return Array.from({ length: count }, (_, i) => [0, 1, 2].map((c) => tips[3 * i + c] + at[c]));
  }

  function update() {
    const quats = keys.map((angles) => core.quatFromEuler(SEQUENCE, 'intrinsic', angles.map(degToRad)));
    const inner = keys.map((_, i) => i / (keys.length - 1)).slice(1, -1);
    const paths = METHODS.map((method) => core.keyframePath(method, quats, SAMPLES));
    const now = METHODS.map((method) =>
      method === 'squad'
        ? core.squad(quats, core.squadControlPoints(quats), along)
        : core.piecewiseSlerp(quats, along),
    );
    // ‖ω⁺ − ω⁻‖ at each inner key: the velocity of the segment starting there minus that of the one ending there
    const jumps = METHODS.map((method) =>
      inner.map((at) => {
        const after = core.keyframeAngularVelocity(method, quats, at, false);
        const before = core.keyframeAngularVelocity(method, quats, at, true);
        return Math.hypot(...after.map((c, i) => c - before[i]));
      }),
    );
    const largest = jumps.map((list) => Math.max(0, ...list));
    const answer = largest[0] > NO_JUMP ? 'keys' : 'nowhere';
    const revealed = prediction.revealed;
    const shown = revealed ? along : 0;

    METHODS.forEach((_, m) => {
      const q = revealed ? now[m] : quats[0];
      setObjectRotation(bodies[m], core.matrixFromQuat(q), PLACES[m]);
    });
    // the keys' dots and the trails change with the keys, not with t: rebuilt only then (playing allocates nothing)
    const scenery = JSON.stringify([keys, selected, revealed]);
    if (scenery !== drawnFor) {
      drawnFor = scenery;
      clearDrawn();
      PLACES.forEach((at, m) => {
        for (const [i, q] of quats.entries()) {
          const dot = makePoint({ radius: i === selected ? 0.05 : 0.035, color: TRAIL_COLORS[m] });
          dot.position.set(...core.quatRotate(q, NOSE).map((c, k) => c + at[k]));
          drawn.push(dot);
        }
        if (revealed)
          drawn.push(makePolyline(trail(paths[m].quats, SAMPLES, at), { color: TRAIL_COLORS[m] }));
      });
      view.scene.add(...drawn);
    }

    for (const button of shell.$$('[data-key]'))
      button.setAttribute('aria-pressed', String(Number(button.dataset.key) === selected));
    readout('key').textContent = t('keyframes.keyAt', language, {
      n: selected + 1,
      t: formatNumber(selected / (keys.length - 1), language, 2),
      q: formatVector(quats[selected], language),
    });
    player.show(along, language);
    const list = (values) =>
      values.map((v) => formatError(v, language)).join(language === 'fr' ? ' ; ' : ', ');
    readout('jumps').textContent = t('keyframes.jumps', language, {
      piecewise: list(jumps[0]),
      squad: list(jumps[1]),
    });
    readout('verdict').textContent = t(
      answer === 'keys' ? 'keyframes.verdictKinks' : 'keyframes.verdictSmooth',
      language,
    );

    const speeds = paths.map((p) => Array.from(p.angularSpeed));
    const top = Math.max(1, Math.ceil(Math.max(...speeds.flat()) * 1.1));
    plot.draw({
      x: {
        min: 0,
        max: 1,
        name: t('keyframes.axisT', language),
        ticks: [0, 0.25, 0.5, 0.75, 1].map((s) => ({ at: s, text: formatNumber(s, language, 2) })),
      },
      y: {
        min: 0,
        max: top,
        name: t('keyframes.axisSpeed', language),
        ticks: [0, top / 2, top].map((s) => ({ at: s, text: formatNumber(s, language, 1) })),
      },
      marks: inner,
      cursor: shown,
      series: speeds.map((list, m) => ({
        name: METHODS[m],
        kind: 'ab'[m],
        points: list.map((speed, i) => [i / (SAMPLES - 1), speed]),
      })),
    });

    if (revealed) prediction.judge(prediction.committed === answer);
    result.dataset.reveal = revealed ? 'shown' : 'hidden';
    result.dataset.values = JSON.stringify({
      keys,
      t: along,
      quats,
      piecewiseNow: now[0],
      squadNow: now[1],
      speeds: { piecewise: speeds[0], squad: speeds[1] },
      jumps: { piecewise: jumps[0], squad: jumps[1] },
      answer,
    });
    view.requestRender();
    if (revealed) done = true;
    stepGoal?.setDone(done);
    save({ keys: keys.map((k) => [...k]), t: along, done });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    player.setLanguage(next);
    anglesInput.setLanguage(next);
    prediction.setLanguage(next);
    stepGoal?.setLanguage(next);
    const labels = {
      presets: 'keyframes.presets',
      keys: 'keyframes.keys',
      t: 'keyframes.tLabel',
      plotCaption: 'keyframes.plotCaption',
    };
    for (const [name, key] of Object.entries(labels))
      shell.$(`[data-label="${name}"]`).textContent = t(key, next);
    for (const button of shell.$$('[data-preset]'))
      button.textContent = t(PRESET_WORDS[button.dataset.preset], next);
    for (const button of shell.$$('[data-key]'))
      button.setAttribute('aria-label', t('keyframes.key', next, { n: Number(button.dataset.key) + 1 }));
    shell.$('[data-legend="piecewise"]').textContent = t('keyframes.legendPiecewise', next);
    shell.$('[data-legend="squad"]').textContent = t('keyframes.legendSquad', next);
    plot.setLabel(t('keyframes.plot', next));
    update();
  }

  setLanguage(lang);
  if (!props.predict) {
    prediction.element.hidden = true;
    prediction.commit(JSON.parse(result.dataset.values).answer);
  }
  return { setLanguage, destroy: shell.destroy };
}
