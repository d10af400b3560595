import { Group } from 'three';
import { makeFrameAxes } from '../../scene/frame-axes.js';
import { makeArrow } from '../../scene/arrow.js';
import { makeSegment } from '../../scene/point-marker.js';
import { makeTextSprite } from '../../scene/text-sprite.js';
import { disposeObject } from '../../scene/angle-arc.js';
import { AngleInput } from '../../controls/angle-input/angle-input.js';
import { makeAxisInput } from '../../controls/axis-input/axis-input.js';
import { makeVectorInputs } from '../../controls/coordinate-input/coordinate-input.js';
import { MatrixView } from '../../controls/matrix-view/matrix-view.js';
import { Prediction } from '../../controls/prediction/prediction.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { degToRad } from '../../controls/format/units.js';
import { formatError } from '../../controls/format/format.js';
import { formatVector } from '../../controls/format/format-vector.js';
import { renderTex } from '../../content/tex.js';
import { t } from '../../i18n/i18n.js';
import './rodrigues-matrix.css';

/** the matrices shown, in the order of the formula, each with its name; `hidden` until the student has guessed */
const MATRICES = [
  { key: 'cross', tex: 'U', name: 'U' },
  { key: 'crossSquared', tex: 'U^2', name: 'U²' },
  { key: 'sinTerm', tex: '\\sin\\theta\\,U', name: 'sin θ U' },
  { key: 'cosTerm', tex: '(1 - \\cos\\theta)\\,U^2', name: '(1 − cos θ) U²' },
  {
    key: 'matrix',
    tex: 'I + \\sin\\theta\\,U + (1 - \\cos\\theta)\\,U^2',
    name: 'I + sin θ U + (1 − cos θ) U²',
    hidden: true,
  },
  { key: 'core', tex: 'R(\\theta, \\mathbf{u})\\ \\text{(core)}', name: 'R(θ, u)', hidden: true },
];
const TERM_COLORS = { v: 0x2b2b33, sin: 0x00796b, cos: 0xe08a00, image: 0xc2185b };
const ANSWERS = ['sin', 'cos', 'none'];
const RANGE = 2;

const maxAbs = (m) => Math.max(...m.map(Math.abs));
const plus = (a, b) => a.map((c, i) => c + b[i]);

/**
 * Rodrigues' formula term by term: core.rodriguesTerms gives U, U², sin θ U, (1 − cos θ) U² and their sum with I,
 * compared with core.matrixFromAxisAngle; each term applied to a vector v (core.matApply) is drawn head to tail from
 * v to R v. Checks: Uᵀ = −U, U² = uuᵀ − I, U v = u × v (core.rodriguesParts). The student first guesses which term
 * vanishes at 180°; the sum, the core's matrix and R v show after that.
 * Props and their defaults: props.js. Saved: { axis, angle, vector }.
 */
