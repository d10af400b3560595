import { makeFrameAxes } from '../../scene/frame-axes.js';
import { makeGhostBody } from '../../scene/ghost.js';
import { makePolyline } from '../../scene/polyline.js';
import { makePoint } from '../../scene/point-marker.js';
import { setObjectRotation } from '../../scene/adapter.js';
import { AngleInput } from '../../controls/angle-input/angle-input.js';
import { Prediction } from '../../controls/prediction/prediction.js';
import { StepGoal } from '../../controls/step-goal/step-goal.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { degToRad, radToDeg } from '../../controls/format/units.js';
import { formatNumber } from '../../controls/format/format.js';
import { formatVector } from '../../controls/format/format-vector.js';
import { renderTex } from '../../content/tex.js';
import { t } from '../../i18n/i18n.js';
import './sclerp-paths.css';

/** poses along each path: t = k/100, so that the slider's every t is one of them */
const SAMPLES = 101;
/** the ghosts, at these samples (t = ¼, ½, ¾) */
const GHOSTS = [25, 50, 75];
const COLORS = { sclerp: 0x1f6fd1, separate: 0xd9480f, axis: 0x6b6d75 };
/** two points closer than this are one */
const MEET = 1e-9;
/** how far the screw axis is drawn on each side of its point */
const AXIS_REACH = 3;
/** how far the second pose of the "slid along the axis" preset moves along it */
const SLIDE = 1.2;

const METHODS = ['sclerp', 'separate'];
const PRESET_WORDS = { screw: 'sclerpPaths.screw', slide: 'sclerpPaths.slide' };
/** the prediction's answers and their words */
const ANSWER_WORDS = {
  never: 'sclerpPaths.never',
  middle: 'sclerpPaths.middle',
  always: 'sclerpPaths.always',
};
/** the bodies are drawn at this scale, so that their paths stand out (props.point is in the scaled body) */
const BODY_SCALE = 0.6;

/**
 * Interpolating rigid motions: two poses of a body (a rotation and a translation each, dual quaternions by
 * `core.dualQuatFromRotationTranslation`), joined by ScLERP and by SLERP of the rotations with LERP of the translations,
 * both sampled by `core.rigidInterpolationPath`. The trajectory of a point of the body (`core.quatRotate` of its
 * sampled rotations, plus the sampled translations) and of the body's origin are drawn for each, with ghosts at equal
 * t; ScLERP's is a helix about the screw axis of the motion from one pose to the other (`core.dualQuatScrew`), drawn
 * as a line. Both paths have the same rotation at each t, so their gap is a translation, the same for every point of
 * the body. The student first says whether the two trajectories meet between the ends (the core's samples say; the
 * second preset, a slide along the screw axis through the body's origin, makes them one curve).
 * Props and their defaults: props.js. Saved: { angle1, translation1, t, done }.
 */
