import { makeFrameAxes } from '../../scene/frame-axes.js';
import { makeAsymmetricBody } from '../../scene/body.js';
import { makeGhostBody } from '../../scene/ghost.js';
import { setObjectRotation } from '../../scene/adapter.js';
import { mountEulerAngles } from '../../controls/euler-angle-input/euler-angle-input.js';
import { GreatCircle } from '../../controls/great-circle/great-circle.js';
import { Prediction } from '../../controls/prediction/prediction.js';
import { StepGoal } from '../../controls/step-goal/step-goal.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { degToRad, radToDeg } from '../../controls/format/units.js';
import { formatError, formatNumber } from '../../controls/format/format.js';
import { TPlayer } from '../../controls/t-player/t-player.js';
import { formatVector } from '../../controls/format/format-vector.js';
import { t } from '../../i18n/i18n.js';
import './shortest-path.css';

/** the bodies' places in the scene: mix on the left, slerp on the right */
const LEFT = [-0.95, 0, 0];
const RIGHT = [0.95, 0, 0];
/**
 * below this (radians) q₁ = ±q₀: one orientation, nothing to interpolate (and slerpNaive, which divides by sin Ω,
 * may refuse two triples that give one rotation up to rounding, as at the lock)
 */
const SAME = 1e-6;
/** playing runs t from 0 to 1 in this time */
const PLAY_MS = 3000;

const degrees = (radians, lang) => `${formatNumber(radToDeg(radians), lang, 1)}°`;

/**
 * The shortest path, and the sign check that finds it. q and −q are one rotation (their matrices agree), but on S³
 * they are opposite points, so interpolating from q₀ "to q₁" has two great arcs to choose from: towards q₁ and towards
 * −q₁, of lengths Ω and π − Ω, and the body turns by twice the arc, θ or 360° − θ. GLM's `mix` follows q₁ as it is
 * given (`core.slerpNaive`, the sine formula with no sign check); GLM's `slerp` first negates q₁ when q₀·q₁ < 0
 * (`core.slerp`). Two bodies run side by side at the same t; the angle each has turned is read off
 * q₀* q(t) with `core.angleFromQuatByAtan2`, in [0°, 360°], so that the long way shows as more than 180°.
 * The student first says which way the `mix` body turns; the paths stay hidden until then.
 * Props and their defaults: props.js. Saved: { angles1, flipped, t, done }.
 */
