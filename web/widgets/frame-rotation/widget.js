import { SceneView } from '../../scene/scene-view.js';
import { makeFramePair } from '../../scene/frame-pair.js';
import { makeUnitSphere } from '../../scene/unit-sphere.js';
import { setObjectRotation } from '../../scene/adapter.js';
import {
  EULER_ANGLE_TEX,
  startingAngles,
  mountEulerAngles,
} from '../../controls/euler-angles/euler-angles-input.js';
import { MatrixView } from '../../controls/matrix-view/matrix-view.js';
import { degToRad } from '../../controls/format/units.js';
import { formatError, formatNumber } from '../../controls/format/format.js';
import { t } from '../../i18n/i18n.js';

/**
 * The frame-rotation widget: the student turns frame 1 against frame 0 (three Euler-angle sliders, or dragging the
 * body) and reads ^0R_1 live from the core. Convention (NOTES.md, "Forme en Cosinus"): the COLUMNS of ^0R_1 are
 * frame 1's axes x₁, y₁, z₁ expressed in frame 0, so ^0R_1 maps frame-1 coordinates to frame-0 coordinates.
 *
 * Props: sequence ('ZYX'), kind ('intrinsic'), angles (initial, degrees), draggable (true), axisLetters ('xyz', or
 * 'ijk' as in the lecture's i₁, j₁, k₁).
 * Saved: { angles: [deg, deg, deg] }.
 */
export function mount(host, { core, props = {}, lang, saved, save }) {
  const sequence = props.sequence ?? 'ZYX';
  const kind = props.kind ?? 'intrinsic';
  const letters = props.axisLetters ?? 'xyz';
  const axisNames = [...letters].map((letter) => `${letter}₁`);
  let angles = startingAngles(saved, props, [30, 20, 10]);
  let language = lang;

  host.classList.add('widget-frame-rotation');
  host.innerHTML = `
    <h3 class="widget-title"></h3>
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <div class="controls-readout">
      <div class="angles-box"></div>
      <div class="readout-column">
        <div class="readout"></div>
        <p class="readout-note"></p>
        <p class="readout-check" data-readout="defect"></p>
      </div>
    </div>`;
  const title = host.querySelector('.widget-title');
  const hint = host.querySelector('.scene-hint');
  const note = host.querySelector('.readout-note');
  const check = host.querySelector('.readout-check');

  const view = new SceneView(host.querySelector('.scene-box'), { label: '' });
  const { frame0, frame1, body } = makeFramePair({ letters });
  view.scene.add(makeUnitSphere(), frame0, frame1);

  const matrix = new MatrixView({
    nameTex: `{}^{0}R_{1} = R_{${sequence}}(${EULER_ANGLE_TEX})`,
    name: '⁰R₁',
    lang,
    columns: ['x', 'y', 'z'].map((axis, i) => ({ text: axisNames[i], axis })),
  });
  host.querySelector('.readout').append(matrix.element);

  const euler = mountEulerAngles(
    host.querySelector('.angles-box'),
    { sequence, kind, angles, lang },
    (next) => {
      angles = next;
      update();
    },
  );

  if (props.draggable !== false) {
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
    title.textContent = t('frameRotation.title', next);
    hint.textContent = t(props.draggable === false ? 'scene.hint' : 'scene.hintDragBody', next);
    note.textContent = t('frameRotation.matrix', next, { axes: axisNames.join(', ') });
    view.setLabel(t('scene.label', next, { what: t('frameRotation.scene', next) }));
    euler.setLanguage(next);
    matrix.setLanguage(next);
    update();
  }

  setLanguage(lang);
  return { setLanguage, destroy: () => view.dispose() };
}
