import { Group } from 'three';
import { makeFrameAxes } from '../../scene/frame-axes.js';
import { makeAsymmetricBody } from '../../scene/body.js';
import { makeGhostBody } from '../../scene/ghost.js';
import { makePoint, makeSegment } from '../../scene/point-marker.js';
import { makePolyline } from '../../scene/polyline.js';
import { disposeObject } from '../../scene/angle-arc.js';
import { setObjectRotation } from '../../scene/adapter.js';
import { AngleInput } from '../../controls/angle-input/angle-input.js';
import { makeAxisInput } from '../../controls/axis-input/axis-input.js';
import { makeCoordinateInput, makeVectorInputs } from '../../controls/coordinate-input/coordinate-input.js';
import { Prediction } from '../../controls/prediction/prediction.js';
import { StepGoal } from '../../controls/step-goal/step-goal.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { degToRad, radToDeg } from '../../controls/format/units.js';
import { formatNumber } from '../../controls/format/format.js';
import { formatVector } from '../../controls/format/format-vector.js';
import { renderTex } from '../../content/tex.js';
import { t } from '../../i18n/i18n.js';
import './screw-motion.css';

/** the range of the translation and of the point, scene units (the coordinate controls' range) */
const RANGE = 2;
const IDENTITY = [1, 0, 0, 0];
/** the slides offered before the answer, in the order the buttons show them */
const CANDIDATES = ['length', 'zero', 'slide'];
/** two slides closer than this are one (scene units) */
const SAME = 1e-9;
/** the samples of the point's path along the screw */
const PATH_SAMPLES = 48;
/** half the length of the drawn screw axis, scene units */
const AXIS_HALF = 3;
const ACCENT = 0xe08a00;

const quatText = (q, lang) => formatVector(q, lang, 4);
const LABELS = { motion: 'screwMotion.motion', point: 'screwMotion.point' };

/**
 * The dual quaternion of a rigid motion, and its screw. The student sets a rotation (angle, axis) and a translation;
 * the core gives σ = r + ε d with d = ½ t r (`core.dualQuatFromRotationTranslation`), its dual norm
 * |r| + ε (r·d)/|r| = 1 + ε 0 (`core.dualQuatNorm`), the image r p r* + t of a point (`core.dualQuatTransformPoint`)
 * and the screw of the motion (`core.dualQuatScrew`, Chasles): a rotation by θ about a line and a slide s along it.
 * The body follows the screw as the student scrubs τ from 0 to 1 (`core.dualQuatFromScrew` of τθ and τs about the
 * same line), and the point's whole path along it (a helix about the axis) is drawn. The student first says how far
 * the body slides along the axis; the axis and the screw's numbers stay hidden until then.
 * Props and their defaults: props.js. Saved: { angle, axis, translation, point, tau, done }.
 */
