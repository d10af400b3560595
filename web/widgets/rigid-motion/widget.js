import { Group, Plane, Vector3 } from 'three';
import { makeFrameAxes } from '../../scene/frame-axes.js';
import { makeAsymmetricBody } from '../../scene/body.js';
import { makeGhostBody } from '../../scene/ghost.js';
import { makePoint, makeSegment } from '../../scene/point-marker.js';
import { disposeObject } from '../../scene/angle-arc.js';
import { setObjectRotation } from '../../scene/adapter.js';
import { AngleInput } from '../../controls/angle-input/angle-input.js';
import { makeAxisInput } from '../../controls/axis-input/axis-input.js';
import { makeVectorInputs, snapCoordinate } from '../../controls/coordinate-input/coordinate-input.js';
import { MatrixView } from '../../controls/matrix-view/matrix-view.js';
import { Prediction } from '../../controls/prediction/prediction.js';
import { StepGoal } from '../../controls/step-goal/step-goal.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { degToRad } from '../../controls/format/units.js';
import { formatVector } from '../../controls/format/format-vector.js';
import { renderTex } from '../../content/tex.js';
import { t } from '../../i18n/i18n.js';
import './rigid-motion.css';

/** the range of a translation or of the point c, scene units (the coordinate controls' range) */
const RANGE = 2;
const IDENTITY = [1, 0, 0, 0];
/** the candidate places of the body's origin after A then B, in the order the buttons show them */
const CANDIDATES = ['sum', 'ab', 'ba'];
/** two places closer than this are one (scene units) */
const SAME = 1e-9;
const CAMERA = [2.8, -3.7, 2.6];
const horizontal = new Plane(new Vector3(0, 0, 1), 0);
const scratchHit = new Vector3();

const LABELS = {
  motionA: 'rigidMotion.motionA',
  motionB: 'rigidMotion.motionB',
  sceneBA: 'rigidMotion.sceneBA',
  sceneAB: 'rigidMotion.sceneAB',
  about: 'rigidMotion.about',
  aboutHint: 'rigidMotion.aboutHint',
};

const SCENE_LABELS = { ba: 'rigidMotion.scene.ba', ab: 'rigidMotion.scene.ab' };

const apart = (p, q) => Math.hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);

/**
 * Rigid motions: a rotation, then a translation, p ↦ R p + t. Two of them, A and B, each set by an angle, an axis
 * (`core.quatFromAxisAngle`) and a translation; the body after B then A (the product M_A M_B, `core.rigidMotionCompose`
 * of A with B) beside the body after A then B (M_B M_A), each scene with a ghost at rest and a ghost after the first
 * motion alone, and every 4×4 homogeneous matrix live (`core.rigidMotionMatrix`). The student first says where the
 * body's origin ends after A then B (R_B t_A + t_B, or the other order's R_A t_B + t_A, or t_A + t_B); that scene and
 * its matrix stay hidden until then. Below, A's rotation about a point c the student drags in the horizontal plane
 * or types (`core.rotationAboutPoint`: the translation c − R c, c itself fixed).
 * Props and their defaults: props.js. Saved: { angleA, axisA, translationA, angleB, axisB, translationB, center,
 * done }.
 */