export function mount(host, { core, props, lang, saved, save }) {
  let done = saved?.done === true;
  const { sequence, kind } = props;
  let angles0 = props.angles0;
  let angles1 = props.angles1;
  let flipped = props.flipped;
  let along = props.t;
  let language = lang;

  const shell = widgetShell(host, {
    name: 'shortest-path',
    title: 'shortestPath.title',
    hint: 'shortestPath.hint',
    sceneLabel: 'shortestPath.scene',
    camera: [0, -3.1, 1.3],
    layout: `
    <div class="goal-box"></div>
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <div class="path-inputs">
      <div data-body="0"><p class="path-heading" data-label="start"></p></div>
      <div data-body="1"><p class="path-heading" data-label="end"></p>
        <button type="button" data-action="flip" aria-pressed="false"></button></div>
    </div>
    <div class="path-numbers">
      <p class="readout-formula" data-readout="q0"></p>
      <p class="readout-formula" data-readout="q1"></p>
      <p class="readout-line" data-readout="same"></p>
      <p class="readout-line path-dot" data-readout="dot" aria-live="polite"></p>
    </div>
    <div class="prediction-box"></div>
    <div class="path-result" data-reveal="hidden">
      <div class="path-time">
        <label class="path-along"><span data-label="t"></span>
          <input type="range" data-input="t" min="0" max="100" step="1" value="0"></label>
        <button type="button" data-action="play" aria-pressed="false"></button>
      </div>
      <div class="path-s3">
        <figure class="path-circle"><div class="circle-slot"></div><figcaption data-label="caption"></figcaption></figure>
        <div class="path-turns">
          <p class="readout-line path-mix" data-readout="mix"></p>
          <p class="readout-line path-slerp" data-readout="slerp"></p>
          <p class="readout-line" data-readout="sum"></p>
          <p class="readout-line path-rule" data-readout="rule"></p>
        </div>
      </div>
    </div>`,
  });
  const readout = (name) => shell.$(`[data-readout="${name}"]`);
  const result = shell.$('.path-result');
  const flipButton = shell.$('[data-action="flip"]');
  const playButton = shell.$('[data-action="play"]');
  const alongInput = shell.$('[data-input="t"]');

  const { view } = shell;
  const bodies = [makeAsymmetricBody(), makeAsymmetricBody()];
  const targets = [0, 1].map(() => makeGhostBody({ color: 0x55575f, opacity: 0.5, wireframe: true }));
  const frames = [LEFT, RIGHT].map((at) => {
    const axes = makeFrameAxes({ labelHeight: 0.18, opacity: 0.45 });
    axes.position.set(...at);
    return axes;
  });
  view.scene.add(...frames, ...targets, ...bodies);

  const circle = new GreatCircle({ name: 'paths' });
  shell.$('.circle-slot').append(circle.element);

  const inputs = [
    mountEulerAngles(shell.$('[data-body="0"]'), { sequence, kind, angles: angles0, lang }, (next) => {
      angles0 = next;
      update();
    }),
    mountEulerAngles(shell.$('[data-body="1"]'), { sequence, kind, angles: angles1, lang }, (next) => {
      angles1 = next;
      update();
    }),
  ];
  // the flip button sits under q₁'s angles
  shell.$('[data-body="1"]').append(flipButton);

  const prediction = new Prediction({
    lang,
    name: 'which-way',
    question: 'shortestPath.question',
    choices: [
      { value: 'short', label: 'shortestPath.short' },
      { value: 'long', label: 'shortestPath.long' },
    ],
    onCommit: () => update(),
    onReset: () => update(),
  });
  shell.$('.prediction-box').append(prediction.element);
  const stepGoal = props.goal ? new StepGoal({ lang, text: props.goal }) : null;
  if (stepGoal) shell.$('.goal-box').append(stepGoal.element);

  flipButton.addEventListener('click', () => {
    flipped = !flipped;
    update();
  });
  const player = new TPlayer({
    input: alongInput,
    button: playButton,
    durationMs: PLAY_MS,
    current: () => along,
    onChange: (value) => {
      along = value;
      update();
    },
    words: { play: 'shortestPath.play', pause: 'shortestPath.pause', spoken: 'shortestPath.tSpoken' },
  });
  shell.onDestroy(() => player.stop());

  function update() {
    const q0 = core.quatFromEuler(sequence, kind, angles0.map(degToRad));
    const given = core.quatFromEuler(sequence, kind, angles1.map(degToRad));
    const q1 = flipped ? given.map((c) => -c) : given;
    // q₀·q₁ is the real part of q₀* q₁
    const dot = core.quatMultiply(core.quatConjugate(q0), q1)[0];
    const target = core.matrixFromQuat(q1);
    const opposite = core.matrixFromQuat(q1.map((c) => -c));
    const sameError = Math.max(...target.map((c, i) => Math.abs(c - opposite[i])));
    const theta = core.geodesicAngle(q0, q1);
    const equal = theta < SAME;
    // what the body has turned by, from q₀ to q: the angle of q₀* q with its sign kept, in [0, 2π]
    const turned = (q) => core.angleFromQuatByAtan2(core.quatMultiply(core.quatConjugate(q0), q));
    const shown = prediction.revealed ? along : 0;
    const mixNow = equal ? q0 : core.slerpNaive(q0, q1, shown);
    const slerpNow = equal ? q0 : core.slerp(q0, q1, shown);
    const mixTotal = equal ? 0 : turned(q1);
    const slerpTotal = theta;
    const answer = mixTotal > Math.PI ? 'long' : 'short';

    setObjectRotation(bodies[0], core.matrixFromQuat(mixNow), LEFT);
    setObjectRotation(bodies[1], core.matrixFromQuat(slerpNow), RIGHT);
    setObjectRotation(targets[0], target, LEFT);
    setObjectRotation(targets[1], target, RIGHT);

    flipButton.setAttribute('aria-pressed', String(flipped));
    readout('q0').textContent = t('shortestPath.q0', language, { q: formatVector(q0, language) });
    readout('q1').textContent = t('shortestPath.q1', language, { q: formatVector(q1, language) });
    readout('same').textContent = t('shortestPath.same', language, {
      error: formatError(sameError, language),
    });
    readout('dot').textContent = t(
      dot < 0 ? 'shortestPath.dotNegative' : 'shortestPath.dotPositive',
      language,
      {
        dot: formatNumber(dot, language, 4),
      },
    );
    readout('dot').dataset.sign = dot < 0 ? 'negative' : 'positive';

    const mixTurned = turned(mixNow);
    const slerpTurned = turned(slerpNow);
    player.show(along, language);
    if (equal) {
      readout('mix').textContent = t('shortestPath.equal', language);
      readout('slerp').textContent = '';
      readout('sum').textContent = '';
    } else {
      readout('mix').textContent = t('shortestPath.mix', language, {
        now: degrees(mixTurned, language),
        total: degrees(mixTotal, language),
      });
      readout('slerp').textContent = t('shortestPath.slerp', language, {
        now: degrees(slerpTurned, language),
        total: degrees(slerpTotal, language),
      });
      readout('sum').textContent =
        dot < 0
          ? t('shortestPath.sum', language, { sum: degrees(mixTotal + slerpTotal, language) })
          : t('shortestPath.agree', language);
    }

    // the plane of q₀ and q₁: e₁ = q₀, e₂ the unit part of q₁ across q₀; q₁ sits at (q₀·q₁, |q₁ − (q₀·q₁) q₀|)
    const across = Math.sqrt(Math.max(0, 1 - dot * dot));
    const toGiven = Math.atan2(across, dot); // mix's arc, towards q₁ as given, in [0, π]
    const toNearer = dot >= 0 ? toGiven : toGiven - Math.PI; // slerp's arc, towards −q₁ when that is nearer
    const moving = shown > 0 && shown < 1 && !equal;
    circle.draw({
      axes: { e1: '', e2: '' },
      arcs: equal
        ? []
        : [
            { from: 0, to: toGiven, kind: 'path' },
            { from: 0, to: toNearer, kind: 'geodesic' },
          ],
      points: [
        { name: 'q₀', at: [1, 0], kind: 'filled' },
        { name: 'q₁', at: [dot, across], kind: 'filled' },
        { name: '−q₁', at: [-dot, -across], kind: 'hollow' },
        ...(moving
          ? [
              { name: 'm', at: [Math.cos(shown * toGiven), Math.sin(shown * toGiven)], kind: 'hollow' },
              { name: 's', at: [Math.cos(shown * toNearer), Math.sin(shown * toNearer)], kind: 'hollow' },
            ]
          : []),
      ],
    });

    if (prediction.revealed) prediction.judge(prediction.committed === answer);
    result.dataset.reveal = prediction.revealed ? 'shown' : 'hidden';
    result.dataset.values = JSON.stringify({
      angles0,
      angles1,
      flipped,
      t: along,
      q0,
      q1,
      dot,
      sameError,
      theta,
      mixNow,
      slerpNow,
      mixTurned,
      slerpTurned,
      mixTotal,
      slerpTotal,
      answer,
    });
    view.requestRender();
    if (prediction.revealed) done = true;
    stepGoal?.setDone(done);
    save({ angles1: [...angles1], flipped, t: along, done });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    player.setLanguage(next);
    inputs.forEach((input) => input.setLanguage(next));
    prediction.setLanguage(next);
    stepGoal?.setLanguage(next);
    const labels = {
      start: 'shortestPath.start',
      end: 'shortestPath.end',
      t: 'shortestPath.tLabel',
      caption: 'shortestPath.caption',
    };
    for (const [name, key] of Object.entries(labels))
      shell.$(`[data-label="${name}"]`).textContent = t(key, next);
    readout('rule').textContent = t('shortestPath.rule', next);
    flipButton.textContent = t('shortestPath.flip', next);
    circle.setLabel(t('shortestPath.circle', next));
    update();
  }

  setLanguage(lang);
  if (!props.predict) {
    prediction.element.hidden = true;
    prediction.commit(JSON.parse(result.dataset.values).answer);
  }
  return { setLanguage, destroy: shell.destroy };
}
