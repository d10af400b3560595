import { makeFramePair } from '../../scene/frame-pair.js';
import { makeUnitSphere } from '../../scene/unit-sphere.js';
import { setObjectRotation } from '../../scene/adapter.js';
import { FrameTurn } from '../../controls/frame-turn/frame-turn.js';
import { MatrixView } from '../../controls/matrix-view/matrix-view.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { formatError, formatNumber } from '../../controls/format/format.js';
import { t } from '../../i18n/i18n.js';

const AXES = ['x', 'y', 'z'];
const DEGREES_PER_PIXEL = 0.5;

/**
 * The frame-rotation widget: the student turns frame 1 against frame 0 by elementary rotations about frame 0's axes
 * (web/controls/frame-turn) and reads ⁰R₁ live from the core. The current turn is about one axis of frame 0 (a
 * choice), by θ (a slider, or a sideways drag of the body); choosing another axis keeps the orientation reached, R′, and chains a new turn, so that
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
      <div class="turn-box"></div>
      <div class="readout-column">
        <div class="readout"></div>
        <p class="readout-note" data-readout="columns"></p>
        <p class="readout-check" data-readout="defect"></p>
      </div>
    </div>`,
  });
  const columnsNote = shell.$('[data-readout="columns"]');
  const check = shell.$('[data-readout="defect"]');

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

  const frameTurn = new FrameTurn({
    core,
    lang,
    letters,
    axis: props.axis,
    angleDeg: props.angleDeg,
    kept: saved?.kept,
    onChange: () => update(),
  });
  shell.$('.turn-box').append(frameTurn.element);

  if (draggable) {
    // A sideways drag turns about the chosen axis, as the slider does: the readout stays the core's matrix of θ.
    view.enableObjectDrag([body], (dx) => frameTurn.nudge(dx * DEGREES_PER_PIXEL));
  }

  function update() {
    const R = frameTurn.matrix();
    setObjectRotation(frame1, R);
    matrix.setNameTex(`{}^{0}R_{1} = ${frameTurn.tex()}`);
    matrix.update(R);
    const defect = core.rotationDefect(R);
    check.textContent = t('matrix.isRotation', language, {
      orth: formatError(defect.orthogonality, language),
      det: formatNumber(defect.determinant, language, 6),
    });
    view.requestRender();
    save(frameTurn.state());
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    columnsNote.textContent = t('frameRotation.matrix', next, { axes: axisNames.join(', ') });
    frameTurn.setLanguage(next);
    matrix.setLanguage(next);
    update();
  }

  setLanguage(lang);
  return { setLanguage, destroy: shell.destroy };
}
