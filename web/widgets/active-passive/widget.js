import { Group } from 'three';
import { makeFrameAxes } from '../../scene/frame-axes.js';
import { makeArrow, pointArrow } from '../../scene/arrow.js';
import { makeTextSprite } from '../../scene/text-sprite.js';
import { disposeObject } from '../../scene/angle-arc.js';
import { setObjectRotation } from '../../scene/adapter.js';
import { ACCENT } from '../../scene/colors.js';
import { AngleInput } from '../../controls/angle-input/angle-input.js';
import { MatrixView } from '../../controls/matrix-view/matrix-view.js';
import { makeVectorInputs } from '../../controls/coordinate-input/coordinate-input.js';
import { formatVector } from '../../controls/format/format-vector.js';
import { formatNumber } from '../../controls/format/format.js';
import { degToRad, radToDeg } from '../../controls/format/units.js';
import { renderTex } from '../../content/tex.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { t } from '../../i18n/i18n.js';
import './active-passive.css';

const AXES = ['x', 'y', 'z'];
const CORE_FUNCTION = { x: 'rotationX', y: 'rotationY', z: 'rotationZ' };
const RANGE = 2;
/** the prediction's choices, in the order shown: v unchanged, R v (the active answer), −v, Rᵀ v (the right one) */
const CHOICES = ['same', 'active', 'opposite', 'passive'];
const GREY = 0x8a8f98;

/**
 * Active and passive readings of one matrix R, side by side. Left (active): frame 0 stays, the vector v turns to
 * v′ = R v. Right (passive): v stays, the frame turns by R (frame 1's axes are R's columns), and v's coordinates in the
 * turned frame are v¹ = Rᵀ v = R⁻¹ v: they turn the other way, which the core confirms (Rᵀ against the elementary
 * rotation by −θ, core.geodesicAngleMatrices). R is an elementary rotation about an axis of frame 0 (core.rotationX/Y/Z).
 *
 * Predict, then see: with `predict` (and when, for the props, v, R v, −v and Rᵀ v all differ) the widget first asks
 * for the passive coordinates among those four; frame 1 and the passive readout stay hidden and the rotation locked
 * until the student answers (graded against the core's Rᵀ v) or asks to see.
 *
 * Props and their defaults: props.js. Saved: { axis, angleDeg, vector, guess }, restored by the widget itself (props.js
 * lists none of them, so that the props stay the lesson's rotation).
 */
