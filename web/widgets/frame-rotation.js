import { SceneView } from '../scene/scene-view.js';
import { makeFrameAxes } from '../scene/frame-axes.js';
import { makeAsymmetricBody } from '../scene/body.js';
import { makeUnitSphere } from '../scene/unit-sphere.js';
import { setObjectRotation } from '../scene/adapter.js';
import { AngleInput } from '../ui/angle-input.js';
import { MatrixView } from '../ui/matrix-view.js';
import { degToRad } from '../ui/units.js';
import { formatError, formatNumber } from '../ui/format.js';
import { renderTex } from '../content/markdown.js';
import { t } from '../i18n/i18n.js';
import { Group } from 'three';

/** Degrees of turn per pixel dragged on the body. */
const DEGREES_PER_PIXEL = 0.5;
const GREEK = ['\\alpha', '\\beta', '\\gamma'];
const GREEK_TEXT = ['α', 'β', 'γ'];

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
  let angles = validAngles(saved?.angles) ?? validAngles(props.angles) ?? [30, 20, 10];
  let language = lang;

  host.classList.add('widget-frame-rotation');
  host.innerHTML = `
    <h3 class="widget-title"></h3>
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <div class="controls-readout">
      <fieldset class="angles"><legend></legend></fieldset>
      <div class="readout-column">
        <div class="readout"></div>
        <p class="readout-note"></p>
        <p class="readout-check" data-readout="defect"></p>
      </div>
    </div>`;
  const title = host.querySelector('.widget-title');
  const legend = host.querySelector('legend');
  const hint = host.querySelector('.scene-hint');
  const note = host.querySelector('.readout-note');
  const check = host.querySelector('.readout-check');

  const view = new SceneView(host.querySelector('.scene-box'), { label: '' });
  const frame0 = makeFrameAxes({ index: 0, length: 1.25, radius: 0.012, opacity: 0.55, letters });
  const frame1 = new Group();
  const body = makeAsymmetricBody();
  frame1.add(makeFrameAxes({ index: 1, letters }), body);
  view.scene.add(makeUnitSphere(), frame0, frame1);

  const matrix = new MatrixView({
    nameTex: `{}^{0}R_{1} = R_{${sequence}}(${GREEK.join(',')})`,
    name: '⁰R₁',
    lang,
    columns: ['x', 'y', 'z'].map((axis, i) => ({ text: axisNames[i], axis })),
  });
  host.querySelector('.readout').append(matrix.element);

  const inputs = angles.map(
    (value, i) =>
      new AngleInput({
        labelHtml: '',
        lang,
        value,
        name: `angle-${i + 1}`,
        onChange: (degrees) => {
          angles[i] = degrees;
          update();
        },
      }),
  );
  host.querySelector('fieldset').append(...inputs.map((input) => input.element));

  if (props.draggable !== false) {
    // Sideways drags turn about the first axis of the sequence, up/down drags about the second: the body moves
    // through the same three angles as the sliders, so the readout stays the core's matrix of those angles.
    view.enableObjectDrag([body], (dx, dy) => {
      angles = [
        wrap(angles[0] + dx * DEGREES_PER_PIXEL),
        clamp(angles[1] + dy * DEGREES_PER_PIXEL),
        angles[2],
      ];
      angles.forEach((value, i) => inputs[i].show(value));
      update();
    });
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
    legend.textContent = t('frameRotation.angles', next, { seq: sequence, kind: t(`euler.${kind}`, next) });
    hint.textContent = t(props.draggable === false ? 'scene.hint' : 'scene.hintDragBody', next);
    note.textContent = t('frameRotation.matrix', next, { axes: axisNames.join(', ') });
    view.setLabel(t('scene.label', next, { what: t('frameRotation.scene', next) }));
    inputs.forEach((input, i) => {
      input.setLabel(...angleLabel(sequence, kind, i, next));
      input.setLanguage(next);
    });
    matrix.setLanguage(next);
    update();
  }

  setLanguage(lang);
  return { setLanguage, destroy: () => view.dispose() };
}

/**
 * The label of the i-th angle: its Greek letter and the axis it turns about. Intrinsic angles turn about the moving
 * axes, marked with primes (z, y′, x″); extrinsic ones about the fixed axes of frame 0.
 */
function angleLabel(sequence, kind, i, lang) {
  const letter = sequence[i].toLowerCase();
  const axisTex = kind === 'intrinsic' ? `${letter}${"'".repeat(i)}` : `${letter}_0`;
  const axisText = kind === 'intrinsic' ? `${letter}${['', '′', '″'][i]}` : `${letter}₀`;
  const html = `${renderTex(GREEK[i])} — ${t('euler.angle', lang, { n: i + 1, axis: renderTex(axisTex) })}`;
  const text = `${GREEK_TEXT[i]} — ${t('euler.angle', lang, { n: i + 1, axis: axisText })}`;
  return [html, text];
}

function validAngles(value) {
  return Array.isArray(value) &&
    value.length === 3 &&
    value.every((a) => Number.isFinite(a) && Math.abs(a) <= 180)
    ? [...value]
    : null;
}

/** degrees folded into [-180, 180] */
const wrap = (degrees) => tenth(((((degrees + 180) % 360) + 360) % 360) - 180);
/** degrees kept in [-180, 180] (the middle angle is not wrapped, so a drag stops at its end) */
const clamp = (degrees) => tenth(Math.max(-180, Math.min(180, degrees)));
const tenth = (degrees) => Math.round(degrees * 10) / 10;
