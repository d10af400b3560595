import { makeFrameAxes } from '../../scene/frame-axes.js';
import { makeAsymmetricBody } from '../../scene/body.js';
import { makeGhostBody } from '../../scene/ghost.js';
import { setObjectRotation } from '../../scene/adapter.js';
import { CurvePlot } from '../../controls/curve-plot/curve-plot.js';
import { Prediction } from '../../controls/prediction/prediction.js';
import { StepGoal } from '../../controls/step-goal/step-goal.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { degToRad, radToDeg } from '../../controls/format/units.js';
import { formatError, formatNumber } from '../../controls/format/format.js';
import { t } from '../../i18n/i18n.js';
import { COMPARED, FRAME_RATES, coreTurn, framesIn, threeTurn } from './turn-loop.js';
import './turn-towards.css';

/** the heads' places in the scene: naive on the left, damped on the right */
const LEFT = [-0.95, 0, 0];
const RIGHT = [0.95, 0, 0];
/** the plot's time span and the longest the time slider goes, seconds */
const SPAN = 2;
/** two angles closer than this (radians) are "the same place" */
const SAME = 1e-9;
const SEQUENCE = 'ZYX';
/** three.js's Quaternion.slerp turns into NLERP when the dot product reaches 0.9995: within this angle (radians) */
const THREE_NLERP_ANGLE = 2 * Math.acos(0.9995);

const reducedMotion = () => window.matchMedia?.('(prefers-reduced-motion: reduce)').matches ?? false;
const degrees = (radians, lang, digits = 1) => `${formatNumber(radToDeg(radians), lang, digits)}°`;

/**
 * "Turn towards a target" as a game loop does it: each frame, q ← slerp(q, target, f). With the naive factor
 * f = k·dt the turn after a time t is (1 − k·dt)^(t/dt) of the start angle, which depends on the frame rate; with
 * f = 1 − e^(−k·dt) (`core.dampedSlerpFactor`) it is e^(−kt) whatever dt is, since (e^(−k·dt))^(t/dt) = e^(−kt).
 * The two heads of the scene are driven by three.js's own `Quaternion.slerp` (what an engine built on three.js
 * calls); the table, the plot and every readout come from the core (`core.turnTowards` frame by frame in both
 * modes, `core.geodesicAngle`), and the gap between the two is shown. The student picks 30, 60 or
 * 144 fps; the table and the plot compare 30 and 144. The student first says whether the naive turn depends on
 * the frame rate; the results stay hidden until then.
 * Props and their defaults: props.js. Saved: { rate, fps, time, done }.
 */
