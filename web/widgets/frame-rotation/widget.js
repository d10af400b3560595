import { makeFramePair } from '../../scene/frame-pair.js';
import { makeUnitSphere } from '../../scene/unit-sphere.js';
import { setObjectRotation } from '../../scene/adapter.js';
import { AngleInput } from '../../controls/angle-input/angle-input.js';
import { MatrixView } from '../../controls/matrix-view/matrix-view.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { degToRad } from '../../controls/format/units.js';
import { formatError, formatNumber } from '../../controls/format/format.js';
import { renderTex } from '../../content/tex.js';
import { t } from '../../i18n/i18n.js';
import './frame-rotation.css';

const AXES = ['x', 'y', 'z'];
const CORE_FUNCTION = { x: 'rotationX', y: 'rotationY', z: 'rotationZ' };
const DEGREES_PER_PIXEL = 0.5;
const IDENTITY = [1, 0, 0, 0, 1, 0, 0, 0, 1];

/**
 * The frame-rotation widget: the student turns frame 1 against frame 0 by elementary rotations about frame 0's axes
 * and reads ⁰R₁ live from the core. The current turn is about one axis of frame 0 (a choice), by θ (a slider, or a
 * sideways drag of the body); choosing another axis keeps the orientation reached, R′, and chains a new turn, so that
 * ⁰R₁ = R_axis(θ) R′ (core.matMul: a turn about a fixed axis of frame 0 multiplies on the left). No Euler angles here:
 * they are taught in the next lesson. Convention (docs/conventions.md): the COLUMNS of ⁰R₁ are frame 1's axes
 * expressed in frame 0, so ⁰R₁ maps frame-1 coordinates to frame-0 coordinates.
 *
 * Props and their defaults: props.js. Saved: { axis, angleDeg, kept } (kept: R′, 9 numbers, restored only if the core
 * finds it a rotation).
 */
export function mount(host, { core, props, lang, saved, save }) {
  const { axisLetters: letters, draggable } = props;
  const axisNames = [...letters].map((letter) => `${letter}₁`);
  const names0 = [...letters].map((letter) => `${letter}₀`);
  let { axis, angleDeg } = props;
  let kept = validRotation(core, saved?.kept) ?? IDENTITY;
  let language = lang;

  const shell = widgetShell(host, {
    name: 'frame-rotation',
    title: 'frameRotation.title',
    hint: draggable ? 'scene.hintDragBody' : 'scene.hint',
    sceneLabel: 'frameRotation.scene',
    layout: `
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <div class="controls-readout">
      <div class="turn-box">
        <label class="turn-axis"><span></span><select></select></label>
        <div class="angle-slot"></div>
        <p class="turn-note" data-readout="chain"></p>
        <button type="button" class="turn-reset"></button>
      </div>
      <div class="readout-column">
        <div class="readout"></div>
        <p class="readout-note" data-readout="columns"></p>
        <p class="readout-check" data-readout="defect"></p>
      </div>
    </div>`,
  });
  const columnsNote = shell.$('[data-readout="columns"]');
  const chainNote = shell.$('[data-readout="chain"]');
  const check = shell.$('[data-readout="defect"]');
  const select = shell.$('.turn-axis select');
  const reset = shell.$('.turn-reset');

  const { view } = shell;
  const { frame0, frame1, body } = makeFramePair({ letters });
  view.scene.add(makeUnitSphere(), frame0, frame1);

  const matrix = new MatrixView({
    nameTex: '{}^{0}R_{1}',
    name: '⁰R₁',
    lang,
    columns: AXES.map((a, i) => ({ text: axisNames[i], axis: a })),
  });
  shell.$('.readout').append(matrix.element);

  const angleInput = new AngleInput({
    labelHtml: renderTex('\\theta'),
    labelText: 'θ',
    spoken: (l) => t('frameRotation.angleSpoken', l),
    lang,
    value: angleDeg,
    name: 'turn',
    onChange: (degrees) => {
      angleDeg = degrees;
      update();
    },
  });
  shell.$('.angle-slot').append(angleInput.element);
  select.innerHTML = AXES.map((a) => `<option value="${a}"></option>`).join('');
  select.value = axis;
  // Another axis: the turn made so far is kept (R′ ← R_axis(θ) R′) and a new one starts at 0°.
  select.addEventListener('change', () => {
    kept = core.matMul(turn(axis, angleDeg), kept);
    axis = select.value;
    angleDeg = 0;
    angleInput.show(0);
    update();
  });
  reset.addEventListener('click', () => {
    kept = IDENTITY;
    angleDeg = 0;
    angleInput.show(0);
    update();
  });

  if (draggable) {
    // A sideways drag turns about the chosen axis, as the slider does: the readout stays the core's matrix of θ.
    view.enableObjectDrag([body], (dx) => {
      angleDeg = wrap(angleDeg + dx * DEGREES_PER_PIXEL);
      angleInput.show(angleDeg);
      update();
    });
  }

  function turn(a, degrees) {
    return core[CORE_FUNCTION[a]](degToRad(degrees));
  }

  function update() {
    const R = core.matMul(turn(axis, angleDeg), kept);
    const keptSomething = core.geodesicAngleMatrices(kept, IDENTITY) > 1e-12;
    setObjectRotation(frame1, R);
    matrix.setNameTex(`{}^{0}R_{1} = R_{${axis}}(\\theta)${keptSomething ? "\\,R'" : ''}`);
    matrix.update(R);
    chainNote.textContent = t(keptSomething ? 'frameRotation.kept' : 'frameRotation.chain', language);
    const defect = core.rotationDefect(R);
    check.textContent = t('matrix.isRotation', language, {
      orth: formatError(defect.orthogonality, language),
      det: formatNumber(defect.determinant, language, 6),
    });
    view.requestRender();
    save({ axis, angleDeg, kept: [...kept] });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    columnsNote.textContent = t('frameRotation.matrix', next, { axes: axisNames.join(', ') });
    select.previousElementSibling.textContent = t('frameRotation.about', next);
    [...select.options].forEach((option, i) => (option.textContent = names0[i]));
    reset.textContent = t('frameRotation.reset', next);
    angleInput.setLanguage(next);
    matrix.setLanguage(next);
    update();
  }

  setLanguage(lang);
  return { setLanguage, destroy: shell.destroy };
}

/** A saved R′ if it is 9 finite numbers that the core finds a rotation, else null. */
function validRotation(core, value) {
  if (!Array.isArray(value) || value.length !== 9 || !value.every(Number.isFinite)) return null;
  return core.rotationDefect(value).isRotation ? [...value] : null;
}

/** degrees wrapped into [−180°, 180°), to a tenth (a drag keeps turning past a half turn) */
const wrap = (degrees) => Math.round((((((degrees + 180) % 360) + 360) % 360) - 180) * 10) / 10;
