import { Group } from 'three';
import { makeFrameAxes } from '../../scene/frame-axes.js';
import { makeAsymmetricBody } from '../../scene/body.js';
import { makeUnitSphere } from '../../scene/unit-sphere.js';
import { makePoint, makeSegment } from '../../scene/point-marker.js';
import { disposeObject } from '../../scene/angle-arc.js';
import { setObjectRotation } from '../../scene/adapter.js';
import { AngleInput } from '../../controls/angle-input/angle-input.js';
import { MatrixView } from '../../controls/matrix-view/matrix-view.js';
import { makeVectorInputs } from '../../controls/coordinate-input/coordinate-input.js';
import { formatVector } from '../../controls/format/format-vector.js';
import { formatNumber } from '../../controls/format/format.js';
import { degToRad, radToDeg } from '../../controls/format/units.js';
import { renderTex } from '../../content/tex.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { t } from '../../i18n/i18n.js';
import './chain-of-frames.css';

const AXES = ['x', 'y', 'z'];
const CORE_FUNCTION = { x: 'rotationX', y: 'rotationY', z: 'rotationZ' };
const RANGE = 3;
const DEGREES_PER_PIXEL = 0.5;
/** the six answers of the prediction: an axis of frame 0, either way */
const GUESSES = ['x', '-x', 'y', '-y', 'z', '-z'];

/**
 * A chain of three frames sharing an origin: frame 1 is frame 0 turned about one of frame 0's axes (⁰R₁), frame 2 is
 * frame 1 turned about one of frame 1's axes (¹R₂). The widget shows ⁰R₁, ¹R₂ and ⁰R₂ = ⁰R₁ ¹R₂ (core.matMul), and
 * checks the product against frame 2's axes written in frame 0 (⁰R₁ applied to each column of ¹R₂, then
 * core.matrixFromFrameAxes); the core's geodesic angle says how far the product in the wrong order, ¹R₂ ⁰R₁, is. A
 * sideways drag of frame 2's body turns it as the θ₂ slider does. A point given in frame 2 is carried down the
 * chain: p¹ = ¹R₂ p², p⁰ = ⁰R₁ p¹ (= ⁰R₂ p²).
 *
 * Predict, then see: with `predict`, and when for the props' turns k₂ lies along an axis of frame 0, the widget first
 * asks where k₂ points in frame 0; frame 2, ⁰R₂ and p⁰ stay hidden and the turns locked until the student answers
 * (graded against the core's ⁰R₂ (0, 0, 1)) or asks to see.
 *
 * Props and their defaults: props.js. Saved: { axis1, angle1Deg, axis2, angle2Deg, point2, guess }, restored by the
 * widget itself (props.js lists none of them, so that the props stay the lesson's turns).
 */