export function mount(host, { core, props, lang, saved, save }) {
  let done = saved?.done === true;
  const state = {
    angle: props.angle,
    axis: props.axis,
    translation: props.translation,
    point: props.point,
    tau: props.tau,
  };
  let language = lang;
  let candidates = null;

  const shell = widgetShell(host, {
    name: 'screw-motion',
    title: 'screwMotion.title',
    hint: 'screwMotion.hint',
    sceneLabel: 'screwMotion.scene',
    camera: [3.4, -4.6, 3.2],
    layout: `
    <div class="goal-box"></div>
    <div class="screw-layout">
      <div class="screw-main">
        <div class="scene-box"></div>
        <p class="scene-hint"></p>
        <div class="screw-tau"></div>
        <div class="screw-numbers">
          <p class="readout-formula" data-readout="real"></p>
          <p class="readout-formula" data-readout="dual"></p>
          <p class="readout-line" data-readout="norm"></p>
          <p class="readout-line" data-readout="image"></p>
        </div>
        <div class="prediction-box"></div>
        <div class="screw-result" data-reveal="hidden">
          <p class="readout-line" data-readout="screw"></p>
          <p class="readout-line" data-readout="axis"></p>
          <p class="readout-line" data-readout="dual-form"></p>
        </div>
      </div>
      <div class="screw-side">
        <fieldset class="screw-motion-input"><legend data-label="motion"></legend></fieldset>
        <fieldset class="screw-point"><legend data-label="point"></legend></fieldset>
      </div>
    </div>`,
  });
  const readout = (name) => shell.$(`[data-readout="${name}"]`);
  const result = shell.$('.screw-result');

  const { view } = shell;
  const rest = makeGhostBody({ color: 0x9aa0a6, opacity: 0.25, wireframe: true });
  const end = makeGhostBody({ color: 0x6a3d9a, opacity: 0.25 });
  const body = makeAsymmetricBody();
  const point = makePoint({ label: 'p', radius: 0.06 });
  const image = makePoint({ label: 'p′', radius: 0.06, color: 0x6a3d9a, labelColor: '#6a3d9a' });
  const moving = makePoint({ radius: 0.05, color: ACCENT });
  const drawn = new Group(); // the axis and the point's path, rebuilt on each change
  view.scene.add(
    makeFrameAxes({ labelHeight: 0.3, opacity: 0.45 }),
    rest,
    end,
    body,
    point,
    image,
    moving,
    drawn,
  );

  const motionBox = shell.$('.screw-motion-input');
  const angleInput = new AngleInput({
    labelHtml: renderTex('\\theta_R'),
    labelText: 'θR',
    spoken: (l) => t('screwMotion.angleSpoken', l),
    lang,
    value: state.angle,
    name: 'angle',
    onChange: (degrees) => {
      state.angle = degrees;
      update();
    },
  });
  const axisInput = makeAxisInput({
    lang,
    value: state.axis,
    name: 'axis',
    onChange: (next) => {
      state.axis = next;
      update();
    },
  });
  const translationInputs = makeVectorInputs({
    lang,
    value: state.translation,
    min: -RANGE,
    max: RANGE,
    label: (i) => ({ html: renderTex(`t_${'xyz'[i]}`), text: `t${'xyz'[i]}` }),
    spoken: (l, i) => t('screwMotion.translationSpoken', l, { axis: 'xyz'[i] }),
    name: (i) => `translation-${'xyz'[i]}`,
    onChange: (next) => {
      state.translation = next;
      update();
    },
  });
  motionBox.append(angleInput.element, axisInput.element, ...translationInputs.elements);
  const pointInputs = makeVectorInputs({
    lang,
    value: state.point,
    min: -RANGE,
    max: RANGE,
    label: (i) => ({ html: renderTex(`p_${'xyz'[i]}`), text: `p${'xyz'[i]}` }),
    spoken: (l, i) => t('screwMotion.pointSpoken', l, { axis: 'xyz'[i] }),
    name: (i) => `point-${'xyz'[i]}`,
    onChange: (next) => {
      state.point = next;
      update();
    },
  });
  shell.$('.screw-point').append(...pointInputs.elements);
  const tauInput = makeCoordinateInput({
    labelHtml: renderTex('\\tau'),
    labelText: 'τ',
    spoken: (l) => t('screwMotion.tauSpoken', l),
    lang,
    value: state.tau,
    min: 0,
    max: 1,
    name: 'tau',
    onChange: (value) => {
      state.tau = value;
      update();
    },
  });
  shell.$('.screw-tau').append(tauInput.element);

  const stepGoal = props.goal ? new StepGoal({ lang, text: props.goal }) : null;
  if (stepGoal) shell.$('.goal-box').append(stepGoal.element);

  const prediction = new Prediction({
    lang,
    name: 'slide',
    question: 'screwMotion.question',
    choices: CANDIDATES.map((value) => ({
      value,
      label: (l) => (candidates ? formatNumber(candidates[value], l, 2) : value),
    })),
    onCommit: () => update(),
    onReset: () => update(),
  });
  shell.$('.prediction-box').append(prediction.element);

  /** the motion τ of the way along the screw: τθ about the same line, slid by τs */
  const along = ({ angle, slide, direction, point: through }, tau) =>
    core.dualQuatFromScrew({ angle: tau * angle, slide: tau * slide, direction, point: through });
  /** poses a three.js object by a unit dual quaternion: its rotation and its translation 2 d r* */
  const pose = (object, dq) =>
    setObjectRotation(object, core.matrixFromQuat(dq.real), core.dualQuatTranslation(dq));

  function update() {
    const q = core.quatFromAxisAngle(state.axis, degToRad(state.angle));
    const dq = core.dualQuatFromRotationTranslation(q, state.translation);
    const norm = core.dualQuatNorm(dq);
    const moved = core.dualQuatTransformPoint(dq, state.point);
    const screw = core.dualQuatScrew(dq);
    // the slides offered: the screw's (along its axis), the whole translation's length (the screw of the
    // translation alone), and none
    const length = core.dualQuatScrew(
      core.dualQuatFromRotationTranslation(IDENTITY, state.translation),
    ).slide;
    candidates = { slide: screw.slide, length, zero: 0 };
    const now = along(screw, state.tau);
    const path = Array.from({ length: PATH_SAMPLES + 1 }, (_, k) =>
      core.dualQuatTransformPoint(along(screw, k / PATH_SAMPLES), state.point),
    );
    const shown = prediction.revealed;

    pose(body, now);
    pose(end, dq);
    point.position.set(...state.point);
    image.position.set(...moved);
    moving.position.set(...core.dualQuatTransformPoint(now, state.point));
    for (const child of [...drawn.children]) {
      drawn.remove(child);
      disposeObject(child);
    }
    drawn.add(makePolyline(path, { color: ACCENT, opacity: 0.9 }));
    if (shown && !screw.pureTranslation) {
      const at = (s) => screw.point.map((c, i) => c + s * screw.direction[i]);
      drawn.add(
        makeSegment(at(-AXIS_HALF), at(AXIS_HALF), { color: 0x2b2b33, radius: 0.018, opacity: 0.85 }),
      );
    }
    view.requestRender();

    readout('real').textContent = `r = ${quatText(dq.real, language)}`;
    readout('dual').textContent = `d = ½ t r = ${quatText(dq.dual, language)}`;
    readout('norm').textContent = t('screwMotion.norm', language, {
      real: formatNumber(norm.real, language, 6),
      dual: formatNumber(norm.dual, language, 6),
    });
    readout('image').textContent = t('screwMotion.image', language, {
      p: formatVector(state.point, language, 2),
      image: formatVector(moved, language, 3),
    });
    if (!shown) {
      readout('screw').textContent = '';
      readout('axis').textContent = '';
      readout('dual-form').textContent = '';
    } else if (screw.pureTranslation) {
      readout('screw').textContent = t('screwMotion.translationOnly', language, {
        slide: formatNumber(screw.slide, language, 3),
      });
      readout('axis').textContent = '';
      readout('dual-form').textContent = '';
    } else {
      readout('screw').textContent = t('screwMotion.screw', language, {
        angle: `${formatNumber(radToDeg(screw.angle), language, 1)}°`,
        slide: formatNumber(screw.slide, language, 3),
      });
      readout('axis').textContent = t('screwMotion.axis', language, {
        direction: formatVector(screw.direction, language, 3),
        point: formatVector(screw.point, language, 3),
      });
      readout('dual-form').textContent = t('screwMotion.dualForm', language, {
        pitch: formatNumber(screw.pitch, language, 3),
      });
    }

    // the verdict is the core's slide: right when the slide picked is the screw's
    const right = CANDIDATES.filter((c) => Math.abs(candidates[c] - screw.slide) < SAME);
    if (shown) {
      prediction.judge(right.includes(prediction.committed));
      done = true;
    }
    prediction.setLanguage(language);
    stepGoal?.setDone(done);
    result.dataset.reveal = shown ? 'shown' : 'hidden';
    result.dataset.values = JSON.stringify({
      q,
      dq,
      norm,
      moved,
      screw,
      candidates,
      right,
      now,
      movingPoint: core.dualQuatTransformPoint(now, state.point),
    });
    save({
      angle: state.angle,
      axis: [...state.axis],
      translation: [...state.translation],
      point: [...state.point],
      tau: state.tau,
      done,
    });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    for (const element of shell.$$('[data-label]'))
      element.textContent = t(LABELS[element.dataset.label], next);
    angleInput.setLanguage(next);
    axisInput.setLanguage(next);
    translationInputs.setLanguage(next);
    pointInputs.setLanguage(next);
    tauInput.setLanguage(next);
    stepGoal?.setLanguage(next);
    update();
  }

  setLanguage(lang);
  return { setLanguage, destroy: shell.destroy };
}