export function mount(host, { core, props, lang, saved, save }) {
  let done = saved?.done === true;
  let angle1 = props.angle1;
  let translation1 = [...props.translation1];
  let progress = props.t;
  let language = lang;
  const { point } = props;

  const shell = widgetShell(host, {
    name: 'sclerp-paths',
    title: 'sclerpPaths.title',
    hint: 'sclerpPaths.hint',
    sceneLabel: 'sclerpPaths.scene',
    camera: [0.6, -3.9, 2.5],
    layout: `
    <div class="goal-box"></div>
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <div class="paths-controls">
      <label class="paths-t"><span data-label="t"></span>
        <input type="range" data-input="t" min="0" max="100" step="1" value="50"></label>
      <div class="angle-slot"></div>
    </div>
    <div class="paths-presets"><span data-label="presets"></span>
      <button type="button" data-preset="screw"></button><button type="button" data-preset="slide"></button></div>
    <p class="readout-line" data-readout="axis"></p>
    <div class="prediction-box"></div>
    <div class="paths-numbers" data-reveal="hidden">
      <p class="readout-line" data-readout="now"></p>
      <p class="readout-line" data-readout="same"></p>
      <p class="readout-line" data-readout="widest"></p>
    </div>`,
  });
  const readout = (name) => shell.$(`[data-readout="${name}"]`);
  const numbers = shell.$('.paths-numbers');
  const tInput = shell.$('[data-input="t"]');

  const { view } = shell;
  const ends = [0, 1].map(() => makeGhostBody({ color: COLORS.axis, opacity: 0.3 }));
  const ghosts = Object.fromEntries(
    METHODS.map((method) => [
      method,
      GHOSTS.map(() => makeGhostBody({ color: COLORS[method], opacity: 0.22 })),
    ]),
  );
  // the two bodies at t, in their method's colour (the ghosts' colour, less faint)
  const bodies = Object.fromEntries(
    METHODS.map((method) => [method, makeGhostBody({ color: COLORS[method], opacity: 0.75 })]),
  );
  view.scene.add(
    makeFrameAxes({ labelHeight: 0.16, opacity: 0.3, length: 0.6 }),
    ...ends,
    ...Object.values(bodies),
  );
  view.scene.add(...METHODS.flatMap((method) => ghosts[method]));
  // the point of the body, where each body is at t
  const markers = Object.fromEntries(
    METHODS.map((method) => [method, makePoint({ radius: 0.045, color: COLORS[method] })]),
  );
  view.scene.add(...Object.values(markers));
  /** the lines drawn from the core's points, made again at each update */
  let lines = [];
  shell.onDestroy(() => dropLines());

  const angleInput = new AngleInput({
    labelHtml: renderTex('\\theta_1'),
    labelText: 'θ₁',
    spoken: (l) => t('sclerpPaths.angleSpoken', l),
    lang,
    value: angle1,
    min: -180,
    max: 180,
    name: 'angle-1',
    onChange: (value) => {
      angle1 = value;
      update();
    },
  });
  shell.$('.angle-slot').append(angleInput.element);
  tInput.addEventListener('input', () => {
    progress = Number(tInput.value) / 100;
    update();
  });
  for (const button of shell.$$('[data-preset]'))
    button.addEventListener('click', () => {
      translation1 =
        button.dataset.preset === 'screw' ? [...props.translation1] : slidAlongAxis(props.translation0);
      update();
    });

  const prediction = new Prediction({
    lang,
    name: 'paths-meet',
    question: 'sclerpPaths.question',
    choices: Object.entries(ANSWER_WORDS).map(([value, label]) => ({ value, label })),
    onCommit: () => update(),
    onReset: () => update(),
  });
  shell.$('.prediction-box').append(prediction.element);
  const stepGoal = props.goal ? new StepGoal({ lang, text: props.goal }) : null;
  if (stepGoal) shell.$('.goal-box').append(stepGoal.element);

  const rotation = (angleDeg, axis) => core.quatFromAxisAngle(axis, degToRad(angleDeg));
  const poses = () => [
    core.dualQuatFromRotationTranslation(rotation(props.angle0, props.axis0), props.translation0),
    core.dualQuatFromRotationTranslation(rotation(angle1, props.axis1), translation1),
  ];
  /** the motion taking the first pose to the second, in the scene's frame: dq₁ dq₀⁻¹ */
  const relative = ([dq0, dq1]) => core.dualQuatMultiply(dq1, core.dualQuatConjugate(dq0));

  /** the second pose's translation moved so that the screw axis goes through the body's origin at the first pose */
  function slidAlongAxis(start) {
    const screw = core.dualQuatScrew(relative(poses()));
    const direction = screw.pureTranslation ? [0, 0, 1] : screw.direction;
    return start.map((c, i) => c + SLIDE * direction[i]);
  }

  function dropLines() {
    for (const line of lines) {
      view.scene.remove(line);
      line.geometry.dispose();
      line.material.dispose();
    }
    lines = [];
  }
  function drawLine(points, color, opacity = 1) {
    const line = makePolyline(points, { color, opacity });
    view.scene.add(line);
    lines.push(line);
  }

  /** a path's poses: rotations, translations, and where the point and the body's origin are at each */
  function sample(method, [dq0, dq1]) {
    const path = core.rigidInterpolationPath(method, dq0, dq1, SAMPLES);
    const quats = Array.from({ length: SAMPLES }, (_, k) => Array.from(path.quats.slice(4 * k, 4 * k + 4)));
    const origins = Array.from({ length: SAMPLES }, (_, k) =>
      Array.from(path.translations.slice(3 * k, 3 * k + 3)),
    );
    const points = quats.map((q, k) => core.quatRotate(q, point).map((c, i) => c + origins[k][i]));
    return { quats, origins, points };
  }

  const distance = (a, b) => Math.hypot(...a.map((c, i) => c - b[i]));
  const pose = (object, q, at) =>
    setObjectRotation(
      object,
      core.matrixFromQuat(q).map((c) => c * BODY_SCALE),
      at,
    );

  function update() {
    const l = language;
    const dqs = poses();
    const paths = { sclerp: sample('sclerp', dqs), separate: sample('separate', dqs) };
    const screw = core.dualQuatScrew(relative(dqs));
    const k = Math.round(progress * (SAMPLES - 1));

    pose(ends[0], paths.sclerp.quats[0], paths.sclerp.origins[0]);
    pose(ends[1], paths.sclerp.quats[SAMPLES - 1], paths.sclerp.origins[SAMPLES - 1]);
    for (const method of METHODS) {
      const path = paths[method];
      GHOSTS.forEach((g, i) => pose(ghosts[method][i], path.quats[g], path.origins[g]));
      pose(bodies[method], path.quats[k], path.origins[k]);
      markers[method].position.set(...path.points[k]);
    }
    dropLines();
    for (const method of METHODS) {
      drawLine(paths[method].points, COLORS[method]);
      drawLine(paths[method].origins, COLORS[method], 0.45);
    }
    const turns = !screw.pureTranslation;
    if (turns)
      drawLine(
        [-AXIS_REACH, AXIS_REACH].map((s) => screw.point.map((c, i) => c + s * screw.direction[i])),
        COLORS.axis,
      );

    const gaps = paths.sclerp.points.map((p, j) => distance(p, paths.separate.points[j]));
    const originGaps = paths.sclerp.origins.map((p, j) => distance(p, paths.separate.origins[j]));
    const interior = gaps.slice(1, -1);
    const widest = gaps.indexOf(Math.max(...gaps));
    const least = Math.min(...interior);
    // where the two trajectories meet between the ends, at equal t. Their gap is that of the body origin's helix to
    // its chord: zero inside (0, 1) only when the turn is nil or the screw axis goes through the body's origin, and
    // then zero everywhere, so 'middle' and 'elsewhere' (no choice) do not happen; the core's numbers decide anyway
    const meets = interior.map((gap) => gap < MEET);
    const verdict = meets.every(Boolean)
      ? 'always'
      : meets[49] && meets.filter(Boolean).length === 1
        ? 'middle'
        : meets.some(Boolean)
          ? 'elsewhere'
          : 'never';

    readout('axis').textContent = turns
      ? t('sclerpPaths.axis', l, {
          angle: `${formatNumber(radToDeg(screw.angle), l, 1)}°`,
          direction: formatVector(screw.direction, l, 3),
          point: formatVector(screw.point, l, 3),
          slide: formatNumber(screw.slide, l, 3),
        })
      : t('sclerpPaths.noAxis', l);
    const tText = formatNumber(progress, l, 2);
    readout('now').textContent = t('sclerpPaths.now', l, {
      t: tText,
      sclerp: formatVector(paths.sclerp.points[k], l, 3),
      separate: formatVector(paths.separate.points[k], l, 3),
      gap: formatNumber(gaps[k], l, 3),
    });
    readout('same').textContent = t('sclerpPaths.same', l, { gap: formatNumber(originGaps[k], l, 3) });
    readout('widest').textContent = t('sclerpPaths.widest', l, {
      gap: formatNumber(gaps[widest], l, 3),
      t: formatNumber(widest / (SAMPLES - 1), l, 2),
      least: formatNumber(least, l, 3),
    });

    tInput.value = String(k);
    tInput.setAttribute('aria-valuetext', String(k));
    if (prediction.revealed) prediction.judge(prediction.committed === verdict);
    numbers.dataset.reveal = prediction.revealed ? 'shown' : 'hidden';
    numbers.dataset.values = JSON.stringify({
      angle1,
      translation1,
      t: progress,
      poses: dqs,
      at: {
        sclerp: {
          quat: paths.sclerp.quats[k],
          origin: paths.sclerp.origins[k],
          point: paths.sclerp.points[k],
        },
        separate: {
          quat: paths.separate.quats[k],
          origin: paths.separate.origins[k],
          point: paths.separate.points[k],
        },
      },
      gap: gaps[k],
      originGap: originGaps[k],
      widestGap: gaps[widest],
      widestAt: widest / (SAMPLES - 1),
      leastInterior: least,
      verdict,
      screw,
    });
    view.requestRender();
    if (prediction.revealed) done = true;
    stepGoal?.setDone(done);
    save({ angle1, translation1, t: progress, done });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    angleInput.setLanguage(next);
    prediction.setLanguage(next);
    stepGoal?.setLanguage(next);
    shell.$('[data-label="t"]').textContent = t('sclerpPaths.tLabel', next);
    shell.$('[data-label="presets"]').textContent = t('sclerpPaths.presets', next);
    for (const button of shell.$$('[data-preset]'))
      button.textContent = t(PRESET_WORDS[button.dataset.preset], next);
    tInput.setAttribute('aria-label', t('sclerpPaths.tSpoken', next));
    update();
  }

  setLanguage(lang);
  return { setLanguage, destroy: shell.destroy };
}
