import { makeArrow, pointArrow } from '../../scene/arrow.js';
import { makeAsymmetricBody } from '../../scene/body.js';
import { makeFrameAxes } from '../../scene/frame-axes.js';
import { setObjectLinearMap, setObjectRotation } from '../../scene/adapter.js';
import { AXIS_COLORS } from '../../scene/colors.js';
import { makeTextSprite } from '../../scene/text-sprite.js';
import { AngleInput } from '../../controls/angle-input/angle-input.js';
import { MatrixView } from '../../controls/matrix-view/matrix-view.js';
import { Prediction } from '../../controls/prediction/prediction.js';
import { StepGoal } from '../../controls/step-goal/step-goal.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { degToRad, radToDeg } from '../../controls/format/units.js';
import { formatError, formatNumber } from '../../controls/format/format.js';
import { renderTex } from '../../content/tex.js';
import { t } from '../../i18n/i18n.js';
import './matrix-average.css';

const IDENTITY_QUAT = [1, 0, 0, 0];
const NO_TRANSLATION = [0, 0, 0];
/** where the two blends are drawn: the average of the matrices, the dual-quaternion blend */
const PLACES = { lbs: [-1.15, 0, 0], dlb: [1.15, 0, 0] };
/** the scene's frames are drawn at this scale */
const SIZE = 0.8;
/** the prediction's answers, by the determinant they stand for, and their words */
const ANSWERS = { one: 1, half: 0.5, zero: 0, minusOne: -1 };
const ANSWER_WORDS = {
  one: 'matrixAverage.one',
  half: 'matrixAverage.half',
  zero: 'matrixAverage.zero',
  minusOne: 'matrixAverage.minusOne',
};
/** an axis shorter than this is drawn as gone */
const VANISHED = 1e-9;

const column = (m, c) => [m[c], m[3 + c], m[6 + c]];
/** the 3×3 block of a 4×4 homogeneous matrix (row-major), where the blend of the rotations is */
const linearBlock = (m16) => [0, 1, 2].flatMap((r) => [0, 1, 2].map((c) => m16[4 * r + c]));

/**
 * Why skinning cannot average matrices: bone 1 stays (R₁ = I), bone 2 is twisted by θ about the bone's axis, and a
 * vertex follows both with weights w and 1 − w. The average M = w R₁ + (1 − w) R₂ is `core.linearBlendRigid`'s, with
 * its determinant and ‖MᵀM − I‖: its columns, drawn as a frame, shrink and stop being perpendicular, and the body
 * mapped by M flattens; at θ = 180° and w = ½ it collapses to a line (det 0), the candy wrapper. Beside it, the same two
 * motions blended as dual quaternions (`core.dualQuatBlend`) give a rotation (`core.rotationDefect` says so). The
 * student first gives the determinant at the half-turn (the core's, judged); the numbers wait until then.
 * Props and their defaults: props.js. Saved: { angle, w, done }.
 */
