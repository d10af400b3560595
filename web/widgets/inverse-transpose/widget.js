import { makeFramePair } from '../../scene/frame-pair.js';
import { makeUnitSphere } from '../../scene/unit-sphere.js';
import { setObjectRotation } from '../../scene/adapter.js';
import { mountFrameSetting } from '../../controls/frame-turn/frame-setting.js';
import { MatrixView } from '../../controls/matrix-view/matrix-view.js';
import { formatError, formatNumber } from '../../controls/format/format.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { t } from '../../i18n/i18n.js';
import { frameAxisNames } from '../../controls/format/format-vector.js';

const AXES = ['x', 'y', 'z'];
const IDENTITY_AXES = [
  [1, 0, 0],
  [0, 1, 0],
  [0, 0, 1],
];

/**
 * The inverse is the transpose. The student turns frame 1 (elementary turns about frame 0's axes, web/controls/
 * frame-turn, or with control 'euler' three Euler angles; or dragging the body) and presses a button
 * that swaps the roles of the frames: the matrix shown becomes ¹R₀ = ⁰R₁ᵀ (core.matTranspose), whose columns are
 * frame 0's axes written in frame 1, and the scene is then drawn from frame 1 (frame 1 still, frame 0 posed by
 * ¹R₀). Below, ⁰R₁ᵀ ⁰R₁ (core.matMul) stays the identity, and the core's rotationDefect says how close.
 *
 * Props and their defaults: props.js. Saved: { angles | axis, angleDeg, kept, swapped }.
 */
export function mount(host, { core, props, lang, saved, save }) {
  const { axisLetters: letters } = props;
  const { names0, names1 } = frameAxisNames(letters);
  let { swapped } = props;
  let language = lang;

  const shell = widgetShell(host, {
    name: 'inverse-transpose',
    title: 'inverse.title',
    hint: 'scene.hintDragBody',
    sceneLabel: 'inverse.scene',
    camera: [3.2, 2.25, 1.8],
    layout: `
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <p class="swap-row"><button type="button" class="swap" aria-pressed="false"></button>
      <span class="readout-note" data-readout="roles"></span></p>
    <div class="controls-readout">
      <div class="angles-box"></div>
      <div class="readout-column">
        <div class="readout" data-readout="shown"></div>
        <p class="readout-note" data-readout="columns"></p>
      </div>
    </div>
    <div class="product">
      <div class="readout" data-readout="product"></div>
      <p class="readout-check" data-readout="defect"></p>
    </div>`,
  });
  const swap = host.querySelector('.swap');
  const roles = host.querySelector('[data-readout="roles"]');
  const columnsNote = host.querySelector('[data-readout="columns"]');
  const defectLine = host.querySelector('[data-readout="defect"]');

  const { view } = shell;
  const { frame0, frame1, body } = makeFramePair({ letters });
  view.scene.add(makeUnitSphere(), frame0, frame1);

  // Two views of the same numbers; the one not in use is hidden, so each keeps its own column headers.
  const direct = new MatrixView({
    nameTex: '{}^{0}R_{1}',
    name: '⁰R₁',
    lang,
    columns: AXES.map((axis, i) => ({ text: names1[i], axis })),
  });
  const inverse = new MatrixView({
    nameTex: '{}^{1}R_{0} = {}^{0}R_{1}^{\\,T}',
    name: '¹R₀',
    lang,
    columns: AXES.map((axis, i) => ({ text: names0[i], axis })),
  });
  direct.element.dataset.matrix = 'direct';
  inverse.element.dataset.matrix = 'inverse';
  host.querySelector('[data-readout="shown"]').append(direct.element, inverse.element);
  const product = new MatrixView({ nameTex: '{}^{0}R_{1}^{\\,T}\\,{}^{0}R_{1}', name: '⁰R₁ᵀ ⁰R₁', lang });
  product.element.dataset.matrix = 'product';
  host.querySelector('[data-readout="product"]').append(product.element);

  const frame = mountFrameSetting(host.querySelector('.angles-box'), {
    core,
    lang,
    letters,
    props,
    saved,
    onChange: () => update(),
  });
  // a sideways drag turns about the chosen axis, or moves the Euler angles
  view.enableObjectDrag([body], (dx, dy) => frame.drag(dx, dy));

  swap.addEventListener('click', () => {
    swapped = !swapped;
    update();
  });

  function update() {
    const R01 = frame.matrix();
    direct.setNameTex(frame.nameTex());
    const R10 = core.matTranspose(R01);
    const identity = core.matrixFromFrameAxes(...IDENTITY_AXES);
    // Seen from frame 0, frame 1 is turned by ⁰R₁; seen from frame 1, frame 0 is turned by ¹R₀.
    setObjectRotation(frame0, swapped ? R10 : identity);
    setObjectRotation(frame1, swapped ? identity : R01);
    direct.update(R01);
    inverse.update(R10);
    direct.element.hidden = swapped;
    inverse.element.hidden = !swapped;
    product.update(core.matMul(R10, R01));
    const defect = core.rotationDefect(R01);
    defectLine.textContent = t('inverse.defect', language, {
      orth: formatError(defect.orthogonality, language),
      det: formatNumber(defect.determinant, language, 6),
    });
    swap.setAttribute('aria-pressed', String(swapped));
    swap.textContent = t(swapped ? 'inverse.swapBack' : 'inverse.swap', language);
    roles.textContent = t(swapped ? 'inverse.seenFrom1' : 'inverse.seenFrom0', language);
    columnsNote.textContent = swapped
      ? t('inverse.columns10', language, { axes: names0.join(', ') })
      : t('inverse.columns01', language, { axes: names1.join(', ') });
    view.requestRender();
    save({ ...frame.state(), swapped });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    frame.setLanguage(next);
    for (const m of [direct, inverse, product]) m.setLanguage(next);
    update();
  }

  setLanguage(language);
  return { setLanguage, destroy: shell.destroy };
}
