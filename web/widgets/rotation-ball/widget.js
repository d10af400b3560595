import { Group, Mesh, MeshBasicMaterial, SphereGeometry } from 'three';
import { makeFrameAxes } from '../../scene/frame-axes.js';
import { makeAsymmetricBody } from '../../scene/body.js';
import { makePoint, makeSegment, makeDashedLine } from '../../scene/point-marker.js';
import { makeTextSprite } from '../../scene/text-sprite.js';
import { disposeObject } from '../../scene/angle-arc.js';
import { ACCENT, AXIS_COLORS, AXIS_CSS } from '../../scene/colors.js';
import { setObjectRotation } from '../../scene/adapter.js';
import { mountEulerAngles } from '../../controls/euler-angle-input/euler-angle-input.js';
import { AngleInput } from '../../controls/angle-input/angle-input.js';
import { Prediction } from '../../controls/prediction/prediction.js';
import { twoScenesShell } from '../../controls/two-scenes/two-scenes.js';
import { degToRad, radToDeg } from '../../controls/format/units.js';
import { formatNumber } from '../../controls/format/format.js';
import { formatVector } from '../../controls/format/format-vector.js';
import { renderTex } from '../../content/tex.js';
import { t } from '../../i18n/i18n.js';

const PI = Math.PI;
/** samples of the trail per turn of α (one every 2°) */
const SAMPLES_PER_TURN = 180;
/** below this angle (radians) the rotation is the identity: no axis to print */
const IDENTITY = 1e-9;
/** the shells drawn: rotations by 60°, 120° and the boundary, 180° */
const SHELLS = [PI / 3, (2 * PI) / 3];
/** the answers and their words */
const ANSWERS = {
  leaves: 'rotationBall.leaves',
  stops: 'rotationBall.stops',
  jumps: 'rotationBall.jumps',
  back: 'rotationBall.back',
};
const BALL_POINT = 0x1f5fd6;

/**
 * A sphere of equal angle, drawn as a faint solid (a wireframe this size would hide the point).
 * @param {number} radius @param {number} opacity
 */
function makeShell(radius, opacity) {
  const material = new MeshBasicMaterial({ color: 0x9aa0a6, transparent: true, opacity, depthWrite: false });
  return new Mesh(new SphereGeometry(radius, 48, 24), material);
}

const distance = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

/**
 * The ball of rotations: a rotation R(θ, u), θ ∈ [0, π], is the point θu of the ball of radius π (the core's
 * rotationVectorFromMatrix). The body starts from an orientation set by Euler angles (or a drag) and is turned further
 * by α about a fixed axis a: R = R(α, a) R_E (core.matrixFromAxisAngle, core.matMul). The student first guesses what
 * the point does once the angle passes 180°; then the trail of θu over the turn (the core's vectors every 2° of α)
 * shows the jump to the opposite side of the ball, with the gap between the two points and the small turn of the body
 * between them (core.geodesicAngleMatrices).
 * Props and their defaults: props.js. Saved: { angles, turn, done }.
 */
