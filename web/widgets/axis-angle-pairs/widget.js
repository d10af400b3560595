import { Group } from 'three';
import { makeFrameAxes } from '../../scene/frame-axes.js';
import { makeAsymmetricBody } from '../../scene/body.js';
import { makeGhostBody } from '../../scene/ghost.js';
import { makeArrow } from '../../scene/arrow.js';
import { makeAngleArc, disposeObject } from '../../scene/angle-arc.js';
import { ACCENT } from '../../scene/colors.js';
import { setObjectRotation } from '../../scene/adapter.js';
import { AngleInput } from '../../controls/angle-input/angle-input.js';
import { makeAxisInput } from '../../controls/axis-input/axis-input.js';
import { MatrixView } from '../../controls/matrix-view/matrix-view.js';
import { Prediction } from '../../controls/prediction/prediction.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { degToRad, radToDeg } from '../../controls/format/units.js';
import { formatNumber } from '../../controls/format/format.js';
import { renderTex } from '../../content/tex.js';
import { t } from '../../i18n/i18n.js';
import './axis-angle-pairs.css';

const SECOND = 0x6a3d9a;
/** two matrices this close (geodesic angle, radians) are the same rotation, up to rounding */
const SAME = 1e-9;

/** The second pairs the student can form, from (θ in degrees, u). */
const OPERATION_LABELS = {
  flipBoth: 'axisAnglePairs.op.flipBoth',
  flipAxis: 'axisAnglePairs.op.flipAxis',
  addTurn: 'axisAnglePairs.op.addTurn',
  subtractTurn: 'axisAnglePairs.op.subtractTurn',
};
const OPERATIONS = {
  flipBoth: (angle, axis) => [-angle, axis.map((c) => -c)],
  flipAxis: (angle, axis) => [angle, axis.map((c) => -c)],
  addTurn: (angle, axis) => [angle + 360, axis],
  subtractTurn: (angle, axis) => [angle - 360, axis],
};

/**
 * Non-uniqueness of (θ, u): the student sets R(θ, u), then forms a second pair (θ′, u′) by one of OPERATIONS and
 * first says whether it is the same rotation; then the copy turned by R(θ′, u′) appears over the body, with both
 * matrices (core.matrixFromAxisAngle) and their geodesic distance (core.geodesicAngleMatrices). θ = 0 and
 * θ = 180° are one click away, where flipping u alone also keeps the rotation.
 * Props and their defaults: props.js. Saved: { axis, angle }.
 */
