import { makeFramePair } from '../../scene/frame-pair.js';
import { makeUnitSphere } from '../../scene/unit-sphere.js';
import { setObjectRotation } from '../../scene/adapter.js';
import { EULER_ANGLE_TEX, mountEulerAngles } from '../../controls/euler-angle-input/euler-angle-input.js';
import { MatrixView } from '../../controls/matrix-view/matrix-view.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { degToRad } from '../../controls/format/units.js';
import { formatError, formatNumber } from '../../controls/format/format.js';
import { t } from '../../i18n/i18n.js';

/**
 * The frame-rotation widget: the student turns frame 1 against frame 0 (three Euler-angle sliders, or dragging the
 * body) and reads ^0R_1 live from the core. Convention (NOTES.md, "Forme en Cosinus"): the COLUMNS of ^0R_1 are
 * frame 1's axes x₁, y₁, z₁ expressed in frame 0, so ^0R_1 maps frame-1 coordinates to frame-0 coordinates.
 * Props and their defaults: props.js. Saved: { angles: [deg, deg, deg] }.
 */
export function mount(host, { core, props, lang, save }) {
  const { sequence, kind, axisLetters: letters, draggable } = props;
  const axisNames = [...letters].map((letter) => `${letter}₁`);
  let angles = props.angles;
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
      <div class="angles-box"></div>
      <div class="readout-column">
        <div class="readout"></div>
        <p class="readout-note"></p>
        <p class="readout-check" data-readout="defect"></p>
      </div>
    </div>`,
  });
  const note = shell.$('.readout-note');
  const check = shell.$('.readout-check');

  const { view } = shell;
  const { frame0, frame1, body } = makeFramePair({ letters });
  view.scene.add(makeUnitSphere(), frame0, frame1);

  const matrix = new MatrixView({
    nameTex: `{}^{0}R_{1} = R_{${sequence}}(${EULER_ANGLE_TEX})`,
    name: '⁰R₁',
    lang,
    columns: ['x', 'y', 'z'].map((axis, i) => ({ text: axisNames[i], axis })),
  });
  shell.$('.readout').append(matrix.element);

  const euler = mountEulerAngles(shell.$('.angles-box'), { sequence, kind, angles, lang }, (next) => {
    angles = next;
    update();
  });

  if (draggable) {
    // Sideways drags turn about the first axis of the sequence, up/down drags about the second: the body moves
    // through the same three angles as the sliders, so the readout stays the core's matrix of those angles.
    view.enableObjectDrag([body], (dx, dy) => euler.dragBy(dx, dy));
  }

  function update() {
    const R = core.matrixFromEuler(sequence, kind, angles.map(degToRad));
    setObjectRotation(frame1, R);
    matrix.update(R);
    const defect = core.rotationDefect(R);
    check.textContent = t('matrix.isRotation', language, {
      orth: formatError(defect.orthogonality, language),
      det: formatNumber(defect.determinant, language, 6),
    });
    view.requestRender();
    save({ angles: [...angles] });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    note.textContent = t('frameRotation.matrix', next, { axes: axisNames.join(', ') });
    euler.setLanguage(next);
    matrix.setLanguage(next);
    update();
  }

  setLanguage(lang);
  return { setLanguage, destroy: shell.destroy };
}