export function mount(host, { core, props, lang, saved, save }) {
  let done = saved?.done === true;
  const state = {
    A: { angle: props.angleA, axis: props.axisA, translation: props.translationA },
    B: { angle: props.angleB, axis: props.axisB, translation: props.translationB },
  };
  let center = props.center;
  let language = lang;
  let candidates = null;

  const motionFieldset = (name) => `<fieldset class="rigid-motion-input" data-motion="${name}">
      <legend data-label="motion${name}"></legend></fieldset>`;
  const sceneFigure = (order) => `<figure class="rigid-scene" data-scene="${order}">
      <figcaption data-label="scene${order.toUpperCase()}"></figcaption>
      <div class="scene-box rigid-scene-box" data-box="${order}"></div>
      <div class="rigid-scene-matrix" data-matrix="${order}"></div>
      <p class="readout-line" data-readout="origin-${order}"></p></figure>`;
  const shell = widgetShell(host, {
    name: 'rigid-motion',
    title: 'rigidMotion.title',
    hint: 'rigidMotion.hint',
    layout: `
    <div class="goal-box"></div>
    <div class="rigid-scenes">${sceneFigure('ba')}${sceneFigure('ab')}</div>
    <p class="scene-hint"></p>
    <div class="prediction-box"></div>
    <div class="rigid-inputs">${motionFieldset('A')}${motionFieldset('B')}</div>
    <div class="rigid-matrices"><div data-matrix="A"></div><div data-matrix="B"></div></div>
    <section class="rigid-about">
      <h4 data-label="about"></h4>
      <p class="rigid-about-hint" data-label="aboutHint"></p>
      <div class="rigid-about-body">
        <div class="scene-box rigid-scene-box" data-box="about"></div>
        <div class="rigid-about-side">
          <fieldset class="rigid-center"><legend></legend></fieldset>
          <p class="readout-line" data-readout="about"></p>
          <div data-matrix="about"></div>
        </div>
      </div>
    </section>
    <div class="rigid-results" data-reveal="hidden"></div>`,
  });
  const readout = (name) => shell.$(`[data-readout="${name}"]`);
  const results = shell.$('.rigid-results');

  // the scenes: B then A, A then B, and the rotation about c
  const views = {};
  const poses = {};
  for (const order of ['ba', 'ab']) {
    const view = shell.addScene(shell.$(`[data-box="${order}"]`), (l) => t(SCENE_LABELS[order], l), {
      cameraPosition: CAMERA,
    });
    const rest = makeGhostBody({ color: 0x9aa0a6, opacity: 0.25, wireframe: true });
    const first = makeGhostBody({ color: 0x6a3d9a, opacity: 0.3 });
    const body = makeAsymmetricBody();
    view.scene.add(makeFrameAxes({ labelHeight: 0.3, opacity: 0.45 }), rest, first, body);
    views[order] = view;
    poses[order] = { first, body };
  }
  const aboutView = shell.addScene(shell.$('[data-box="about"]'), (l) => t('rigidMotion.scene.about', l), {
    cameraPosition: CAMERA,
  });
  const aboutRest = makeGhostBody({ color: 0x9aa0a6, opacity: 0.25, wireframe: true });
  const aboutBody = makeAsymmetricBody();
  const centerPoint = makePoint({ label: 'c', color: 0xe08a00, labelColor: '#8a5200' });
  const aboutAxis = new Group(); // the axis of the rotation through c, rebuilt when it moves
  aboutView.scene.add(
    makeFrameAxes({ labelHeight: 0.3, opacity: 0.45 }),
    aboutRest,
    aboutBody,
    centerPoint,
    aboutAxis,
  );

  // the inputs of A and B
  const inputs = {};
  for (const name of ['A', 'B']) {
    const box = shell.$(`[data-motion="${name}"]`);
    const motion = state[name];
    const angle = new AngleInput({
      labelHtml: renderTex(`\\theta_${name}`),
      labelText: `θ${name}`,
      spoken: (l) => t('rigidMotion.angleSpoken', l, { name }),
      lang,
      value: motion.angle,
      name: `angle${name}`,
      onChange: (degrees) => {
        motion.angle = degrees;
        update();
      },
    });
    const axis = makeAxisInput({
      lang,
      value: motion.axis,
      name: `axis${name}`,
      index: name,
      onChange: (next) => {
        motion.axis = next;
        update();
      },
    });
    const translation = makeVectorInputs({
      lang,
      value: motion.translation,
      min: -RANGE,
      max: RANGE,
      label: (i) => ({ html: renderTex(`t_{${name}${'xyz'[i]}}`), text: `t${name}${'xyz'[i]}` }),
      spoken: (l, i) => t('rigidMotion.translationSpoken', l, { name, axis: 'xyz'[i] }),
      name: (i) => `translation${name}-${'xyz'[i]}`,
      onChange: (next) => {
        motion.translation = next;
        update();
      },
    });
    box.append(angle.element, axis.element, ...translation.elements);
    inputs[name] = { angle, axis, translation };
  }
  const centerInputs = makeVectorInputs({
    lang,
    value: center,
    min: -RANGE,
    max: RANGE,
    label: (i) => ({ html: renderTex(`c_${'xyz'[i]}`), text: `c${'xyz'[i]}` }),
    spoken: (l, i) => t('rigidMotion.centerSpoken', l, { axis: 'xyz'[i] }),
    name: (i) => `center-${'xyz'[i]}`,
    onChange: (next) => {
      center = next;
      update();
    },
  });
  shell.$('.rigid-center').append(...centerInputs.elements);

  // dragging c: the pointer's ray meets the horizontal plane through c; this only turns the pointer into typed
  // coordinates, the motion is the core's
  aboutView.enableObjectDrag([centerPoint], (dx, dy, event) => {
    horizontal.constant = -center[2];
    if (!aboutView.pointerRay(event).ray.intersectPlane(horizontal, scratchHit)) return;
    center = [scratchHit.x, scratchHit.y, center[2]].map((c) => snapCoordinate(c, -RANGE, RANGE));
    centerInputs.show(center);
    update();
  });

  const matrixView = (nameTex, name) => new MatrixView({ nameTex, name, lang, size: 4 });
  const matrices = {
    A: matrixView('M_A', 'M_A'),
    B: matrixView('M_B', 'M_B'),
    ba: matrixView('M_A M_B', 'M_A M_B'),
    ab: matrixView('M_B M_A', 'M_B M_A'),
    about: matrixView('M_c', 'M_c'),
  };
  for (const [key, view] of Object.entries(matrices)) shell.$(`[data-matrix="${key}"]`).append(view.element);

  const stepGoal = props.goal ? new StepGoal({ lang, text: props.goal }) : null;
  if (stepGoal) shell.$('.goal-box').append(stepGoal.element);

  const prediction = new Prediction({
    lang,
    name: 'a-then-b',
    question: 'rigidMotion.question',
    choices: CANDIDATES.map((value) => ({
      value,
      label: (l) => (candidates ? formatVector(candidates[value], l, 2) : value),
    })),
    onCommit: () => update(),
    onReset: () => update(),
  });
  shell.$('.prediction-box').append(prediction.element);

  function update() {
    const motion = (name) => ({
      q: core.quatFromAxisAngle(state[name].axis, degToRad(state[name].angle)),
      t: state[name].translation,
    });
    const A = motion('A');
    const B = motion('B');
    // rigidMotionCompose(a, b) is b then a: the product M_a M_b
    const composed = { ba: core.rigidMotionCompose(A, B), ab: core.rigidMotionCompose(B, A) };
    const firsts = { ba: B, ab: A };
    const sum = core.rigidMotionCompose({ q: IDENTITY, t: A.t }, { q: IDENTITY, t: B.t }).t;
    candidates = { sum, ab: composed.ab.t, ba: composed.ba.t };
    const M = {
      A: core.rigidMotionMatrix(A.q, A.t),
      B: core.rigidMotionMatrix(B.q, B.t),
      ba: core.rigidMotionMatrix(composed.ba.q, composed.ba.t),
      ab: core.rigidMotionMatrix(composed.ab.q, composed.ab.t),
    };
    const about = core.rotationAboutPoint(A.q, center);
    M.about = core.rigidMotionMatrix(about.q, about.t);

    const shown = prediction.revealed;
    for (const order of ['ba', 'ab']) {
      const { first, body } = poses[order];
      setObjectRotation(first, core.matrixFromQuat(firsts[order].q), firsts[order].t);
      setObjectRotation(body, core.matrixFromQuat(composed[order].q), composed[order].t);
      body.visible = order === 'ba' || shown;
      readout(`origin-${order}`).textContent =
        order === 'ba' || shown
          ? t('rigidMotion.origin', language, { place: formatVector(composed[order].t, language, 2) })
          : t('rigidMotion.hidden', language);
      views[order].requestRender();
    }
    for (const key of ['A', 'B', 'ba', 'ab', 'about']) matrices[key].update(M[key]);
    matrices.ab.element.hidden = !shown;

    setObjectRotation(aboutBody, core.matrixFromQuat(about.q), about.t);
    centerPoint.position.set(...center);
    for (const child of [...aboutAxis.children]) {
      aboutAxis.remove(child);
      disposeObject(child);
    }
    // the axis of A's rotation, through c: the points c ± 2.5 u, with u the unit axis of the core's quaternion
    const u = core.axisAngleFromQuat(A.q).axis;
    const along = (s) => center.map((c, i) => c + s * u[i]);
    aboutAxis.add(makeSegment(along(-2.5), along(2.5), { color: 0xe08a00, radius: 0.015, opacity: 0.8 }));
    readout('about').textContent = t('rigidMotion.aboutReadout', language, {
      t: formatVector(about.t, language, 2),
    });
    aboutView.requestRender();

    // the verdict is the core's places: right when the place picked is where A then B puts the origin
    const right = CANDIDATES.filter((c) => apart(candidates[c], composed.ab.t) < SAME);
    if (shown) {
      prediction.judge(right.includes(prediction.committed));
      done = true;
    }
    prediction.setLanguage(language);
    stepGoal?.setDone(done);
    results.dataset.reveal = shown ? 'shown' : 'hidden';
    results.dataset.values = JSON.stringify({
      qA: A.q,
      qB: B.q,
      M,
      composed,
      candidates,
      right,
      about,
      center,
    });
    save({
      angleA: state.A.angle,
      axisA: [...state.A.axis],
      translationA: [...state.A.translation],
      angleB: state.B.angle,
      axisB: [...state.B.axis],
      translationB: [...state.B.translation],
      center: [...center],
      done,
    });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    for (const element of shell.$$('[data-label]'))
      element.textContent = t(LABELS[element.dataset.label], next);
    shell.$('.rigid-center legend').textContent = t('rigidMotion.center', next);
    for (const { angle, axis, translation } of Object.values(inputs)) {
      angle.setLanguage(next);
      axis.setLanguage(next);
      translation.setLanguage(next);
    }
    centerInputs.setLanguage(next);
    for (const view of Object.values(matrices)) view.setLanguage(next);
    stepGoal?.setLanguage(next);
    update();
  }

  setLanguage(lang);
  return { setLanguage, destroy: shell.destroy };
}
