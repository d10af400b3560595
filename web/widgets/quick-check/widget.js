import { makeFrameAxes } from '../../scene/frame-axes.js';
import { makeArrow } from '../../scene/arrow.js';
import { makeUnitSphere } from '../../scene/unit-sphere.js';
import { ACCENT } from '../../scene/colors.js';
import { setObjectLinearMap } from '../../scene/adapter.js';
import { MatrixView } from '../../controls/matrix-view/matrix-view.js';
import { Prediction } from '../../controls/prediction/prediction.js';
import { StepGoal } from '../../controls/step-goal/step-goal.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { formatError, formatNumber } from '../../controls/format/format.js';
import { formatVector } from '../../controls/format/format-vector.js';
import { degToRad } from '../../controls/format/units.js';
import { t } from '../../i18n/i18n.js';
import './quick-check.css';

const AXES = ['x', 'y', 'z'];
const UNIT = { x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] };
const ELEMENTARY = { x: 'rotationX', y: 'rotationY', z: 'rotationZ' };
/** the six answers of an 'image' question: ± each axis of frame 0 */
const SIGNED_AXES = AXES.flatMap((axis) => [`+${axis}`, `-${axis}`]);
/** an image closer than this to a signed axis is on it (exact products of 90° turns land within 1e-15) */
const ON_AXIS = 1e-9;
/** the tolerance of core.rotationDefect, as the matrix editor uses it */
const ROTATION_TOLERANCE = 1e-6;

const signedVector = (value) => UNIT[value[1]].map((c) => (value[0] === '-' ? -c : c));
const distance = (a, b) => Math.max(...a.map((c, i) => Math.abs(c - b[i])));

/**
 * A quick check that comes before (or with) a step's widget: the student answers first, then sees the answer, judged
 * by the core, and the step's one-sentence goal (web/controls/step-goal) turns "done".
 *   ask 'image': R is the product of elementary rotations about frame 0's axes (core.rotationX/Y/Z, core.matMul), in
 *     the order written; where does the unit vector go under R (or Rᵀ, core.matTranspose)? The six answers are ± the
 *     axes of frame 0; the core's R e (core.matApply) says which one is right. Once answered, R, the image and the
 *     frame moved by R appear.
 *   ask 'is-rotation': is the matrix M a rotation? core.rotationDefect says; then det M, ‖MᵀM − I‖ and what M does
 *     to the axes appear.
 * Props and their defaults: props.js. Saved: { answer, done }.
 */
