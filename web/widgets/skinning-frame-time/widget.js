import { Group } from 'three';
import { Prediction } from '../../controls/prediction/prediction.js';
import { StepGoal } from '../../controls/step-goal/step-goal.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { formatNumber } from '../../controls/format/format.js';
import { t } from '../../i18n/i18n.js';
import { ARM, armMesh, drawnArm, fillWorkspace, poseArm } from '../../scene/skinned-mesh.js';
import { SIZES } from './props.js';
import { FRAME_MS, fitBracket, frameTimes } from './frame-timer.js';
import './skinning-frame-time.css';

const SEGMENTS = 48;
const WINDOW = 60;
/** the prediction is judged once this many frames are measured */
const JUDGE_AFTER = 20;
const X = [1, 0, 0];
const Z = [0, 0, 1];
const LBS_COLOR = 0xe08a00;
const DLB_COLOR = 0x1f5fd6;
/**
 * A browser's clock ticks in steps of about 0.1 ms (performance.now is coarsened), longer than one DLB of a small
 * mesh: a small mesh is deformed several times a frame and the mean taken, so each timing spans 20,000 vertices.
 */
const VERTICES_TIMED = 20000;

/**
 * Lesson 7's skinning on the core, timed: the arm of web/scene/skinned-mesh.js with as many vertices as the student
 * picks, twisting and bending on its own, deformed every animation frame by core.skinning (LBS, then DLB, each timed
 * alone with performance.now), drawn from the core's output. One deformation a frame is the slice: the page never
 * waits on more than one frame's work, and the loop runs only while the scene is on screen and the animation on.
 * The medians of the last 60 frames, their share of 16.7 ms, and how many vertices a frame would hold at that rate
 * stay hidden until the student guesses that number.
 * Props and their defaults: props.js. Saved: { vertices, done }.
 */
