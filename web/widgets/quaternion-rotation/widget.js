import { makeFrameAxes } from '../../scene/frame-axes.js';
import { makeArrow, pointArrow } from '../../scene/arrow.js';
import { makePoint } from '../../scene/point-marker.js';
import { makePolyline } from '../../scene/polyline.js';
import { AngleInput } from '../../controls/angle-input/angle-input.js';
import { makeAxisInput } from '../../controls/axis-input/axis-input.js';
import { makeVectorInputs } from '../../controls/coordinate-input/coordinate-input.js';
import { Prediction } from '../../controls/prediction/prediction.js';
import { StepGoal } from '../../controls/step-goal/step-goal.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { degToRad } from '../../controls/format/units.js';
import { formatNumber } from '../../controls/format/format.js';
import { formatVector } from '../../controls/format/format-vector.js';
import { renderTex } from '../../content/tex.js';
import { t } from '../../i18n/i18n.js';
import './quaternion-rotation.css';

/** points on the path drawn from p to p′ */
const PATH_SAMPLES = 48;
/** two images closer than this are the same point */
const SAME = 1e-9;
const AXES = ['x', 'y', 'z'];

const negate = (q) => q.map((c) => -c);
const distance = (a, b) => Math.hypot(...a.map((c, i) => c - b[i]));

/**
 * A point turned by a quaternion, p′ = q p q*, with q = [cos θ/2, sin θ/2 u] (`core.quatFromAxisAngle`): the two
 * Hamilton products are the core's (`core.quatMultiply`, `core.quatConjugate`), checked against its one-formula
 * rotation (`core.quatRotate`). The half angle made visible: q p alone has a scalar part −sin(θ/2) u·p, so it is no
 * point at all, and q* cancels it. With −q the signs cancel and p′ is the same; the student first guesses where −q
 * sends p. Turning about a point c is c + q (p − c) q* (`core.rotateAboutPoint`).
 * Props and their defaults: props.js. Saved: { angleDeg, axis, point, center, aboutCenter, negated, done }.
 */