export function mount(host, { core, props, lang, saved, save }) {
  const { ask, factors, vector, transpose, matrix, axisLetters, goal } = props;
  const letter = (axis) => axisLetters[AXES.indexOf(axis)];
  let language = lang;
  let done = saved?.done === true;

  const shell = widgetShell(host, {
    name: 'quick-check',
    title: 'quick.title',
    hint: 'quick.hint',
    sceneLabel: ask === 'image' ? 'quick.scene' : 'quick.sceneMatrix',
    camera: [3.3, 2.4, 2.1],
    layout: `
    <div class="goal-box"></div>
    <div class="quick-body">
      <div class="scene-box"></div>
      <div class="quick-column">
        <div class="question-matrix"></div>
        <p class="readout-error" role="alert" hidden></p>
        <div class="prediction-box"></div>
        <div class="revealed" data-reveal="hidden" aria-live="polite">
          <div class="revealed-matrix"></div>
          <p class="readout-line" data-readout="result"></p>
        </div>
      </div>
    </div>
    <p class="scene-hint"></p>`,
  });
  const revealed = shell.$('.revealed');
  const result = shell.$('[data-readout="result"]');
  const error = shell.$('.readout-error');

  // R and what the question asks, from the core once
  const R =
    ask === 'image'
      ? factors
          .map(({ axis, angleDeg }) => core[ELEMENTARY[axis]](degToRad(angleDeg)))
          .reduce((product, next) => core.matMul(product, next))
      : matrix;
  const asked = ask === 'image' && transpose ? core.matTranspose(R) : R;
  const image = ask === 'image' ? core.matApply(asked, UNIT[vector]) : null;
  const defect = ask === 'is-rotation' ? core.rotationDefect(matrix, ROTATION_TOLERANCE) : null;
  const answer =
    ask === 'image'
      ? SIGNED_AXES.find((value) => distance(image, signedVector(value)) < ON_AXIS)
      : defect.isRotation
        ? 'yes'
        : 'no';

  /** the names of the question's pieces in `lang`: the vector followed (i₀), the product (Rz(90°) Rx(90°)) */
  const vectorName = () => `${letter(vector)}₀`;
  const productName = (lang) => {
    const product = factors
      .map(
        ({ axis, angleDeg }) =>
          `R${axis}(${formatNumber(angleDeg, lang, Number.isInteger(angleDeg) ? 0 : 1)}°)`,
      )
      .join(' ');
    if (!transpose) return product;
    return factors.length > 1 ? `(${product})ᵀ` : `${product}ᵀ`;
  };
  const signedName = (value) => `${value[0] === '-' ? '−' : ''}${letter(value[1])}₀`;

  const choices =
    ask === 'image'
      ? SIGNED_AXES.map((value) => ({ value, label: () => signedName(value) }))
      : [
          { value: 'yes', label: 'quick.yes' },
          { value: 'no', label: 'quick.no' },
        ];
  const prediction = new Prediction({
    lang,
    name: ask,
    question:
      ask === 'image'
        ? (l) => t('quick.image', l, { v: vectorName(), R: productName(l) })
        : 'quick.isRotation',
    choices,
    onCommit: () => update(),
    onReset: () => update(),
  });
  shell.$('.prediction-box').append(prediction.element);

  const goalLine = goal ? new StepGoal({ lang, text: goal }) : null;
  if (goalLine) shell.$('.goal-box').append(goalLine.element);
  else shell.$('.goal-box').remove();

  const revealedMatrix = new MatrixView({ nameTex: '', name: 'R', lang });
  shell.$('.revealed-matrix').append(revealedMatrix.element);
  const questionMatrix = ask === 'is-rotation' ? new MatrixView({ nameTex: 'M', name: 'M', lang }) : null;
  if (questionMatrix) {
    questionMatrix.update(matrix);
    shell.$('.question-matrix').append(questionMatrix.element);
    shell.$('.revealed-matrix').remove();
  } else shell.$('.question-matrix').remove();

  // the scene: frame 0 faint and the vector followed (accent); once answered, the moved frame and the image (accent)
  const { view } = shell;
  // (a product of quarter turns lands the moved axes on frame 0's: frame 0 is drawn shorter, so both read)
  const fixed = makeFrameAxes({
    index: 0,
    letters: axisLetters,
    length: 0.75,
    opacity: 0.45,
    labelHeight: 0.24,
  });
  // frame 0 moved by the matrix: frame 1 when the matrix is ⁰R₁ (its columns are frame 1's axes)
  const moved = makeFrameAxes({ index: 1, letters: axisLetters, length: 1.35, labelHeight: 0.26 });
  setObjectLinearMap(moved, asked);
  const followed =
    ask === 'image' ? makeArrow(UNIT[vector], { length: 0.9, radius: 0.045, color: ACCENT }) : null;
  const followedImage =
    ask === 'image' && image ? makeArrow(image, { length: 1.35, radius: 0.045, color: ACCENT }) : null;
  // the unit sphere, where the tips of unit axes live: the scene reads (and draws) before the answer too
  view.scene.add(makeUnitSphere(), fixed, moved, ...[followed, followedImage].filter(Boolean));

  if (ask === 'image' && !answer) {
    // a lesson's mistake, said plainly: no answer among the six would be right
    error.hidden = false;
    prediction.element.hidden = true;
  }

  const picked = saved?.answer;
  if (typeof picked === 'string' && choices.some((c) => c.value === picked)) prediction.commit(picked);

  function update() {
    const shown = prediction.revealed;
    revealed.dataset.reveal = shown ? 'shown' : 'hidden';
    moved.visible = shown;
    if (followedImage) followedImage.visible = shown;
    if (shown) {
      prediction.judge(prediction.committed === answer);
      done = true;
    }
    goalLine?.setDone(done);
    revealed.dataset.values = JSON.stringify({
      matrix: asked,
      image,
      answer,
      ...(defect ? { determinant: defect.determinant, orthogonality: defect.orthogonality } : {}),
    });
    render();
    view.requestRender();
    save({ answer: prediction.committed, done });
  }

  function render() {
    if (ask === 'image') {
      const name = productName(language);
      revealedMatrix.setNameTex(
        factors
          .map(({ axis, angleDeg }) => `R_${axis}(${formatNumber(angleDeg, language, 0)}°)`)
          .join('\\,')
          .replace(/^(.*)$/, transpose ? (factors.length > 1 ? '($1)^T' : '$1^T') : '$1'),
      );
      revealedMatrix.setLanguage(language);
      revealedMatrix.update(asked);
      const params = { R: name, v: vectorName(), image: formatVector(image, language) };
      if (answer)
        result.textContent = t('quick.imageResult', language, { ...params, name: signedName(answer) });
      error.textContent = t('quick.offAxis', language, params);
    } else {
      questionMatrix.setLanguage(language);
      result.textContent = t(
        defect.isRotation ? 'quick.rotationResult' : 'quick.notRotationResult',
        language,
        {
          det: formatNumber(defect.determinant, language),
          defect: formatError(defect.orthogonality, language),
        },
      );
    }
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    prediction.setLanguage(next);
    goalLine?.setLanguage(next);
    render();
  }

  shell.setLanguage(language);
  update();
  return { setLanguage, destroy: shell.destroy };
}