export function mount(host, { core, props, lang, save }) {
  let axis = props.axis;
  let angle = props.angle;
  let v = props.vector;
  let language = lang;

  const shell = widgetShell(host, {
    name: 'rodrigues-matrix',
    title: 'rodriguesMatrix.title',
    sceneLabel: 'rodriguesMatrix.scene',
    camera: [3.0, 2.3, 1.9],
    layout: `
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <div class="controls-readout">
      <div class="matrix-inputs">
        <fieldset class="coordinates"><legend></legend></fieldset>
      </div>
      <div class="readout-column" aria-live="polite">
        <div class="prediction-box"></div>
        <button type="button" class="show-half-turn" data-reveal="hidden"></button>
      </div>
    </div>
    <div class="term-matrices"></div>
    <section class="term-effects">
      <p class="readout-line" data-label="on-vector"></p>
      <ul class="effects"><li data-effect="identity"></li><li data-effect="sin"></li><li data-effect="cos"></li>
        <li data-effect="image" data-reveal="hidden"></li></ul>
      <p class="readout-line" data-readout="identities"></p>
      <p class="readout-line" data-readout="compare" data-reveal="hidden"></p>
    </section>`,
  });
  const readout = (name) => shell.$(`[data-readout="${name}"]`);
  const effect = (name) => shell.$(`[data-effect="${name}"]`);

  const { view } = shell;
  const drawn = new Group();
  view.scene.add(makeFrameAxes({ labelHeight: 0.18, opacity: 0.45, length: 0.6, radius: 0.012 }), drawn);

  const axisInput = makeAxisInput({
    lang,
    value: axis,
    onChange: (next) => {
      axis = next;
      update();
    },
  });
  const angleInput = new AngleInput({
    labelHtml: renderTex('\\theta'),
    labelText: 'θ',
    spoken: (l) => t('rodriguesMatrix.angleSpoken', l),
    lang,
    value: angle,
    name: 'theta',
    onChange: (degrees) => {
      angle = degrees;
      update();
    },
  });
  const vectorInputs = makeVectorInputs({
    lang,
    value: v,
    min: -RANGE,
    max: RANGE,
    label: (i) => ({ html: renderTex(`v_${'xyz'[i]}`), text: `v${'xyz'[i]}` }),
    spoken: (l, i) => t('rodriguesMatrix.coordinateSpoken', l, { component: 'xyz'[i] }),
    name: (i) => `v-${'xyz'[i]}`,
    onChange: (next) => {
      v = next;
      update();
    },
  });
  shell.$('.coordinates').append(...vectorInputs.elements);
  shell.$('.matrix-inputs').prepend(axisInput.element, angleInput.element);

  const views = MATRICES.map((m) => {
    const matrixView = new MatrixView({ nameTex: m.tex, name: m.name, lang });
    matrixView.element.dataset.matrix = m.key;
    if (m.hidden) matrixView.element.dataset.reveal = 'hidden';
    shell.$('.term-matrices').append(matrixView.element);
    return matrixView;
  });

  const prediction = new Prediction({
    lang,
    name: 'vanishing-term',
    question: 'rodriguesMatrix.question',
    choices: ANSWERS.map((value) => ({
      value,
      label:
        value === 'none' ? 'rodriguesMatrix.none' : () => (value === 'sin' ? 'sin θ U' : '(1 − cos θ) U²'),
    })),
    onCommit: () => update(),
    onReset: () => update(),
  });
  shell.$('.prediction-box').append(prediction.element);
  shell.$('.show-half-turn').addEventListener('click', () => {
    angle = 180;
    angleInput.show(angle);
    update();
  });

  function update() {
    const theta = degToRad(angle);
    const terms = core.rodriguesTerms(axis, theta);
    const R = core.matrixFromAxisAngle(axis, theta);
    // the unit axis as the core normalizes it: the vector part of the half-turn quaternion [0, u]
    const u = core.quatFromAxisAngle(axis, Math.PI).slice(1);
    const matrices = { ...terms, core: R };
    views.forEach((matrixView, i) => matrixView.update(matrices[MATRICES[i].key]));

    const sinV = core.matApply(terms.sinTerm, v);
    const cosV = core.matApply(terms.cosTerm, v);
    const image = core.matApply(R, v);
    const shown = prediction.revealed;
    if (shown) prediction.judge(prediction.committed === 'sin');
    for (const element of shell.$$('[data-reveal]')) {
      if (element.closest('.prediction')) continue;
      element.dataset.reveal = shown ? 'shown' : 'hidden';
    }

    effect('identity').textContent = `I v = ${formatVector(v, language)}`;
    effect('sin').textContent = `sin θ U v = ${formatVector(sinV, language)}`;
    effect('cos').textContent = `(1 − cos θ) U² v = ${formatVector(cosV, language)}`;
    effect('image').textContent = `R v = ${formatVector(image, language)}`;

    const transposed = core.matTranspose(terms.cross);
    const outer = [0, 1, 2].flatMap((r) => [0, 1, 2].map((c) => u[r] * u[c] - (r === c ? 1 : 0)));
    const crossV = core.rodriguesParts(axis, theta, v).turned;
    const checks = {
      antisymmetric: maxAbs(transposed.map((c, i) => c + terms.cross[i])),
      square: maxAbs(terms.crossSquared.map((c, i) => c - outer[i])),
      cross: maxAbs(core.matApply(terms.cross, v).map((c, i) => c - crossV[i])),
      compare: maxAbs(terms.matrix.map((c, i) => c - R[i])),
    };
    readout('identities').textContent = t('rodriguesMatrix.identities', language, {
      antisymmetric: formatError(checks.antisymmetric, language),
      square: formatError(checks.square, language),
      cross: formatError(checks.cross, language),
    });
    readout('compare').textContent = t('rodriguesMatrix.compare', language, {
      error: formatError(checks.compare, language),
    });

    for (const child of [...drawn.children]) {
      drawn.remove(child);
      disposeObject(child);
    }
    drawn.add(
      makeSegment(
        u.map((c) => -1.6 * c),
        u.map((c) => 1.6 * c),
        { color: 0x9aa0a6, radius: 0.01 },
      ),
    );
    const axisLabel = makeTextSprite('u', '#55575f', 0.2);
    axisLabel.position.set(...u.map((c) => 1.75 * c));
    drawn.add(axisLabel);
    const arrow = (from, vector, color) => {
      const length = Math.hypot(...vector);
      if (length < 1e-6) return;
      const a = makeArrow(vector, { length, radius: 0.022, color });
      a.position.set(...from);
      drawn.add(a);
    };
    arrow([0, 0, 0], v, TERM_COLORS.v);
    arrow(v, sinV, TERM_COLORS.sin);
    arrow(plus(v, sinV), cosV, TERM_COLORS.cos);
    if (shown) arrow([0, 0, 0], image, TERM_COLORS.image);
    view.requestRender();

    shell.$('.term-matrices').dataset.values = JSON.stringify({
      ...matrices,
      axis: u,
      angle,
      vector: v,
      sinV,
      cosV,
      image,
      checks,
    });
    save({ axis: [...axis], angle, vector: [...v] });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    shell.$('.coordinates legend').textContent = t('rodriguesMatrix.vector', next);
    shell.$('[data-label="on-vector"]').textContent = t('rodriguesMatrix.onVector', next);
    shell.$('.show-half-turn').textContent = t('rodriguesMatrix.show180', next);
    axisInput.setLanguage(next);
    angleInput.setLanguage(next);
    vectorInputs.setLanguage(next);
    views.forEach((matrixView) => matrixView.setLanguage(next));
    prediction.setLanguage(next);
    update();
  }

  setLanguage(lang);
  return { setLanguage, destroy: shell.destroy };
}