export function mount(host, { core, props, lang, saved, save }) {
  let done = saved?.done === true;
  let rate = props.rate;
  let fps = props.fps;
  let time = props.time;
  let language = lang;
  let frame = 0;
  const q0 = core.quatFromEuler(SEQUENCE, 'intrinsic', props.start.map(degToRad));
  const target = core.quatFromEuler(SEQUENCE, 'intrinsic', props.target.map(degToRad));

  const shell = widgetShell(host, {
    name: 'turn-towards',
    title: 'turnTowards.title',
    hint: 'turnTowards.hint',
    sceneLabel: 'turnTowards.scene',
    camera: [0, -3.1, 1.3],
    layout: `
    <div class="goal-box"></div>
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <div class="turn-controls">
      <fieldset class="turn-fps"><legend data-label="fps"></legend>
        ${FRAME_RATES.map(
          (f) => `<label><input type="radio" name="fps" value="${f}"> <span data-fps="${f}"></span></label>`,
        ).join('')}
      </fieldset>
      <label class="turn-slider"><span data-label="rate"></span>
        <input type="range" data-input="rate" min="0.5" max="10" step="0.5">
        <output data-readout="rate"></output></label>
    </div>
    <p class="readout-line" data-readout="factors"></p>
    <p class="readout-line" data-readout="start"></p>
    <div class="prediction-box"></div>
    <div class="turn-result" data-reveal="hidden">
      <div class="turn-time">
        <label class="turn-slider"><span data-label="time"></span>
          <input type="range" data-input="time" min="0" max="${SPAN}" step="0.01">
          <output data-readout="time"></output></label>
        <button type="button" data-action="play" aria-pressed="false"></button>
      </div>
      <div class="turn-figures">
        <div class="turn-table-box">
          <table class="turn-table">
            <caption data-readout="caption"></caption>
            <thead><tr><th scope="col" data-label="rateHead"></th><th scope="col" data-label="naive"></th>
              <th scope="col" data-label="damped"></th></tr></thead>
            <tbody>${COMPARED.map(
              (f) => `<tr data-row="${f}"><th scope="row" data-fps="${f}"></th><td data-cell="naive"></td>
                <td data-cell="damped"></td></tr>`,
            ).join('')}</tbody>
          </table>
          <p class="readout-line" data-readout="gap"></p>
          <p class="readout-line" data-readout="limit"></p>
          <p class="readout-line" data-readout="three"></p>
          <p class="readout-line" data-readout="nlerp"></p>
        </div>
        <figure class="turn-plot"><div class="plot-slot"></div>
          <ul class="curve-legend">${COMPARED.map(
            (f, i) => `<li class="series-${'ac'[i]}" data-legend="naive-${f}"></li>`,
          ).join('')}${COMPARED.map(
            (f, i) => `<li class="series-${'bd'[i]}${i ? ' dashed' : ''}" data-legend="damped-${f}"></li>`,
          ).join('')}</ul>
          <figcaption data-label="plotCaption"></figcaption>
          <div class="gap-slot"></div><figcaption data-label="gapCaption"></figcaption></figure>
      </div>
    </div>`,
  });
  const readout = (name) => shell.$(`[data-readout="${name}"]`);
  const result = shell.$('.turn-result');
  const rateInput = shell.$('[data-input="rate"]');
  const timeInput = shell.$('[data-input="time"]');
  const playButton = shell.$('[data-action="play"]');
  const radios = shell.$$('input[name="fps"]');

  const { view } = shell;
  const heads = [makeAsymmetricBody(), makeAsymmetricBody()];
  const targets = [LEFT, RIGHT].map((at) => {
    const ghost = makeGhostBody({ color: 0x55575f, opacity: 0.5, wireframe: true });
    setObjectRotation(ghost, core.matrixFromQuat(target), at);
    return ghost;
  });
  const frames = [LEFT, RIGHT].map((at) => {
    const axes = makeFrameAxes({ labelHeight: 0.18, opacity: 0.45 });
    axes.position.set(...at);
    return axes;
  });
  heads[0].position.set(...LEFT);
  heads[1].position.set(...RIGHT);
  view.scene.add(...frames, ...targets, ...heads);

  const plot = new CurvePlot({ name: 'angle-left' });
  const gapPlot = new CurvePlot({ name: 'gap' });
  shell.$('.plot-slot').append(plot.element);
  shell.$('.gap-slot').append(gapPlot.element);

  const prediction = new Prediction({
    lang,
    name: 'frame-rate',
    question: (l) => t('turnTowards.question', l, { time: formatNumber(time, l, 2) }),
    choices: [
      { value: 'same', label: 'turnTowards.same' },
      { value: 'ahead30', label: 'turnTowards.ahead30' },
      { value: 'ahead144', label: 'turnTowards.ahead144' },
    ],
    onCommit: () => update(),
    onReset: () => update(),
  });
  shell.$('.prediction-box').append(prediction.element);
  const stepGoal = props.goal ? new StepGoal({ lang, text: props.goal }) : null;
  if (stepGoal) shell.$('.goal-box').append(stepGoal.element);

  for (const radio of radios) {
    radio.checked = Number(radio.value) === fps;
    radio.addEventListener('change', () => {
      if (!radio.checked) return;
      fps = Number(radio.value);
      update();
    });
  }
  rateInput.value = String(rate);
  rateInput.addEventListener('input', () => {
    rate = Number(rateInput.value);
    update();
  });
  timeInput.addEventListener('input', () => {
    stop();
    time = Number(timeInput.value);
    update();
  });
  playButton.addEventListener('click', () => (frame ? stop() : play()));

  /** Runs the clock from 0 (or where it is) to 2 s in real time; the heads move only when a frame of `fps` ends. */
  function play() {
    const from = time >= SPAN ? 0 : time;
    const start = performance.now();
    const tick = (now) => {
      let elapsed = Math.min(SPAN, from + (now - start) / 1000);
      if (reducedMotion()) elapsed = Math.min(SPAN, Math.ceil(elapsed * 4) / 4);
      time = Math.round(elapsed * 100) / 100;
      update();
      frame = time < SPAN ? requestAnimationFrame(tick) : (stop(), 0);
    };
    frame = requestAnimationFrame(tick);
    playButton.setAttribute('aria-pressed', 'true');
    playButton.textContent = t('turnTowards.pause', language);
  }

  function stop() {
    if (frame) cancelAnimationFrame(frame);
    frame = 0;
    playButton.setAttribute('aria-pressed', 'false');
    playButton.textContent = t('turnTowards.play', language);
  }
  shell.onDestroy(stop);

  /** the two factors at a frame rate: naive k·dt, damped 1 − e^(−k·dt) from the core */
  const factors = (f) => ({ naive: rate / f, damped: core.dampedSlerpFactor(rate, 1 / f) });

  function update() {
    const theta0 = core.geodesicAngle(q0, target);
    const shown = prediction.revealed ? time : 0;
    const now = factors(fps);
    const n = framesIn(shown, fps);

    // the heads, as three.js turns them
    const threeNaive = threeTurn(q0, target, now.naive, n);
    const threeDamped = threeTurn(q0, target, now.damped, n);
    setObjectRotation(heads[0], core.matrixFromQuat(core.quatNormalize(threeNaive)), LEFT);
    setObjectRotation(heads[1], core.matrixFromQuat(core.quatNormalize(threeDamped)), RIGHT);

    // the same turns by the core
    const naiveRun = coreTurn(core, q0, target, { rate, fps, frames: n, naive: true });
    const dampedRun = coreTurn(core, q0, target, { rate, fps, frames: n, naive: false });
    const coreNaive = naiveRun.q;
    const coreDamped = dampedRun.q;
    // three.js r187's Quaternion.slerp lerps and normalizes once q·target ≥ 0.9995: did a head step from there?
    const threeLerped = n > 0 && Math.min(naiveRun.left[n - 1], dampedRun.left[n - 1]) < THREE_NLERP_ANGLE;
    const threeVsCore = Math.max(
      ...threeNaive.map((c, i) => Math.abs(c - coreNaive[i])),
      ...threeDamped.map((c, i) => Math.abs(c - coreDamped[i])),
    );

    // the table and the plot: 30 and 144 fps over the whole span, angles left from the core
    const curves = Object.fromEntries(
      COMPARED.map((f) => {
        const run = (naive) =>
          coreTurn(core, q0, target, { rate, fps: f, frames: framesIn(SPAN, f), naive }).left;
        return [f, { naive: run(true), damped: run(false) }];
      }),
    );
    const at = (f, kind) => curves[f][kind][framesIn(time, f)];
    const left = Object.fromEntries(
      COMPARED.map((f) => [f, { naive: at(f, 'naive'), damped: at(f, 'damped') }]),
    );
    const [slow, fast] = COMPARED;
    const naiveGap = Math.abs(left[slow].naive - left[fast].naive);
    const dampedGap = Math.abs(left[slow].damped - left[fast].damped);
    const continuous = theta0 * (1 - core.dampedSlerpFactor(rate, time));
    const answer = naiveGap < SAME ? 'same' : left[slow].naive < left[fast].naive ? 'ahead30' : 'ahead144';

    readout('rate').textContent = t('turnTowards.rateValue', language, {
      k: formatNumber(rate, language, 1),
    });
    rateInput.setAttribute('aria-valuetext', formatNumber(rate, language, 1));
    readout('factors').textContent = t('turnTowards.factors', language, {
      fps,
      naive: formatNumber(now.naive, language, 4),
      damped: formatNumber(now.damped, language, 4),
    });
    readout('start').textContent = t('turnTowards.start', language, { angle: degrees(theta0, language) });
    timeInput.value = String(time);
    timeInput.setAttribute('aria-valuetext', formatNumber(time, language, 2));
    readout('time').textContent = t('turnTowards.timeValue', language, {
      time: formatNumber(time, language, 2),
      frames: framesIn(time, fps),
    });
    readout('caption').textContent = t('turnTowards.tableCaption', language, {
      time: formatNumber(time, language, 2),
    });
    for (const f of COMPARED) {
      const row = shell.$(`[data-row="${f}"]`);
      row.querySelector('[data-cell="naive"]').textContent = degrees(left[f].naive, language, 2);
      row.querySelector('[data-cell="damped"]').textContent = degrees(left[f].damped, language, 2);
    }
    readout('gap').textContent = t('turnTowards.gap', language, {
      gap: degrees(naiveGap, language, 2),
      dampedGap: dampedGap < SAME ? formatError(dampedGap, language) : degrees(dampedGap, language, 2),
    });
    readout('limit').textContent = t('turnTowards.limit', language, {
      angle: degrees(continuous, language, 2),
    });
    readout('three').textContent = t('turnTowards.three', language, {
      error: formatError(threeVsCore, language),
    });
    readout('nlerp').textContent = threeLerped ? t('turnTowards.threeNlerp', language) : '';

    const top = Math.max(10, Math.ceil(radToDeg(theta0) / 30) * 30);
    const timeAxis = {
      min: 0,
      max: SPAN,
      name: t('turnTowards.axisTime', language),
      ticks: [0, 0.5, 1, 1.5, 2].map((s) => ({ at: s, text: formatNumber(s, language, 1) })),
    };
    const kinds = [
      [slow, 'naive', 'a', false],
      [fast, 'naive', 'c', false],
      [slow, 'damped', 'b', false],
      [fast, 'damped', 'd', true],
    ];
    plot.draw({
      x: timeAxis,
      y: {
        min: 0,
        max: top,
        name: t('turnTowards.axisAngle', language),
        ticks: [0, top / 2, top].map((a) => ({ at: a, text: formatNumber(a, language, 0) })),
      },
      cursor: time,
      series: kinds.map(([f, mode, kind, dashed]) => ({
        name: `${mode}-${f}`,
        kind,
        dashed,
        points: curves[f][mode].map((angle, k) => [k / f, radToDeg(angle)]),
      })),
    });
    // the same curves less what damping leaves at that time, θ₀ e^(−kt) = θ₀ (1 − dampedSlerpFactor(k, t)): the
    // damped ones lie on 0 at every frame rate, the naive ones below it, each by its own amount
    const deviations = kinds.map(([f, mode]) =>
      curves[f][mode].map((angle, k) => [
        k / f,
        radToDeg(angle - theta0 * (1 - core.dampedSlerpFactor(rate, k / f))),
      ]),
    );
    const deepest = Math.max(0.1, ...deviations.flat().map(([, d]) => -d));
    const bottom = -Math.ceil(deepest * 10) / 10;
    gapPlot.draw({
      x: timeAxis,
      y: {
        min: bottom,
        max: -bottom / 4,
        name: t('turnTowards.axisGap', language),
        ticks: [bottom, bottom / 2, 0].map((a) => ({ at: a, text: formatNumber(a, language, 1) })),
      },
      cursor: time,
      series: kinds.map(([f, mode, kind, dashed], i) => ({
        name: `${mode}-${f}`,
        kind,
        dashed,
        points: deviations[i],
      })),
    });

    if (prediction.revealed) prediction.judge(prediction.committed === answer);
    result.dataset.reveal = prediction.revealed ? 'shown' : 'hidden';
    result.dataset.values = JSON.stringify({
      rate,
      fps,
      time,
      frames: n,
      theta0,
      factors: now,
      threeNaive,
      threeDamped,
      coreNaive,
      coreDamped,
      threeVsCore,
      threeLerped,
      left,
      naiveGap,
      dampedGap,
      continuous,
      answer,
    });
    view.requestRender();
    if (prediction.revealed) done = true;
    stepGoal?.setDone(done);
    save({ rate, fps, time, done });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    prediction.setLanguage(next);
    stepGoal?.setLanguage(next);
    const labels = {
      fps: 'turnTowards.fps',
      rate: 'turnTowards.rateLabel',
      time: 'turnTowards.timeLabel',
      rateHead: 'turnTowards.rate',
      naive: 'turnTowards.naive',
      damped: 'turnTowards.damped',
      plotCaption: 'turnTowards.plotCaption',
      gapCaption: 'turnTowards.gapCaption',
    };
    for (const [name, key] of Object.entries(labels))
      shell.$(`[data-label="${name}"]`).textContent = t(key, next);
    for (const span of shell.$$('[data-fps]'))
      span.textContent = t('turnTowards.fpsValue', next, { fps: span.dataset.fps });
    for (const f of COMPARED) {
      shell.$(`[data-legend="naive-${f}"]`).textContent = t('turnTowards.legendNaive', next, { fps: f });
      shell.$(`[data-legend="damped-${f}"]`).textContent = t('turnTowards.legendDamped', next, { fps: f });
    }
    rateInput.setAttribute('aria-label', t('turnTowards.rateSpoken', next));
    timeInput.setAttribute('aria-label', t('turnTowards.timeSpoken', next));
    playButton.textContent = t(frame ? 'turnTowards.pause' : 'turnTowards.play', next);
    plot.setLabel(t('turnTowards.plot', next));
    gapPlot.setLabel(t('turnTowards.gapPlot', next));
    update();
  }

  setLanguage(lang);
  if (!props.predict) {
    prediction.element.hidden = true;
    prediction.commit(JSON.parse(result.dataset.values).answer);
  }
  return { setLanguage, destroy: shell.destroy };
}