export function mount(host, { core, props, lang, saved, save }) {
  let done = saved?.done === true;
  let language = lang;
  // a reader who asks for less motion starts paused: the arm moves (and is timed) once they press Animate
  let playing = !(window.matchMedia?.('(prefers-reduced-motion: reduce)').matches ?? false);
  let onScreen = false;
  let frame = 0;
  let judged = null;
  const lbsTimes = frameTimes(WINDOW);
  const dlbTimes = frameTimes(WINDOW);
  let measured = 0;

  const shell = widgetShell(host, {
    name: 'skinning-frame-time',
    title: 'skinningFrameTime.title',
    hint: 'skinningFrameTime.hint',
    sceneLabel: 'skinningFrameTime.scene',
    camera: [0, -4.4, 0.5],
    layout: `
    <div class="goal-box"></div>
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <div class="frame-controls">
      <label class="frame-size"><span data-label="size"></span>
        <select data-input="vertices">${SIZES.map((n) => `<option value="${n}"></option>`).join('')}</select></label>
      <button type="button" data-action="play"></button>
    </div>
    <div class="prediction-box"></div>
    <div class="frame-times" data-reveal="hidden" aria-live="off">
      <p class="readout-line" data-readout="frames"></p>
      <p class="readout-line" data-readout="lbs"></p>
      <p class="readout-line" data-readout="dlb"></p>
      <p class="readout-line" data-readout="fit"></p>
    </div>`,
  });
  const readout = (name) => shell.$(`[data-readout="${name}"]`);
  const results = shell.$('.frame-times');
  const select = shell.$('[data-input="vertices"]');
  const playButton = shell.$('[data-action="play"]');
  const { view } = shell;

  /** @type {{ mesh: any, ws: any, arms: any[], groups: Group[] } | null} */
  let current = null;
  let vertices = props.vertices;

  function build(size) {
    if (current) {
      current.groups.forEach((g) => view.scene.remove(g));
      current.arms.forEach((a) => a.dispose());
      current.ws.free();
    }
    const mesh = armMesh({ rings: Math.max(2, Math.round(size / SEGMENTS)), segments: SEGMENTS });
    const ws = core.skinning.workspace({ vertices: mesh.vertices, bonesPerVertex: 2, bones: 2 });
    fillWorkspace(ws, mesh);
    const arms = [drawnArm(mesh, LBS_COLOR), drawnArm(mesh, DLB_COLOR)];
    // the arm stands: mesh x → world z, y → x, z → y (as in skinned-arm)
    const groups = arms.map((arm, k) => {
      const g = new Group();
      g.add(arm.object);
      g.matrixAutoUpdate = false;
      g.matrix.set(0, 1, 0, k === 0 ? -0.95 : 0.95, 0, 0, 1, 0, 1, 0, 0, -ARM.length / 2, 0, 0, 0, 1);
      return g;
    });
    view.scene.add(...groups);
    current = { mesh, ws, arms, groups };
    lbsTimes.clear();
    dlbTimes.clear();
    measured = 0;
    judged = null;
  }

  const repetitions = (n) => Math.max(1, Math.ceil(VERTICES_TIMED / n));

  /** One frame's work: the pose at time `now`, LBS and DLB each timed, both arms drawn. */
  function deform(now) {
    const { mesh, ws, arms } = current;
    const s = now / 1000;
    const twist = Math.PI * Math.sin(0.9 * s);
    const bend = 0.8 * Math.sin(0.5 * s);
    poseArm(
      core,
      ws,
      mesh,
      core.quatMultiply(core.quatFromAxisAngle(Z, bend), core.quatFromAxisAngle(X, twist)),
    );
    const reps = repetitions(mesh.vertices);
    const t0 = performance.now();
    for (let r = 0; r < reps; r++) ws.runUnchecked('lbs');
    const t1 = performance.now();
    for (let r = 0; r < reps; r++) ws.runUnchecked('dlb');
    const t2 = performance.now();
    lbsTimes.add((t1 - t0) / reps);
    dlbTimes.add((t2 - t1) / reps);
    measured++;
    arms[0].draw(ws.out('lbs'));
    arms[1].draw(ws.out('dlb'));
    view.requestRender();
  }

  function tick(now) {
    frame = 0;
    if (!playing || !onScreen) return;
    deform(now);
    show();
    frame = requestAnimationFrame(tick);
  }
  function run() {
    host.dataset.running = String(playing && onScreen);
    if (playing && onScreen && !frame) frame = requestAnimationFrame(tick);
    if (!(playing && onScreen) && frame) {
      cancelAnimationFrame(frame);
      frame = 0;
    }
  }
  const observer = new IntersectionObserver((entries) => {
    onScreen = entries.some((e) => e.isIntersecting);
    run();
  });
  observer.observe(shell.$('.scene-box'));
  shell.onDestroy(() => {
    observer.disconnect();
    if (frame) cancelAnimationFrame(frame);
    frame = 0;
    current?.arms.forEach((a) => a.dispose());
    current?.ws.free();
  });

  const prediction = new Prediction({
    lang,
    name: 'vertices-per-frame',
    question: 'skinningFrameTime.question',
    choices: [
      { value: 'below10k', label: 'skinningFrameTime.below10k' },
      { value: 'below100k', label: 'skinningFrameTime.below100k' },
      { value: 'below1m', label: 'skinningFrameTime.below1m' },
      { value: 'over1m', label: 'skinningFrameTime.over1m' },
    ],
    onCommit: () => show(),
    onReset: () => show(),
  });
  shell.$('.prediction-box').append(prediction.element);
  const stepGoal = props.goal ? new StepGoal({ lang, text: props.goal }) : null;
  if (stepGoal) shell.$('.goal-box').append(stepGoal.element);

  select.addEventListener('change', () => {
    vertices = Number(select.value);
    build(vertices);
    deform(performance.now());
    show();
    save({ vertices, done });
  });
  playButton.addEventListener('click', () => {
    playing = !playing;
    playButton.setAttribute('aria-pressed', String(playing));
    playButton.textContent = t(playing ? 'skinningFrameTime.pause' : 'skinningFrameTime.play', language);
    run();
  });

  function show() {
    const lbsMs = lbsTimes.median();
    const dlbMs = dlbTimes.median();
    const n = current.mesh.vertices;
    const ready = dlbTimes.count > 0;
    // vertices one frame would hold with DLB at the measured rate (0 when a run was too fast for the clock)
    const fit = ready && dlbMs > 0 ? Math.round((FRAME_MS / dlbMs) * n) : Infinity;
    readout('frames').textContent = ready
      ? t('skinningFrameTime.frames', language, {
          frames: String(measured),
          window: String(WINDOW),
          reps: String(repetitions(n)),
        })
      : t('skinningFrameTime.waiting', language);
    const line = (key, ms) =>
      t(key, language, {
        ms: formatNumber(ms, language, 2),
        share: formatNumber((100 * ms) / FRAME_MS, language, 1),
      });
    readout('lbs').textContent = ready ? line('skinningFrameTime.lbs', lbsMs) : '';
    readout('dlb').textContent = ready ? line('skinningFrameTime.dlb', dlbMs) : '';
    readout('fit').textContent = ready
      ? t('skinningFrameTime.fit', language, {
          n: Number.isFinite(fit) ? fit.toLocaleString(language === 'fr' ? 'fr-FR' : 'en-GB') : '∞',
        })
      : '';
    if (prediction.revealed && judged === null && measured >= JUDGE_AFTER) {
      judged = prediction.committed === fitBracket(fit);
      prediction.judge(judged);
    }
    const shown = !props.predict || prediction.revealed;
    results.dataset.reveal = shown ? 'shown' : 'hidden';
    results.dataset.values = JSON.stringify({
      vertices: n,
      repetitions: repetitions(n),
      measured,
      window: Math.min(WINDOW, measured),
      lbsMs: ready ? lbsMs : null,
      dlbMs: ready ? dlbMs : null,
      fit: Number.isFinite(fit) ? fit : null,
      bracket: ready ? fitBracket(fit) : null,
      judged,
    });
    if (!done && ((prediction.revealed && judged !== null) || (!props.predict && measured >= JUDGE_AFTER))) {
      done = true;
      save({ vertices, done });
    }
    stepGoal?.setDone(done);
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    prediction.setLanguage(next);
    stepGoal?.setLanguage(next);
    shell.$('[data-label="size"]').textContent = t('skinningFrameTime.size', next);
    select.querySelectorAll('option').forEach((option) => {
      option.textContent = t('skinningFrameTime.vertices', next, {
        n: Number(option.value).toLocaleString(next === 'fr' ? 'fr-FR' : 'en-GB'),
      });
    });
    playButton.textContent = t(playing ? 'skinningFrameTime.pause' : 'skinningFrameTime.play', next);
    show();
  }

  select.value = String(vertices);
  playButton.setAttribute('aria-pressed', String(playing));
  build(vertices);
  deform(0);
  setLanguage(lang);
  if (!props.predict) prediction.element.hidden = true;
  run();
  return {
    setLanguage,
    destroy: shell.destroy,
  };
}