export function mount(host, { core, props, lang, saved, save }) {
  const letters = props.axisLetters;
  const names = (frame) => [...letters].map((l) => `${l}${'₀₁'[frame]}`);
  let axis = AXES.includes(saved?.axis) ? saved.axis : props.axis;
  let angleDeg =
    Number.isFinite(saved?.angleDeg) && Math.abs(saved.angleDeg) <= 180 ? saved.angleDeg : props.angleDeg;
  let vector = validVector(saved?.vector) ?? [...props.vector];
  let language = lang;

  // The prediction is about the props' rotation and vector (the ones the prose describes).
  const askedR = turn(props.axis, props.angleDeg);
  const choices = {
    same: [...props.vector],
    active: core.matApply(askedR, props.vector),
    opposite: core.matApply([-1, 0, 0, 0, -1, 0, 0, 0, -1], props.vector),
    passive: core.matApply(core.matTranspose(askedR), props.vector),
  };
  const distinct = CHOICES.every((a, i) =>
    CHOICES.slice(i + 1).every((b) => choices[a].some((c, k) => Math.abs(c - choices[b][k]) > 1e-6)),
  );
  const predicting = props.predict && distinct;
  let guess = predicting
    ? CHOICES.includes(saved?.guess) || saved?.guess === 'skipped'
      ? saved.guess
      : null
    : 'skipped';

  const questionId = `ap-question-${Math.random().toString(36).slice(2)}`;
  const shell = widgetShell(host, {
    name: 'active-passive',
    title: 'ap.title',
    layout: `
    <div class="ap-sides">
      <section class="ap-side" data-side="active">
        <h4 class="ap-side-title"></h4>
        <div class="scene-box"></div>
        <p class="readout-formula" data-readout="active"></p>
      </section>
      <section class="ap-side" data-side="passive">
        <h4 class="ap-side-title"></h4>
        <div class="scene-box"></div>
        <p class="readout-formula" data-readout="passive"></p>
        <p class="ap-hidden-note"></p>
      </section>
    </div>
    <p class="scene-hint"></p>
    <section class="ap-predict" ${predicting ? '' : 'hidden'}>
      <p class="ap-question" id="${questionId}"></p>
      <div class="ap-choices" role="group" aria-labelledby="${questionId}">
        ${CHOICES.map((c) => `<button type="button" class="ap-choice" data-choice="${c}"></button>`).join('')}
      </div>
      <button type="button" class="ap-skip"></button>
      <p class="ap-verdict" data-readout="verdict" aria-live="polite"></p>
    </section>
    <div class="controls-readout">
      <fieldset class="ap-rotation">
        <label class="ap-axis"><span></span><select></select></label>
        <div class="angle-slot"></div>
      </fieldset>
      <div class="readout-column"><div class="readout"></div></div>
    </div>
    <p class="readout-check" data-readout="inverse"></p>
    <fieldset class="coordinates ap-vector"><legend></legend></fieldset>`,
  });
  const sides = Object.fromEntries(
    ['active', 'passive'].map((side) => [side, shell.$(`.ap-side[data-side="${side}"]`)]),
  );
  const rotation = shell.$('.ap-rotation');
  const select = shell.$('.ap-axis select');
  const readActive = shell.$('[data-readout="active"]');
  const readPassive = shell.$('[data-readout="passive"]');
  const readInverse = shell.$('[data-readout="inverse"]');
  const hiddenNote = shell.$('.ap-hidden-note');
  const question = shell.$('.ap-question');
  const verdict = shell.$('[data-readout="verdict"]');
  const choiceButtons = shell.$$('.ap-choice');
  const skip = shell.$('.ap-skip');

  // Left: frame 0 and the vector before (grey) and after (accent). Right: frame 0 faint, frame 1, the fixed vector.
  const activeView = shell.addScene(sides.active.querySelector('.scene-box'), (l) => t('ap.activeScene', l), {
    cameraPosition: [4.1, 0.7, 2.9],
  });
  const passiveView = shell.addScene(
    sides.passive.querySelector('.scene-box'),
    (l) => t('ap.passiveScene', l),
    {
      cameraPosition: [4.1, 0.7, 2.9],
    },
  );
  const before = makeVectorArrow(GREY, 0.6, 'v');
  const after = makeVectorArrow(ACCENT, 1, 'v′');
  activeView.scene.add(makeFrameAxes({ index: 0, letters }), before.group, after.group);
  const frame1 = new Group();
  frame1.add(makeFrameAxes({ index: 1, letters }));
  const fixed = makeVectorArrow(ACCENT, 1, 'v');
  passiveView.scene.add(
    makeFrameAxes({ index: 0, letters, length: 1.25, radius: 0.012, opacity: 0.45 }),
    frame1,
    fixed.group,
  );

  const matrix = new MatrixView({ nameTex: 'R', name: 'R', lang });
  shell.$('.readout').append(matrix.element);
  const angleInput = new AngleInput({
    labelHtml: renderTex('\\theta'),
    labelText: 'θ',
    spoken: (l) => t('ap.angleSpoken', l),
    lang,
    value: angleDeg,
    name: 'theta',
    onChange: (degrees) => {
      angleDeg = degrees;
      update();
    },
  });
  shell.$('.angle-slot').append(angleInput.element);
  select.innerHTML = AXES.map((a) => `<option value="${a}"></option>`).join('');
  select.value = axis;
  select.addEventListener('change', () => {
    axis = select.value;
    update();
  });

  const vectorInputs = makeVectorInputs({
    lang,
    value: vector,
    min: -RANGE,
    max: RANGE,
    label: (i) => ({
      html: `${renderTex(`v_{${i + 1}}`)} <span class="along">(${names(0)[i]})</span>`,
      text: `v${'₁₂₃'[i]}`,
    }),
    spoken: (l, i) => t('ap.coordinateSpoken', l, { n: i + 1 }),
    name: (i) => `v-${i + 1}`,
    onChange: (next) => {
      vector = next;
      update();
    },
  });
  shell.$('.ap-vector').append(...vectorInputs.elements);

  choiceButtons.forEach((button) =>
    button.addEventListener('click', () => {
      guess = button.dataset.choice;
      update();
    }),
  );
  skip.addEventListener('click', () => {
    guess = 'skipped';
    update();
  });

  function turn(a, degrees) {
    return core[CORE_FUNCTION[a]](degToRad(degrees));
  }

  function update() {
    const revealed = guess !== null;
    const R = turn(axis, angleDeg);
    const Rt = core.matTranspose(R);
    const image = core.matApply(R, vector);
    const coordinates1 = core.matApply(Rt, vector);
    const gap = radToDeg(core.geodesicAngleMatrices(Rt, turn(axis, -angleDeg)));

    before.point(vector);
    after.point(image);
    fixed.point(vector);
    setObjectRotation(frame1, R);
    frame1.visible = revealed;
    matrix.setNameTex(`R = R_{${axis}}(\\theta)`);
    matrix.update(R);
    rotation.disabled = !revealed;

    readActive.dataset.values = JSON.stringify(image);
    readActive.textContent = t('ap.activeReadout', language, { v: formatVector(image, language) });
    readPassive.dataset.values = JSON.stringify(coordinates1);
    readPassive.textContent = t('ap.passiveReadout', language, { v: formatVector(coordinates1, language) });
    readPassive.hidden = !revealed;
    hiddenNote.hidden = revealed;
    readInverse.dataset.gap = String(gap);
    readInverse.textContent = t('ap.inverse', language, {
      inverse: `R${axis}(${formatAngle(-angleDeg, language)})`,
      gap: formatNumber(gap, language, 1),
    });
    readInverse.hidden = !revealed;

    showVerdict();
    activeView.requestRender();
    passiveView.requestRender();
    save({ axis, angleDeg, vector: [...vector], guess });
  }

  /** The prediction's question and, once answered, its verdict, graded against the core's Rᵀ v. */
  function showVerdict() {
    const show = (v) => formatVector(v, language, v.every((c) => Math.abs(c - Math.round(c)) < 1e-9) ? 0 : 3);
    question.textContent = t('ap.question', language, {
      R: `R${props.axis}(${formatAngle(props.angleDeg, language)})`,
      v: show(choices.same),
      active: show(choices.active),
      angle: formatAngle(props.angleDeg, language),
      axis: names(0)[AXES.indexOf(props.axis)],
    });
    choiceButtons.forEach((button) => {
      button.textContent = show(choices[button.dataset.choice]);
      button.disabled = guess !== null;
      button.setAttribute('aria-pressed', String(button.dataset.choice === guess));
    });
    skip.hidden = guess !== null;
    verdict.hidden = guess === null;
    if (!predicting || guess === null) {
      delete verdict.dataset.correct;
      return;
    }
    const key =
      guess === 'skipped'
        ? 'ap.skipped'
        : guess === 'passive'
          ? 'ap.right'
          : guess === 'active'
            ? 'ap.wrongActive'
            : 'ap.wrong';
    verdict.dataset.correct = String(guess === 'passive');
    verdict.dataset.values = JSON.stringify(choices.passive);
    verdict.textContent = t(key, language, {
      answer: show(choices.passive),
      guess: guess === 'skipped' ? '' : show(choices[guess]),
      angle: formatAngle(props.angleDeg, language),
    });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    sides.active.querySelector('.ap-side-title').textContent = t('ap.active', next);
    sides.passive.querySelector('.ap-side-title').textContent = t('ap.passive', next);
    select.previousElementSibling.textContent = t('ap.axis', next);
    [...select.options].forEach((option, j) => (option.textContent = names(0)[j]));
    shell.$('.ap-vector legend').textContent = t('ap.vector', next);
    skip.textContent = t('ap.skip', next);
    hiddenNote.textContent = t('ap.hidden', next);
    matrix.setLanguage(next);
    [angleInput, vectorInputs].forEach((input) => input.setLanguage(next));
    update();
  }

  setLanguage(language);
  return { setLanguage, destroy: shell.destroy };
}

/** An arrow from the origin with a label at its tip; `point(v)` sets where it points and how long it is. */
function makeVectorArrow(color, opacity, label) {
  const group = new Group();
  const sprite = makeTextSprite(label, '#2b2b33', 0.26);
  let arrow = null;
  let length = -1;
  group.add(sprite);
  return {
    group,
    point(v) {
      const norm = Math.hypot(...v);
      group.visible = norm > 1e-9;
      if (!group.visible) return;
      if (Math.abs(norm - length) > 1e-9) {
        if (arrow) {
          group.remove(arrow);
          disposeObject(arrow);
        }
        arrow = makeArrow([0, 0, 1], { length: norm, radius: 0.035, color, opacity });
        length = norm;
        group.add(arrow);
      }
      pointArrow(arrow, v);
      sprite.position.set(...v.map((c) => (c * (norm + 0.25)) / norm));
    },
  };
}

const formatAngle = (degrees, lang) => `${formatNumber(degrees, lang, Number.isInteger(degrees) ? 0 : 1)}°`;

function validVector(value) {
  return Array.isArray(value) &&
    value.length === 3 &&
    value.every((c) => Number.isFinite(c) && Math.abs(c) <= RANGE)
    ? [...value]
    : null;
}