export function mount(host, { core, props, lang, saved, save }) {
  let done = saved?.done === true;
  let angleDeg = props.angle;
  let weight = props.w;
  let language = lang;
  const axis = props.axis;

  const shell = widgetShell(host, {
    name: 'matrix-average',
    title: 'matrixAverage.title',
    hint: 'matrixAverage.hint',
    sceneLabel: 'matrixAverage.scene',
    camera: [0.5, -3.5, 1.6],
    layout: `
    <div class="goal-box"></div>
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <div class="average-controls">
      <div class="angle-slot"></div>
      <label class="average-w"><span data-label="w"></span>
        <input type="range" data-input="w" min="0" max="100" step="1" value="50"></label>
    </div>
    <div class="average-matrices"><div class="matrix-slot" data-matrix="lbs"></div>
      <div class="matrix-slot" data-matrix="dlb"></div></div>
    <div class="prediction-box"></div>
    <div class="average-numbers" data-reveal="hidden">
      <p class="readout-line" data-readout="lbs"></p>
      <p class="readout-line" data-readout="dlb"></p>
    </div>`,
  });
  const readout = (name) => shell.$(`[data-readout="${name}"]`);
  const numbers = shell.$('.average-numbers');
  const wInput = shell.$('[data-input="w"]');

  const { view } = shell;
  // the bones' frames, faint, at both places; the blended frame of the average as three free arrows
  const boneFrames = Object.values(PLACES).flatMap((at) =>
    [0, 1].map(() => {
      const frame = makeFrameAxes({ labels: false, opacity: 0.22, length: SIZE });
      frame.userData.at = at;
      return frame;
    }),
  );
  const averageAxes = ['x', 'y', 'z'].map((name) => {
    const arrow = makeArrow([0, 1, 0], { length: 1, radius: 0.03, color: AXIS_COLORS[name] });
    arrow.position.set(...PLACES.lbs);
    return arrow;
  });
  const dlbFrame = makeFrameAxes({ labels: false, length: SIZE, radius: 0.03 });
  const bodies = { lbs: makeAsymmetricBody(), dlb: makeAsymmetricBody() };
  // the names of the two blends above them (the same in both languages)
  const names = Object.entries(PLACES).map(([name, at]) => {
    const label = makeTextSprite(name.toUpperCase(), '#3a3c44', 0.2);
    label.position.set(at[0], at[1], at[2] + 1.05);
    return label;
  });
  view.scene.add(...boneFrames, ...averageAxes, dlbFrame, bodies.lbs, bodies.dlb, ...names);

  const matrices = {
    lbs: new MatrixView({ nameTex: 'M = wR_1 + (1 - w)R_2', name: 'M', lang }),
    dlb: new MatrixView({ nameTex: 'R_{\\mathrm{DLB}}', name: 'R DLB', lang }),
  };
  for (const [name, matrix] of Object.entries(matrices))
    shell.$(`[data-matrix="${name}"]`).append(matrix.element);

  const angleInput = new AngleInput({
    labelHtml: renderTex('\\theta'),
    labelText: 'θ',
    spoken: (l) => t('matrixAverage.angleSpoken', l),
    lang,
    value: angleDeg,
    min: 0,
    max: 180,
    name: 'twist',
    onChange: (value) => {
      angleDeg = value;
      update();
    },
  });
  shell.$('.angle-slot').append(angleInput.element);
  wInput.addEventListener('input', () => {
    weight = Number(wInput.value) / 100;
    update();
  });

  const prediction = new Prediction({
    lang,
    name: 'half-turn-det',
    question: 'matrixAverage.question',
    choices: Object.keys(ANSWERS).map((value) => ({ value, label: ANSWER_WORDS[value] })),
    onCommit: () => update(),
    onReset: () => update(),
  });
  shell.$('.prediction-box').append(prediction.element);
  const stepGoal = props.goal ? new StepGoal({ lang, text: props.goal }) : null;
  if (stepGoal) shell.$('.goal-box').append(stepGoal.element);

  /** the two bones' motions for a twist of `radians`, as the core's blends take them */
  const bones = (radians) => [
    { q: IDENTITY_QUAT, t: NO_TRANSLATION },
    { q: core.quatFromAxisAngle(axis, radians), t: NO_TRANSLATION },
  ];
  const averageOf = (radians, w) => core.linearBlendRigid(bones(radians), [w, 1 - w]);
  // the answer to the question, from the core at the half-turn whatever θ and w are set to: the nearest choice
  const detAtHalfTurn = averageOf(Math.PI, 0.5).determinant;
  const answer = Object.keys(ANSWERS).reduce((best, key) =>
    Math.abs(ANSWERS[key] - detAtHalfTurn) < Math.abs(ANSWERS[best] - detAtHalfTurn) ? key : best,
  );

  function update() {
    const l = language;
    const radians = degToRad(angleDeg);
    const motions = bones(radians);
    const weights = [weight, 1 - weight];
    const average = core.linearBlendRigid(motions, weights);
    const M = linearBlock(average.matrix);
    const dualQuats = motions.map(({ q, t: shift }) => core.dualQuatFromRotationTranslation(q, shift));
    const blended = core.dualQuatBlend(dualQuats, weights);
    const dlb = core.matrixFromQuat(blended.real);
    const dlbDefect = core.rotationDefect(dlb);
    const dlbAngle = core.axisAngleFromQuat(blended.real).angle;

    const boneMatrices = [core.matrixFromQuat(motions[0].q), core.matrixFromQuat(motions[1].q)];
    boneFrames.forEach((frame, i) => setObjectRotation(frame, boneMatrices[i % 2], frame.userData.at));
    const lengths = [0, 1, 2].map((c) => Math.hypot(...column(M, c)));
    averageAxes.forEach((arrow, c) => {
      arrow.visible = lengths[c] > VANISHED;
      if (!arrow.visible) return;
      pointArrow(arrow, column(M, c));
      arrow.scale.set(1, lengths[c] * SIZE, 1);
    });
    setObjectLinearMap(
      bodies.lbs,
      M.map((x) => x * 0.6),
      PLACES.lbs,
    );
    setObjectRotation(dlbFrame, dlb, PLACES.dlb);
    setObjectRotation(
      bodies.dlb,
      dlb.map((x) => x * 0.6),
      PLACES.dlb,
    );
    matrices.lbs.update(M);
    matrices.dlb.update(dlb);

    readout('lbs').textContent = t('matrixAverage.lbs', l, {
      det: formatNumber(average.determinant, l, 4),
      error: formatNumber(average.orthogonalityError, l, 4),
      lengths: lengths.map((x) => formatNumber(x, l, 3)).join(' ; '),
    });
    readout('dlb').textContent = t('matrixAverage.dlb', l, {
      det: formatNumber(dlbDefect.determinant, l, 4),
      error: formatError(dlbDefect.orthogonality, l),
      angle: `${formatNumber(radToDeg(dlbAngle), l, 2)}°`,
    });
    wInput.value = String(Math.round(weight * 100));
    wInput.setAttribute('aria-valuetext', String(Math.round(weight * 100)));
    if (prediction.revealed) prediction.judge(prediction.committed === answer);
    numbers.dataset.reveal = prediction.revealed ? 'shown' : 'hidden';
    numbers.dataset.values = JSON.stringify({
      angleDeg,
      w: weight,
      average: M,
      det: average.determinant,
      orthogonalityError: average.orthogonalityError,
      lengths,
      dlbQuat: blended.real,
      dlb,
      dlbDet: dlbDefect.determinant,
      dlbError: dlbDefect.orthogonality,
      dlbAngle,
      detAtHalfTurn,
      answer,
    });
    view.requestRender();
    if (prediction.revealed) done = true;
    stepGoal?.setDone(done);
    save({ angle: angleDeg, w: weight, done });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    angleInput.setLanguage(next);
    prediction.setLanguage(next);
    stepGoal?.setLanguage(next);
    for (const matrix of Object.values(matrices)) matrix.setLanguage(next);
    shell.$('[data-label="w"]').textContent = t('matrixAverage.wLabel', next);
    wInput.setAttribute('aria-label', t('matrixAverage.wSpoken', next));
    update();
  }

  setLanguage(lang);
  return { setLanguage, destroy: shell.destroy };
}