export function mount(host, { core, props, lang, saved, save }) {
  const { sequence, kind, turnAxis, goal } = props;
  let angles = props.angles;
  let turn = props.turn;
  let language = lang;
  let done = saved?.done === true;

  const frame = twoScenesShell(host, {
    name: 'rotation-ball',
    title: 'rotationBall.title',
    hint: 'rotationBall.hint',
    lang,
    goal,
    scenes: [
      {
        key: 'body',
        title: 'rotationBall.bodyTitle',
        label: 'rotationBall.bodyScene',
        camera: [3.2, 2.3, 1.8],
      },
      {
        key: 'ball',
        title: 'rotationBall.ballTitle',
        label: 'rotationBall.ballScene',
        camera: [6.4, 4.6, 3.4],
      },
    ],
    readouts: `
        <p class="readout-formula" data-readout="vector"></p>
        <p class="readout-line" data-readout="angle"></p>
        <p class="readout-line" data-readout="axis"></p>`,
    revealed: `
          <p class="readout-line" data-readout="jump"></p>`,
  });
  const { shell, revealed, readout, stepGoal } = frame;
  const [bodyView, ballView] = frame.views;

  // the body and the fixed axis a of the turn (a unit axis as the core normalizes it: the vector part of R(π, a)'s quaternion)
  const a = core.quatFromAxisAngle(turnAxis, PI).slice(1);
  const body = makeAsymmetricBody();
  bodyView.scene.add(
    makeFrameAxes({ labelHeight: 0.24 }),
    body,
    makeDashedLine(
      a.map((c) => -1.6 * c),
      a.map((c) => 1.6 * c),
      { color: ACCENT },
    ),
  );

  // the ball: its boundary (θ = π), two shells of equal angle, the three axes through the centre
  ballView.scene.add(makeShell(PI, 0.12), ...SHELLS.map((radius) => makeShell(radius, 0.1)));
  ['x', 'y', 'z'].forEach((letter, i) => {
    const e = [0, 1, 2].map((j) => (j === i ? PI : 0));
    const label = makeTextSprite(letter, AXIS_CSS[letter], 0.34);
    label.position.set(...e.map((c) => c * 1.12));
    ballView.scene.add(
      makeSegment(
        e.map((c) => -c),
        e,
        { color: AXIS_COLORS[letter], radius: 0.012, opacity: 0.6 },
      ),
      label,
    );
  });
  const marker = makePoint({ color: BALL_POINT, radius: 0.13 });
  const markerLabel = makeTextSprite('θu', '#1f5fd6', 0.42);
  markerLabel.position.set(0, 0, 0.42);
  marker.add(markerLabel);
  const centre = makePoint({ radius: 0.07, color: 0x55575f });
  const centreLabel = makeTextSprite('I', '#2b2b33', 0.36);
  centreLabel.position.set(0.3, 0, 0.3);
  centre.add(centreLabel);
  const trail = new Group(); // rebuilt on each change, shown once the student guessed
  ballView.scene.add(marker, centre, trail);

  const prediction = new Prediction({
    lang,
    name: 'past-half-turn',
    question: 'rotationBall.question',
    choices: Object.entries(ANSWERS).map(([value, label]) => ({ value, label })),
    onCommit: () => update(),
    onReset: () => update(),
  });
  shell.$('.prediction-box').append(prediction.element);

  const euler = mountEulerAngles(shell.$('.angles-box'), { sequence, kind, angles, lang }, (next) => {
    angles = next;
    update();
  });
  const turnInput = new AngleInput({
    labelHtml: '',
    lang,
    value: turn,
    min: 0,
    max: 360,
    name: 'turn',
    spoken: (l) => t('rotationBall.turnSpoken', l),
    onChange: (degrees) => {
      turn = degrees;
      update();
    },
  });
  shell.$('.angles-box').append(turnInput.element);
  // sideways drags turn about the first axis of the sequence, up/down about the second (as the sliders do)
  bodyView.enableObjectDrag([body], (dx, dy) => euler.dragBy(dx, dy));

  /** the rotation after the Euler orientation and a turn by alpha (radians) about a */
  const rotationAt = (start, alpha) => core.matMul(core.matrixFromAxisAngle(a, alpha), start);

  /**
   * The trail of θu for α from 0 to `to` (radians), from the core every 2°, and the jumps in it: consecutive points
   * further apart than π (a step of 2° moves θu by 2° in angle elsewhere; only the gluing of the boundary jumps).
   */
  function trailOf(start, to) {
    const samples = Math.max(1, Math.ceil((SAMPLES_PER_TURN * to) / (2 * PI)));
    const points = [];
    const matrices = [];
    for (let k = 0; k <= samples; k++) {
      const m = rotationAt(start, (to * k) / samples);
      matrices.push(m);
      points.push(core.rotationVectorFromMatrix(m));
    }
    const jumps = [];
    for (let k = 1; k < points.length; k++)
      if (distance(points[k], points[k - 1]) > PI)
        jumps.push({
          alpha: (to * (k - 0.5)) / samples,
          from: points[k - 1],
          to: points[k],
          gap: distance(points[k], points[k - 1]),
          turned: core.geodesicAngleMatrices(matrices[k - 1], matrices[k]),
        });
    return { points, jumps };
  }

  function clear() {
    for (const child of [...trail.children]) {
      trail.remove(child);
      disposeObject(child);
    }
  }

  function update() {
    const start = core.matrixFromEuler(sequence, kind, angles.map(degToRad));
    const R = rotationAt(start, degToRad(turn));
    const vector = core.rotationVectorFromMatrix(R);
    const { axis, angle } = core.axisAngleFromMatrix(R);
    setObjectRotation(body, R);
    marker.position.set(...vector);
    bodyView.requestRender();

    // what the core's numbers say happens over a whole turn of α: the answer the guess is judged by
    const whole = trailOf(start, 2 * PI);
    const answer = whole.jumps.length > 0 ? 'jumps' : 'back';
    if (prediction.revealed) prediction.judge(prediction.committed === answer);
    revealed.dataset.reveal = prediction.revealed ? 'shown' : 'hidden';

    const sofar = trailOf(start, degToRad(turn));
    clear();
    if (prediction.revealed) {
      // the trail, a tube from sample to sample, broken at each jump (those two samples are the same rotation)
      for (let k = 1; k < sofar.points.length; k++)
        if (distance(sofar.points[k], sofar.points[k - 1]) <= PI)
          trail.add(makeSegment(sofar.points[k - 1], sofar.points[k], { color: ACCENT, radius: 0.035 }));
      for (const jump of sofar.jumps)
        trail.add(makeDashedLine(jump.from, jump.to, { color: ACCENT, opacity: 0.6 }));
    }
    ballView.requestRender();

    const identity = angle < IDENTITY;
    readout('vector').textContent = t('rotationBall.vector', language, {
      vector: formatVector(vector, language),
    });
    readout('angle').textContent = t('rotationBall.angle', language, {
      degrees: `${formatNumber(radToDeg(angle), language, 2)}°`,
      radians: formatNumber(angle, language, 4),
      pi: formatNumber(PI, language, 4),
    });
    readout('axis').textContent = identity
      ? t('rotationBall.identity', language)
      : t('rotationBall.axis', language, { axis: formatVector(axis, language) });
    const jump = sofar.jumps.at(-1);
    readout('jump').textContent = jump
      ? t('rotationBall.jump', language, {
          alpha: `${formatNumber(radToDeg(jump.alpha), language, 0)}°`,
          from: formatVector(jump.from, language, 2),
          to: formatVector(jump.to, language, 2),
          gap: formatNumber(jump.gap, language, 2),
          turned: `${formatNumber(radToDeg(jump.turned), language, 2)}°`,
        })
      : t('rotationBall.noJump', language);

    if (prediction.revealed && sofar.jumps.length > 0) done = true;
    stepGoal?.setDone(done);
    revealed.dataset.values = JSON.stringify({
      matrix: R,
      start,
      turnAxis: a,
      vector,
      axis,
      angle,
      answer,
      jumps: sofar.jumps,
      trail: sofar.points.length,
    });
    save({ angles: [...angles], turn, done });
  }

  function setLanguage(next) {
    language = next;
    frame.setLanguage(next);
    const axisText = formatVector(a, next, 2);
    turnInput.setLabel(
      `${renderTex('\\alpha')} — ${t('rotationBall.turn', next, { axis: axisText })}`,
      t('rotationBall.turn', next, { axis: axisText }),
    );
    turnInput.setLanguage(next);
    euler.setLanguage(next);
    prediction.setLanguage(next);
    update();
  }

  setLanguage(lang);
  return { setLanguage, destroy: shell.destroy };
}