export function mount(host, { core, props, lang, saved, save }) {
  let done = saved?.done === true;
  let negated = saved?.negated === true;
  let angleDeg = props.angleDeg;
  let axis = [...props.axis];
  let point = [...props.point];
  let center = [...props.center];
  let aboutCenter = props.aboutCenter;
  let language = lang;

  const shell = widgetShell(host, {
    name: 'quaternion-rotation',
    title: 'quaternionRotation.title',
    hint: 'quaternionRotation.hint',
    sceneLabel: 'quaternionRotation.scene',
    layout: `
    <div class="goal-box"></div>
    <div class="qrot-top">
      <div class="qrot-scene">
        <div class="scene-box"></div>
        <p class="scene-hint"></p>
        <p class="readout-formula" data-readout="q"></p>
        <p class="readout-formula" data-readout="qp"></p>
        <p class="readout-formula" data-readout="image"></p>
        <p class="readout-line" data-readout="lengths"></p>
      </div>
      <div class="qrot-controls">
        <div class="qrot-angle"></div>
        <div class="qrot-axis"></div>
        <fieldset class="qrot-point"><legend data-label="point"></legend></fieldset>
        <label class="qrot-toggle"><input type="checkbox" data-input="about-center"> <span data-label="aboutCenter"></span></label>
        <fieldset class="qrot-center"><legend data-label="center"></legend></fieldset>
      </div>
    </div>
    <div class="prediction-box"></div>
    <div class="qrot-negated" data-reveal="hidden">
      <label class="qrot-toggle"><input type="checkbox" data-input="negated"> <span data-label="negated"></span></label>
      <p class="readout-formula" data-readout="negated"></p>
    </div>`,
  });
  const readout = (name) => shell.$(`[data-readout="${name}"]`);
  const reveal = shell.$('.qrot-negated');
  const negatedBox = shell.$('[data-input="negated"]');
  const centerBox = shell.$('[data-input="about-center"]');
  centerBox.checked = aboutCenter;
  negatedBox.checked = negated;

  const { view } = shell;
  const frame = makeFrameAxes({ labelHeight: 0.18, opacity: 0.45 });
  const axisArrow = makeArrow([0, 0, 1], { length: 1.4, radius: 0.02, color: 0xe08a00 });
  const pMarker = makePoint({ color: 0x2b2b33, label: 'p' });
  const imageMarker = makePoint({ color: 0x1f6fd1, label: 'p′', labelColor: '#1f6fd1' });
  const centerMarker = makePoint({ radius: 0.05, color: 0xe08a00, label: 'c', labelColor: '#8a5a00' });
  // the vector part of q p alone: for p across the axis, p turned by θ/2 only, half way to p′
  const halfMarker = makePoint({ radius: 0.045, color: 0x8a8d96, label: 'q p', labelColor: '#5b5d66' });
  let path = null;
  view.scene.add(frame, axisArrow, pMarker, imageMarker, centerMarker, halfMarker);

  const angleInput = new AngleInput({
    labelHtml: renderTex('\\theta'),
    labelText: 'θ',
    lang,
    value: angleDeg,
    min: -360,
    max: 360,
    name: 'theta',
    onChange: (value) => {
      angleDeg = value;
      update();
    },
  });
  shell.$('.qrot-angle').append(angleInput.element);
  const axisInput = makeAxisInput({
    lang,
    value: axis,
    onChange: (next) => {
      axis = next;
      update();
    },
  });
  shell.$('.qrot-axis').append(axisInput.element);
  const spokenKeys = { p: 'quaternionRotation.pSpoken', c: 'quaternionRotation.cSpoken' };
  const vectorOptions = (name, value, onChange) => ({
    lang,
    value,
    min: -2,
    max: 2,
    name: (i) => `${name}-${AXES[i]}`,
    label: (i) => ({ html: renderTex(`${name}_${AXES[i]}`), text: `${name}${AXES[i]}` }),
    spoken: (l, i) => t(spokenKeys[name], l, { component: AXES[i] }),
    onChange,
  });
  const pointInputs = makeVectorInputs(
    vectorOptions('p', point, (next) => {
      point = next;
      update();
    }),
  );
  shell.$('.qrot-point').append(...pointInputs.elements);
  const centerInputs = makeVectorInputs(
    vectorOptions('c', center, (next) => {
      center = next;
      update();
    }),
  );
  shell.$('.qrot-center').append(...centerInputs.elements);
  centerBox.addEventListener('change', () => {
    aboutCenter = centerBox.checked;
    update();
  });
  negatedBox.addEventListener('change', () => {
    negated = negatedBox.checked;
    update();
  });

  const prediction = new Prediction({
    lang,
    name: 'minus-q',
    question: 'quaternionRotation.question',
    choices: [
      { value: 'same', label: 'quaternionRotation.same' },
      { value: 'opposite', label: 'quaternionRotation.opposite' },
      { value: 'reverse', label: 'quaternionRotation.reverse' },
    ],
    onCommit: () => update(),
    onReset: () => update(),
  });
  shell.$('.prediction-box').append(prediction.element);
  const stepGoal = props.goal ? new StepGoal({ lang, text: props.goal }) : null;
  if (stepGoal) shell.$('.goal-box').append(stepGoal.element);

  /** the image of x by q: about the origin, or about c */
  const turn = (q, x) => (aboutCenter ? core.rotateAboutPoint(q, center, x) : core.quatRotate(q, x));

  function drawPath(theta, from) {
    const points = [];
    for (let i = 0; i <= PATH_SAMPLES; i++)
      points.push(turn(core.quatFromAxisAngle(axis, (theta * i) / PATH_SAMPLES), from));
    if (path) {
      view.scene.remove(path);
      path.geometry.dispose();
      path.material.dispose();
    }
    path = makePolyline(points, { color: 0x1f6fd1, opacity: 0.8 });
    view.scene.add(path);
  }

  function update() {
    const theta = degToRad(angleDeg);
    const q = core.quatFromAxisAngle(axis, theta);
    const u = core.quatFromAxisAngle(axis, Math.PI).slice(1); // the half turn is [0, u]: the unit axis the core used
    const origin = aboutCenter ? center : [0, 0, 0];
    // the vector turned: p itself, or p − c about a point
    const arm = point.map((c, i) => c - origin[i]);
    const pure = [0, ...arm];
    const qp = core.quatMultiply(q, pure);
    const qpq = core.quatMultiply(qp, core.quatConjugate(q));
    const image = qpq.slice(1).map((c, i) => c + origin[i]);
    const direct = turn(q, point); // the core's one-formula rotation, the same point
    const minusQ = negate(q);
    const minusProducts = core.quatMultiply(core.quatMultiply(minusQ, pure), core.quatConjugate(minusQ));
    const minusImage = minusProducts.slice(1).map((c, i) => c + origin[i]);
    const shown = negated ? minusImage : image;

    pMarker.position.set(...point);
    halfMarker.position.set(...qp.slice(1).map((c, i) => c + origin[i]));
    imageMarker.position.set(...shown);
    centerMarker.visible = aboutCenter;
    shell.$('.qrot-center').hidden = !aboutCenter; // its fields only when they count
    centerMarker.position.set(...center);
    axisArrow.position.set(...origin);
    pointArrow(axisArrow, u);
    drawPath(theta, point);

    const l = language;
    readout('q').textContent = t('quaternionRotation.q', l, {
      half: formatNumber(angleDeg / 2, l, 1),
      q: formatVector(q, l, 4),
      u: formatVector(u, l, 4),
    });
    readout('qp').textContent = t('quaternionRotation.qp', l, {
      which: aboutCenter ? 'q (p − c)' : 'q p',
      qp: formatVector(qp, l, 4),
      scalar: formatNumber(qp[0], l, 4),
    });
    readout('image').textContent = t(
      aboutCenter ? 'quaternionRotation.imageCenter' : 'quaternionRotation.image',
      l,
      {
        qpq: formatVector(qpq, l, 4),
        image: formatVector(image, l, 4),
      },
    );
    readout('lengths').textContent = t('quaternionRotation.lengths', l, {
      before: formatNumber(Math.hypot(...arm), l, 4),
      after: formatNumber(Math.hypot(...qpq.slice(1)), l, 4),
    });
    readout('negated').textContent = t('quaternionRotation.negatedImage', l, {
      q: formatVector(minusQ, l, 4),
      image: formatVector(minusImage, l, 4),
      gap: formatNumber(distance(minusImage, image), l, 4),
    });

    if (prediction.revealed)
      prediction.judge((prediction.committed === 'same') === distance(minusImage, image) < SAME);
    reveal.dataset.reveal = prediction.revealed ? 'shown' : 'hidden';
    if (!prediction.revealed) negated = false;
    negatedBox.checked = negated;
    imageMarker.position.set(...(negated ? minusImage : image));
    reveal.dataset.values = JSON.stringify({
      angleDeg,
      axis,
      point,
      center,
      aboutCenter,
      negated,
      q,
      u,
      qp,
      qpq,
      image,
      direct,
      minusQ,
      minusImage,
    });
    view.requestRender();
    if (prediction.revealed) done = true;
    stepGoal?.setDone(done);
    save({ angleDeg, axis: [...axis], point: [...point], center: [...center], aboutCenter, negated, done });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    angleInput.setLanguage(next);
    axisInput.setLanguage(next);
    pointInputs.setLanguage(next);
    centerInputs.setLanguage(next);
    prediction.setLanguage(next);
    stepGoal?.setLanguage(next);
    const labels = {
      point: 'quaternionRotation.point',
      center: 'quaternionRotation.center',
      aboutCenter: 'quaternionRotation.aboutCenter',
      negated: 'quaternionRotation.useMinusQ',
    };
    for (const [name, key] of Object.entries(labels))
      shell.$(`[data-label="${name}"]`).textContent = t(key, next);
    update();
  }

  setLanguage(lang);
  return { setLanguage, destroy: shell.destroy };
}
