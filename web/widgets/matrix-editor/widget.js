import { BoxGeometry, EdgesGeometry, Group, LineBasicMaterial, LineSegments } from 'three';
import { makeFrameAxes } from '../../scene/frame-axes.js';
import { makeAsymmetricBody } from '../../scene/body.js';
import { setObjectLinearMap } from '../../scene/adapter.js';
import { MatrixInput } from '../../controls/matrix-input/matrix-input.js';
import { formatVector } from '../../controls/format/format-vector.js';
import { formatError, formatNumber } from '../../controls/format/format.js';
import { radToDeg } from '../../controls/format/units.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { t } from '../../i18n/i18n.js';
import './matrix-editor.css';

/** The matrices the lesson asks the student to try (row-major, as typed). */
const PRESETS = {
  identity: [1, 0, 0, 0, 1, 0, 0, 0, 1],
  rotation: [0, 0, 1, 1, 0, 0, 0, 1, 0], // step 2's frame: 120° about (1, 1, 1)
  reflection: [1, 0, 0, 0, 1, 0, 0, 0, -1],
  shear: [1, 0.5, 0, 0, 1, 0, 0, 0, 1],
  scaling: [2, 0, 0, 0, 2, 0, 0, 0, 2],
};
/** within this, a defect or a determinant counts as exact (the core's default tolerance for rotationDefect) */
const TOLERANCE = 1e-6;

/**
 * What makes a matrix a rotation: the student types a 3×3 matrix M (or picks a preset: rotation, reflection, shear,
 * scaling) and the core says whether it is a rotation (rotationDefect: ‖MᵀM − I‖_F and det M), how far off, and for
 * a rotation its angle and axis; "nearest rotation" replaces M by core.nearestRotation(M). The scene draws what M
 * does: frame 0 faint, and the frame, a unit cube and the body mapped by M itself (adapter.setObjectLinearMap),
 * so a mirror, a shear or a scaling shows as it is.
 *
 * Props and their defaults: props.js. Saved: { matrix }.
 */
export function mount(host, { core, props, lang, save }) {
  let M = props.matrix;
  let language = lang;

  const shell = widgetShell(host, {
    name: 'matrix-editor',
    title: 'editor.title',
    sceneLabel: 'editor.scene',
    camera: [3.6, 2.5, 2.1],
    layout: `
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <div class="controls-readout">
      <div class="editor-column">
        <p class="editor-label" data-label="grid"></p>
        <div class="editor-slot"></div>
        <div class="presets" role="group">
          ${Object.keys(PRESETS)
            .map((name) => `<button type="button" data-preset="${name}"></button>`)
            .join('')}
          <button type="button" data-action="nearest"></button>
        </div>
        <p class="editor-message" data-readout="action" aria-live="polite"></p>
      </div>
      <div class="readout-column" aria-live="polite">
        <p class="verdict" data-readout="verdict"></p>
        <p class="readout-line" data-readout="orthogonality"></p>
        <p class="readout-line" data-readout="determinant"></p>
        <p class="readout-note" data-readout="explain"></p>
      </div>
    </div>`,
  });
  const gridLabel = host.querySelector('[data-label="grid"]');
  const presetButtons = [...host.querySelectorAll('[data-preset]')];
  const nearest = host.querySelector('[data-action="nearest"]');
  const out = Object.fromEntries(
    [...host.querySelectorAll('[data-readout]')].map((el) => [el.dataset.readout, el]),
  );
  let actionKey = '';

  const { view } = shell;
  const mapped = new Group(); // everything M acts on
  const cube = new LineSegments(
    new EdgesGeometry(new BoxGeometry(1, 1, 1).translate(0.5, 0.5, 0.5)),
    new LineBasicMaterial({ color: 0x6b6f7a }),
  );
  mapped.add(makeFrameAxes({ index: '′', labelHeight: 0.26 }), cube, makeAsymmetricBody());
  view.scene.add(makeFrameAxes({ index: 0, length: 1.25, radius: 0.01, opacity: 0.45 }), mapped);

  const input = new MatrixInput({
    lang,
    value: M,
    name: 'M',
    onChange: (next) => {
      M = next;
      actionKey = '';
      update();
    },
  });
  host.querySelector('.editor-slot').append(input.element);

  presetButtons.forEach((button) =>
    button.addEventListener('click', () => {
      M = [...PRESETS[button.dataset.preset]];
      input.show(M);
      actionKey = '';
      update();
    }),
  );
  nearest.addEventListener('click', () => {
    try {
      M = core.nearestRotation(M);
      input.show(M);
      actionKey = 'editor.nearestDone';
    } catch {
      // a singular matrix has no unique nearest rotation: say so, keep the matrix
      actionKey = 'editor.nearestSingular';
    }
    update();
  });

  function update() {
    const defect = core.rotationDefect(M, TOLERANCE);
    const det = defect.determinant;
    const orthogonal = defect.orthogonality <= TOLERANCE;
    const kind = defect.isRotation
      ? 'rotation'
      : Math.abs(det) <= TOLERANCE
        ? 'singular'
        : orthogonal
          ? 'reflection'
          : 'other';
    setObjectLinearMap(mapped, M);
    out.verdict.dataset.kind = kind;
    out.verdict.dataset.isRotation = String(defect.isRotation);
    out.verdict.textContent = t(
      {
        rotation: 'editor.isRotation',
        reflection: 'editor.isReflection',
        singular: 'editor.isSingular',
        other: 'editor.isOther',
      }[kind],
      language,
    );
    out.orthogonality.dataset.value = String(defect.orthogonality);
    out.orthogonality.textContent = t('editor.orthogonality', language, {
      value: formatDefect(defect.orthogonality, language),
    });
    out.determinant.dataset.value = String(det);
    out.determinant.textContent = t('editor.determinant', language, {
      value: formatNumber(det, language, 4),
    });
    if (kind === 'rotation') {
      const { axis, angle } = core.axisAngleFromMatrix(M);
      out.explain.textContent = t('editor.axisAngle', language, {
        angle: formatNumber(radToDeg(angle), language, 1),
        axis: formatVector(axis, language),
      });
    } else {
      out.explain.textContent = t(
        { reflection: 'editor.whyReflection', singular: 'editor.whySingular', other: 'editor.whyOther' }[
          kind
        ],
        language,
      );
    }
    out.action.textContent = actionKey ? t(actionKey, language) : '';
    view.requestRender();
    save({ matrix: [...M] });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    gridLabel.textContent = t('editor.grid', next);
    host.querySelector('.presets').setAttribute('aria-label', t('editor.presets', next));
    const presetText = {
      identity: t('editor.presetIdentity', next),
      rotation: t('editor.presetRotation', next),
      reflection: t('editor.presetReflection', next),
      shear: t('editor.presetShear', next),
      scaling: t('editor.presetScaling', next),
    };
    presetButtons.forEach((button) => (button.textContent = presetText[button.dataset.preset]));
    nearest.textContent = t('editor.nearest', next);
    input.setLanguage(next);
    update();
  }

  setLanguage(language);
  return { setLanguage, destroy: shell.destroy };
}

/** A defect as a readout prints it: small ones in scientific notation, the others with three decimals. */
function formatDefect(value, lang) {
  return value < 1e-3 ? formatError(value, lang) : formatNumber(value, lang);
}