export function mount(host, { core, props, lang, save }) {
  let axis = props.axis;
  let angle = props.angle;
  let language = lang;
  /** @type {keyof OPERATIONS | null} the second pair being asked about */
  let operation = null;
  /** @type {Prediction | null} */
  let prediction = null;

  const shell = widgetShell(host, {
    name: 'axis-angle-pairs',
    title: 'axisAnglePairs.title',
    sceneLabel: 'axisAnglePairs.scene',
    camera: [3.0, 2.2, 1.7],
    layout: `
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <div class="controls-readout">
      <div class="pair-inputs"></div>
      <div class="readout-column" aria-live="polite">
        <p class="readout-line" data-label="change"></p>
        <div class="pair-operations">${Object.keys(OPERATIONS)
          .map((op) => `<button type="button" data-op="${op}"></button>`)
          .join('')}</div>
        <p class="readout-line" data-label="special"></p>
        <div class="pair-special">
          <button type="button" data-preset="0"></button><button type="button" data-preset="180"></button>
        </div>
        <p class="readout-line" data-readout="pick"></p>
        <div class="prediction-box"></div>
        <div class="readout first-matrix"></div>
        <div class="revealed" data-reveal="hidden">
          <div class="readout second-matrix"></div>
          <p class="readout-line" data-readout="distance"></p>
        </div>
      </div>
    </div>`,
  });
  const revealed = shell.$('.revealed');
  const predictionBox = shell.$('.prediction-box');

  const { view } = shell;
  const body = makeAsymmetricBody();
  const copy = makeGhostBody({ color: SECOND, opacity: 0.5, wireframe: true });
  const drawn = new Group();
  view.scene.add(makeFrameAxes({ labelHeight: 0.24 }), body, copy, drawn);

  const angleInput = new AngleInput({
    labelHtml: renderTex('\\theta'),
    labelText: 'θ',
    spoken: (l) => t('axisAnglePairs.angleSpoken', l),
    lang,
    value: angle,
    min: -360,
    max: 360,
    name: 'theta',
    onChange: (degrees) => {
      angle = degrees;
      ask(null);
    },
  });
  const axisInput = makeAxisInput({
    lang,
    value: axis,
    onChange: (next) => {
      axis = next;
      ask(null);
    },
  });
  shell.$('.pair-inputs').append(axisInput.element, angleInput.element);

  const first = new MatrixView({ nameTex: 'R(\\theta, \\mathbf{u})', name: 'R(θ, u)', lang });
  const second = new MatrixView({ nameTex: "R(\\theta', \\mathbf{u}')", name: 'R(θ′, u′)', lang });
  shell.$('.first-matrix').append(first.element);
  shell.$('.second-matrix').append(second.element);

  for (const button of shell.$$('[data-op]')) button.addEventListener('click', () => ask(button.dataset.op));
  for (const button of shell.$$('[data-preset]'))
    button.addEventListener('click', () => {
      angle = Number(button.dataset.preset);
      angleInput.show(angle);
      ask(null);
    });

  const pairText = (op, lang) => t(OPERATION_LABELS[op], lang);

  /** Opens the question about `op` (null: none), hiding the second rotation until it is answered. */
  function ask(op) {
    operation = op;
    prediction?.element.remove();
    prediction = null;
    if (op) {
      prediction = new Prediction({
        lang: language,
        name: 'same-rotation',
        question: (l) => t('axisAnglePairs.question', l, { pair: pairText(op, l) }),
        choices: [
          { value: 'same', label: 'axisAnglePairs.yes' },
          { value: 'different', label: 'axisAnglePairs.no' },
        ],
        onCommit: () => update(),
        onReset: () => ask(null),
      });
      predictionBox.append(prediction.element);
    }
    for (const button of shell.$$('[data-op]'))
      button.setAttribute('aria-pressed', String(button.dataset.op === op));
    update();
  }

  function update() {
    const R = core.matrixFromAxisAngle(axis, degToRad(angle));
    setObjectRotation(body, R);
    first.update(R);
    const shown = Boolean(prediction?.revealed);
    const pick = shell.$('[data-readout="pick"]');
    pick.hidden = operation !== null;
    pick.textContent = t('axisAnglePairs.pick', language);
    revealed.dataset.reveal = shown ? 'shown' : 'hidden';
    copy.visible = shown;
    for (const child of [...drawn.children]) {
      drawn.remove(child);
      disposeObject(child);
    }
    const arc = (u, theta, color, label) =>
      makeAngleArc((phi) => core.matrixFromAxisAngle(u, phi), core.matApply, {
        from: core.matApply(core.crossMatrix(u), [0, 0, 1]).some((c) => Math.abs(c) > 1e-6)
          ? core.matApply(core.crossMatrix(u), [0, 0, 1])
          : [1, 0, 0],
        angle: theta,
        radius: 0.5,
        color,
        label,
      });
    // the axis of the first pair and its angle; the arc is drawn about u, so it shows the sense of θ
    // the unit axis as the core normalizes it: the vector part of the half-turn quaternion [cos 90°, sin 90° u]
    const unit = core.quatFromAxisAngle(axis, Math.PI).slice(1);
    drawn.add(
      makeArrow(unit, { length: 1.3, radius: 0.028, color: ACCENT }),
      arc(unit, degToRad(angle), ACCENT, 'θ'),
    );
    const values = { axis: unit, angle, matrix: R, operation };
    if (shown) {
      const [angle2, axis2] = OPERATIONS[operation](angle, axis);
      const R2 = core.matrixFromAxisAngle(axis2, degToRad(angle2));
      const unit2 = unit.map((c, i) => (axis2[i] === axis[i] ? c : -c));
      setObjectRotation(copy, R2);
      second.update(R2);
      drawn.add(
        makeArrow(unit2, { length: 1.1, radius: 0.02, color: SECOND }),
        arc(unit2, degToRad(angle2), SECOND, 'θ′'),
      );
      const distance = core.geodesicAngleMatrices(R, R2);
      const same = distance < SAME;
      prediction.judge((prediction.committed === 'same') === same);
      shell.$('[data-readout="distance"]').textContent = t('axisAnglePairs.distance', language, {
        distance: formatNumber(radToDeg(distance), language, 3),
        verdict: t(same ? 'axisAnglePairs.same' : 'axisAnglePairs.different', language),
      });
      Object.assign(values, { second: { axis: axis2, angle: angle2, matrix: R2 }, distance, same });
    }
    revealed.dataset.values = JSON.stringify(values);
    view.requestRender();
    save({ axis: [...axis], angle });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    shell.$('[data-label="change"]').textContent = t('axisAnglePairs.change', next);
    shell.$('[data-label="special"]').textContent = t('axisAnglePairs.special', next);
    for (const button of shell.$$('[data-op]')) button.textContent = pairText(button.dataset.op, next);
    shell.$('[data-preset="0"]').textContent = t('axisAnglePairs.zero', next);
    shell.$('[data-preset="180"]').textContent = t('axisAnglePairs.half', next);
    angleInput.setLanguage(next);
    axisInput.setLanguage(next);
    first.setLanguage(next);
    second.setLanguage(next);
    prediction?.setLanguage(next);
    update();
  }

  setLanguage(lang);
  return { setLanguage, destroy: shell.destroy };
}