export function mount(host, { core, props, lang, saved, save }) {
  const letters = props.axisLetters;
  const names = (frame) => [...letters].map((l) => `${l}${'₀₁₂'[frame]}`);
  // The student's last turns and point come back from `saved` here, not through the props: the prediction is about
  // the lesson's turns (the props), whatever the student left the sliders at.
  let { axis1, angle1Deg, axis2, angle2Deg } = { ...props, ...restoredTurns(saved) };
  let point2 = validPoint(saved?.point2) ?? [...props.point2];
  let language = lang;

  // The prediction is about the props' turns (the ones the prose describes), before any change.
  const asked = core.matApply(
    core.matMul(turn(props.axis1, props.angle1Deg), turn(props.axis2, props.angle2Deg)),
    [0, 0, 1],
  );
  const answer = signedAxis(asked);
  const askedReversed = signedAxis(
    core.matApply(
      core.matMul(turn(props.axis2, props.angle2Deg), turn(props.axis1, props.angle1Deg)),
      [0, 0, 1],
    ),
  );
  const predicting = props.predict && answer !== null;
  /** the student's prediction: one of GUESSES, 'skipped', or null while not answered */
  let guess = predicting
    ? GUESSES.includes(saved?.guess) || saved?.guess === 'skipped'
      ? saved.guess
      : null
    : 'skipped';

  const questionId = `chain-question-${Math.random().toString(36).slice(2)}`;
  const shell = widgetShell(host, {
    name: 'chain-of-frames',
    title: 'chain.title',
    hint: 'chain.hint',
    sceneLabel: 'chain.scene',
    camera: [4.1, 2.8, 2.4],
    layout: `
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <section class="chain-predict" ${predicting ? '' : 'hidden'}>
      <p class="chain-question" id="${questionId}"></p>
      <div class="chain-guesses" role="group" aria-labelledby="${questionId}">
        ${GUESSES.map((g) => `<button type="button" class="chain-guess" data-guess="${g}"></button>`).join('')}
      </div>
      <button type="button" class="chain-skip"></button>
      <p class="chain-verdict" data-readout="verdict" aria-live="polite"></p>
    </section>
    <fieldset class="chain-turns"><legend></legend>
      ${[1, 2]
        .map(
          (frame) => `
      <div class="chain-turn" data-frame="${frame}">
        <label class="chain-axis"><span></span><select data-axis="${frame}"></select></label>
        <div class="angle-slot"></div>
      </div>`,
        )
        .join('')}
    </fieldset>
    <div class="chain-matrices"></div>
    <p class="readout-check" data-readout="check" aria-live="polite"></p>
    <fieldset class="coordinates chain-point"><legend></legend></fieldset>
    <div class="point-readout">
      <p class="readout-formula" data-readout="p1"></p>
      <p class="readout-formula" data-readout="p0"></p>
    </div>`,
  });
  const turns = shell.$('.chain-turns');
  const question = shell.$('.chain-question');
  const verdict = shell.$('[data-readout="verdict"]');
  const check = shell.$('[data-readout="check"]');
  const readP1 = shell.$('[data-readout="p1"]');
  const readP0 = shell.$('[data-readout="p0"]');
  const guessButtons = shell.$$('.chain-guess');
  const skip = shell.$('.chain-skip');

  const { view } = shell;
  const frame1 = new Group();
  frame1.add(makeFrameAxes({ index: 1, letters, length: 1.05, radius: 0.016, opacity: 0.8 }));
  const frame2 = new Group();
  const body2 = makeAsymmetricBody();
  frame2.add(makeFrameAxes({ index: 2, letters, length: 0.8 }), body2);
  const point = makePoint({ label: 'P', radius: 0.08 });
  const drawn = new Group(); // the segment from the origin to P
  view.scene.add(
    makeUnitSphere(),
    makeFrameAxes({ index: 0, letters, length: 1.3, radius: 0.014, opacity: 0.55 }),
    frame1,
    frame2,
    point,
    drawn,
  );

  const matrices = {
    R01: new MatrixView({ nameTex: '{}^{0}R_{1}', name: '⁰R₁', lang }),
    R12: new MatrixView({ nameTex: '{}^{1}R_{2}', name: '¹R₂', lang }),
    R02: new MatrixView({
      nameTex: '{}^{0}R_{2} = {}^{0}R_{1}\\,{}^{1}R_{2}',
      name: '⁰R₂',
      lang,
      columns: AXES.map((axis, i) => ({ text: names(2)[i], axis })),
    }),
  };
  const hiddenNote = document.createElement('p');
  hiddenNote.className = 'chain-hidden-note';
  shell
    .$('.chain-matrices')
    .append(matrices.R01.element, matrices.R12.element, matrices.R02.element, hiddenNote);

  const selects = [1, 2].map((frame) => shell.$(`select[data-axis="${frame}"]`));
  const angleInputs = [1, 2].map((frame) => {
    const input = new AngleInput({
      labelHtml: renderTex(`\\theta_${frame}`),
      labelText: `θ${frame}`,
      spoken: (l) => t('chain.angleSpoken', l, { frame }),
      lang,
      value: frame === 1 ? angle1Deg : angle2Deg,
      name: `theta-${frame}`,
      onChange: (degrees) => {
        if (frame === 1) angle1Deg = degrees;
        else angle2Deg = degrees;
        update();
      },
    });
    shell.$(`.chain-turn[data-frame="${frame}"] .angle-slot`).append(input.element);
    return input;
  });
  selects.forEach((select, i) => {
    select.innerHTML = AXES.map((a) => `<option value="${a}"></option>`).join('');
    select.value = i === 0 ? axis1 : axis2;
    select.addEventListener('change', () => {
      if (i === 0) axis1 = select.value;
      else axis2 = select.value;
      update();
    });
  });

  const pointInputs = makeVectorInputs({
    lang,
    value: point2,
    min: -RANGE,
    max: RANGE,
    label: (i) => ({
      html: `${renderTex(`p^{2}_{${i + 1}}`)} <span class="along">(${names(2)[i]})</span>`,
      text: `p²${'₁₂₃'[i]}`,
    }),
    spoken: (l, i) => t('chain.coordinateSpoken', l, { n: i + 1 }),
    name: (i) => `p2-${i + 1}`,
    onChange: (next) => {
      point2 = next;
      update();
    },
  });
  shell.$('.chain-point').append(...pointInputs.elements);

  // A sideways drag of frame 2's body turns frame 2 about its axis of frame 1, as the θ₂ slider does (once shown).
  view.enableObjectDrag([body2], (dx) => {
    if (guess === null) return;
    angle2Deg = wrap(angle2Deg + dx * DEGREES_PER_PIXEL);
    angleInputs[1].show(angle2Deg);
    update();
  });

  guessButtons.forEach((button) =>
    button.addEventListener('click', () => {
      guess = button.dataset.guess;
      update();
    }),
  );
  skip.addEventListener('click', () => {
    guess = 'skipped';
    update();
  });

  function turn(axis, degrees) {
    return core[CORE_FUNCTION[axis]](degToRad(degrees));
  }

  function update() {
    const revealed = guess !== null;
    const R01 = turn(axis1, angle1Deg);
    const R12 = turn(axis2, angle2Deg);
    const R02 = core.matMul(R01, R12);
    // frame 2's axes, each a column of ¹R₂ (its coordinates in frame 1) taken to frame 0 by ⁰R₁
    const axes2 = [0, 1, 2].map((c) => core.matApply(R01, [R12[c], R12[3 + c], R12[6 + c]]));
    const fromAxes = core.matrixFromFrameAxes(...axes2);
    const gap = radToDeg(core.geodesicAngleMatrices(fromAxes, R02));
    const reversed = radToDeg(core.geodesicAngleMatrices(core.matMul(R12, R01), R02));
    const p1 = core.matApply(R12, point2);
    const p0 = core.matApply(R01, p1);

    setObjectRotation(frame1, R01);
    setObjectRotation(frame2, R02);
    frame2.visible = revealed;
    matrices.R01.update(R01);
    matrices.R12.update(R12);
    matrices.R02.update(R02);
    matrices.R01.setNameTex(`{}^{0}R_{1} = R_{${axis1}}(\\theta_1)`);
    matrices.R12.setNameTex(`{}^{1}R_{2} = R_{${axis2}}(\\theta_2)`);
    matrices.R02.element.hidden = !revealed;
    hiddenNote.hidden = revealed;
    turns.disabled = !revealed;

    check.hidden = !revealed;
    check.dataset.gap = String(gap);
    check.dataset.reversed = String(reversed);
    check.textContent = t(reversed < 1e-9 ? 'chain.commute' : 'chain.check', language, {
      gap: formatNumber(gap, language, 1),
      reversed: formatNumber(reversed, language, 1),
    });

    point.position.set(...p0);
    point.visible = revealed;
    for (const child of [...drawn.children]) {
      drawn.remove(child);
      disposeObject(child);
    }
    if (revealed) drawn.add(makeSegment([0, 0, 0], p0, { color: 0x55575f, radius: 0.012, opacity: 0.7 }));
    readP1.dataset.values = JSON.stringify(p1);
    readP1.textContent = `p¹ = ¹R₂ p² = ${formatVector(p1, language)}`;
    readP0.dataset.values = JSON.stringify(p0);
    readP0.hidden = !revealed;
    readP0.textContent = `p⁰ = ⁰R₁ p¹ = ⁰R₂ p² = ${formatVector(p0, language)}`;

    showVerdict();
    view.requestRender();
    save({ axis1, angle1Deg, axis2, angle2Deg, point2: [...point2], guess });
  }

  /** The prediction's question and, once answered, its verdict, graded against the core's ⁰R₂ (0, 0, 1). */
  function showVerdict() {
    const axisName = (g) => `${g.startsWith('-') ? '−' : ''}${names(0)[AXES.indexOf(g.replace('-', ''))]}`;
    const angle = (d) => `${formatNumber(d, language, Number.isInteger(d) ? 0 : 1)}°`;
    question.textContent = t('chain.question', language, {
      angle1: angle(props.angle1Deg),
      axis1: names(0)[AXES.indexOf(props.axis1)],
      angle2: angle(props.angle2Deg),
      axis2: names(1)[AXES.indexOf(props.axis2)],
      axis: names(2)[2],
    });
    guessButtons.forEach((button) => {
      button.textContent = axisName(button.dataset.guess);
      button.disabled = guess !== null;
      button.setAttribute('aria-pressed', String(button.dataset.guess === guess));
    });
    skip.hidden = guess !== null;
    verdict.hidden = guess === null;
    if (!predicting || guess === null) {
      delete verdict.dataset.correct;
      return;
    }
    const words = {
      axis: names(2)[2],
      answer: axisName(answer),
      guess: guess === 'skipped' ? '' : axisName(guess),
    };
    const key =
      guess === 'skipped'
        ? 'chain.skipped'
        : guess === answer
          ? 'chain.right'
          : guess === askedReversed
            ? 'chain.reversed'
            : 'chain.wrong';
    verdict.dataset.correct = String(guess === answer);
    verdict.dataset.values = JSON.stringify(asked);
    verdict.textContent = t(key, language, words);
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    turns.querySelector('legend').textContent = t('chain.turns', next);
    shell.$('.chain-point legend').textContent = t('chain.point', next);
    skip.textContent = t('chain.skip', next);
    hiddenNote.textContent = t('chain.hidden', next);
    selects.forEach((select, i) => {
      select.previousElementSibling.textContent = t(i === 0 ? 'chain.axis1' : 'chain.axis2', next);
      [...select.options].forEach((option, j) => (option.textContent = names(i)[j]));
    });
    Object.values(matrices).forEach((m) => m.setLanguage(next));
    [...angleInputs, pointInputs].forEach((input) => input.setLanguage(next));
    update();
  }

  setLanguage(language);
  return { setLanguage, destroy: shell.destroy };
}

/** degrees wrapped into [−180°, 180°), to a tenth (a drag keeps turning past a half turn) */
const wrap = (degrees) => Math.round((((((degrees + 180) % 360) + 360) % 360) - 180) * 10) / 10;

/** The turns of `saved` that are valid (an axis x, y or z; an angle in [−180°, 180°]). */
function restoredTurns(saved) {
  const turns = {};
  for (const key of ['axis1', 'axis2']) if (AXES.includes(saved?.[key])) turns[key] = saved[key];
  for (const key of ['angle1Deg', 'angle2Deg']) {
    const value = saved?.[key];
    if (Number.isFinite(value) && Math.abs(value) <= 180) turns[key] = value;
  }
  return turns;
}

function validPoint(value) {
  return Array.isArray(value) &&
    value.length === 3 &&
    value.every((c) => Number.isFinite(c) && Math.abs(c) <= RANGE)
    ? [...value]
    : null;
}

/** 'x', '-x', … when v lies along an axis (the core's numbers, to rounding), else null. */
function signedAxis(v) {
  const i = v.findIndex((c) => Math.abs(Math.abs(c) - 1) < 1e-9);
  if (i < 0) return null;
  return `${v[i] < 0 ? '-' : ''}${AXES[i]}`;
}
