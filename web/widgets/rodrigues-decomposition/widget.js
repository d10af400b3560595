import { Group, Plane, Vector3 } from 'three';
import { makeFrameAxes } from '../../scene/frame-axes.js';
import { makeArrow } from '../../scene/arrow.js';
import { makePoint, makeSegment } from '../../scene/point-marker.js';
import { makeOrbit } from '../../scene/orbit.js';
import { makeTextSprite } from '../../scene/text-sprite.js';
import { disposeObject } from '../../scene/angle-arc.js';
import { ACCENT } from '../../scene/colors.js';
import { AngleInput } from '../../controls/angle-input/angle-input.js';
import { makeAxisInput } from '../../controls/axis-input/axis-input.js';
import { makeVectorInputs, snapCoordinate } from '../../controls/coordinate-input/coordinate-input.js';
import { Prediction } from '../../controls/prediction/prediction.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { degToRad } from '../../controls/format/units.js';
import { formatNumber } from '../../controls/format/format.js';
import { formatVector } from '../../controls/format/format-vector.js';
import { renderTex } from '../../content/tex.js';
import { t } from '../../i18n/i18n.js';
import './rodrigues-decomposition.css';

const RANGE = 2;
/** each piece: its colour, its label in the scene */
const PIECES = {
  v: { color: 0x2b2b33, css: '#2b2b33', label: 'v' },
  along: { color: ACCENT, css: '#a35f00', label: 'Pv' },
  across: { color: 0x1f5fd6, css: '#1f5fd6', label: '(I−P)v' },
  turned: { color: 0x00796b, css: '#00796b', label: 'u×v' },
  turnedAcross: { color: 0x6a3d9a, css: '#6a3d9a', label: '' },
  image: { color: 0xc2185b, css: '#c2185b', label: 'Rv' },
};
/** the derivation of the slide "Rodrigues (interprétation)", each line with the pieces it speaks of */
const LINES = [
  {
    id: 'split',
    tex: '\\mathbf{v} = P\\mathbf{v} + (I - P)\\,\\mathbf{v}',
    lights: ['v', 'along', 'across'],
  },
  {
    id: 'along',
    tex: 'P\\mathbf{v} = \\mathbf{u}\\,(\\mathbf{u}^T\\mathbf{v})',
    lights: ['along'],
    value: 'along',
  },
  { id: 'fixed', tex: 'R\\,P\\mathbf{v} = P\\mathbf{v}', lights: ['along'], hidden: true },
  {
    id: 'turned',
    tex: 'Q\\mathbf{v} = \\mathbf{u} \\times \\mathbf{v} = \\mathbf{u} \\times (I - P)\\,\\mathbf{v}',
    lights: ['across', 'turned'],
    value: 'turned',
  },
  {
    id: 'plane',
    tex: 'R\\,(I - P)\\,\\mathbf{v} = \\cos\\theta\\,(I - P)\\,\\mathbf{v} + \\sin\\theta\\,\\mathbf{u} \\times \\mathbf{v}',
    lights: ['across', 'turned', 'turnedAcross'],
    value: 'turnedAcross',
    hidden: true,
  },
  {
    id: 'image',
    tex: 'R\\mathbf{v} = P\\mathbf{v} + \\cos\\theta\\,(I - P)\\,\\mathbf{v} + \\sin\\theta\\,\\mathbf{u} \\times \\mathbf{v}',
    lights: ['along', 'turnedAcross', 'image'],
    value: 'image',
    hidden: true,
  },
];
const CHOICE_LABELS = {
  along: 'decomposition.choice.along',
  across: 'decomposition.choice.across',
  turned: 'decomposition.choice.turned',
  none: 'decomposition.choice.none',
};
const CHOICES = Object.keys(CHOICE_LABELS);
const scratchHit = new Vector3();
const horizontal = new Plane(new Vector3(0, 0, 1), 0);

const norm = (v) => Math.hypot(v[0], v[1], v[2]);

/**
 * The decomposition behind Rodrigues' formula. v (typed or dragged by its tip) splits, by core.rodriguesParts, into
 * P v = u(uᵀv) on the axis, (I − P)v across it and u × v, that rest turned by 90°; R(I − P)v (the core's matrix
 * applied to (I − P)v) and R v complete it. Each line of the derivation, hovered or focused, lights the vectors it
 * speaks of. The student first says which piece stays put; the image, the circle of v's tip and the last lines
 * appear after that.
 * Props and their defaults: props.js. Saved: { axis, vector, angle }.
 */
export function mount(host, { core, props, lang, save }) {
  let axis = props.axis;
  let v = props.vector;
  let angle = props.angle;
  let language = lang;
  /** @type {string[] | null} the pieces the hovered or focused line speaks of */
  let lit = null;

  const shell = widgetShell(host, {
    name: 'rodrigues-decomposition',
    title: 'decomposition.title',
    hint: 'decomposition.hint',
    sceneLabel: 'decomposition.scene',
    camera: [3.0, 2.4, 1.9],
    layout: `
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <div class="controls-readout">
      <div class="decomposition-inputs">
        <fieldset class="coordinates"><legend></legend></fieldset>
      </div>
      <div class="readout-column">
        <div class="prediction-box"></div>
      </div>
    </div>
    <section class="derivation-box" aria-live="polite">
      <p class="readout-line derivation-title"></p>
      <ol class="derivation">${LINES.map(
        (line) => `<li data-line="${line.id}" tabindex="0"${line.hidden ? ' data-reveal="hidden"' : ''}>
          <span class="derivation-tex"></span> <span class="derivation-value"></span></li>`,
      ).join('')}</ol>
      <p class="readout-line" data-readout="lengths"></p>
    </section>`,
  });
  const readout = (name) => shell.$(`[data-readout="${name}"]`);
  const derivation = shell.$('.derivation');

  const { view } = shell;
  const tip = makePoint({ radius: 0.07 });
  const drawn = new Group();
  // short, pale axes: v and its pieces (about unit length) stay visible beyond them
  view.scene.add(makeFrameAxes({ labelHeight: 0.18, opacity: 0.45, length: 0.6, radius: 0.012 }), tip, drawn);

  const axisInput = makeAxisInput({
    lang,
    value: axis,
    onChange: (next) => {
      axis = next;
      update();
    },
  });
  const vectorInputs = makeVectorInputs({
    lang,
    value: v,
    min: -RANGE,
    max: RANGE,
    label: (i) => ({ html: renderTex(`v_${'xyz'[i]}`), text: `v${'xyz'[i]}` }),
    spoken: (l, i) => t('decomposition.coordinateSpoken', l, { component: 'xyz'[i] }),
    name: (i) => `v-${'xyz'[i]}`,
    onChange: (next) => {
      v = next;
      update();
    },
  });
  shell.$('.coordinates').append(...vectorInputs.elements);
  const angleInput = new AngleInput({
    labelHtml: renderTex('\\theta'),
    labelText: 'θ',
    spoken: (l) => t('decomposition.angleSpoken', l),
    lang,
    value: angle,
    name: 'theta',
    onChange: (degrees) => {
      angle = degrees;
      update();
    },
  });
  shell.$('.decomposition-inputs').prepend(axisInput.element);
  shell.$('.decomposition-inputs').append(angleInput.element);

  const prediction = new Prediction({
    lang,
    name: 'fixed-part',
    question: 'decomposition.question',
    choices: CHOICES.map((value) => ({ value, label: CHOICE_LABELS[value] })),
    onCommit: () => update(),
    onReset: () => update(),
  });
  shell.$('.prediction-box').append(prediction.element);

  for (const item of derivation.querySelectorAll('li')) {
    const line = LINES.find((l) => l.id === item.dataset.line);
    const light = () => {
      lit = line.lights;
      item.classList.add('is-lit');
      draw();
    };
    const unlight = () => {
      lit = null;
      item.classList.remove('is-lit');
      draw();
    };
    item.addEventListener('pointerenter', light);
    item.addEventListener('focus', light);
    item.addEventListener('pointerleave', unlight);
    item.addEventListener('blur', unlight);
  }

  // dragging the tip of v: the pointer's ray meets the horizontal plane through it (Shift: lifts it)
  view.enableObjectDrag([tip], (dx, dy, event) => {
    let next;
    if (event.shiftKey) next = [v[0], v[1], v[2] - dy * 0.01];
    else {
      horizontal.constant = -v[2];
      if (!view.pointerRay(event).ray.intersectPlane(horizontal, scratchHit)) return;
      next = [scratchHit.x, scratchHit.y, v[2]];
    }
    v = next.map((c) => snapCoordinate(c, -RANGE, RANGE));
    vectorInputs.show(v);
    update();
  });

  /** the pieces, all from the core */
  let pieces = null;

  function compute() {
    const theta = degToRad(angle);
    const parts = core.rodriguesParts(axis, theta, v);
    const R = core.matrixFromAxisAngle(axis, theta);
    // the unit axis as the core normalizes it: the vector part of the half-turn quaternion [0, u]
    const u = core.quatFromAxisAngle(axis, Math.PI).slice(1);
    pieces = { u, v, R, ...parts, turnedAcross: core.matApply(R, parts.across) };
  }

  function draw() {
    for (const child of [...drawn.children]) {
      drawn.remove(child);
      disposeObject(child);
    }
    const { u, along } = pieces;
    const shown = prediction.revealed;
    const opacity = (key) => (lit === null || lit.includes(key) ? 1 : 0.18);
    const arrow = (key, from, vector, radius = 0.022) => {
      const length = norm(vector);
      if (length < 1e-6) return;
      const piece = PIECES[key];
      const a = makeArrow(vector, { length, radius, color: piece.color, opacity: opacity(key) });
      a.position.set(...from);
      drawn.add(a);
      if (piece.label && opacity(key) === 1) {
        const label = makeTextSprite(piece.label, piece.css, 0.16);
        label.position.set(...from.map((c, i) => c + vector[i] * 0.6 + 0.08));
        drawn.add(label);
      }
    };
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
    arrow('v', [0, 0, 0], pieces.v, 0.026);
    arrow('along', [0, 0, 0], along, 0.03);
    arrow('across', along, pieces.across);
    arrow('turned', along, pieces.turned);
    if (shown) {
      arrow('turnedAcross', along, pieces.turnedAcross);
      arrow('image', [0, 0, 0], pieces.image, 0.026);
      drawn.add(
        makeOrbit((phi) => core.matrixFromAxisAngle(axis, phi), core.matApply, pieces.v, {
          color: 0x6a3d9a,
          opacity: 0.4,
        }),
      );
    }
    view.requestRender();
  }

  function update() {
    compute();
    tip.position.set(...v);
    const shown = prediction.revealed;
    if (shown) prediction.judge(prediction.committed === 'along');
    for (const item of derivation.querySelectorAll('li')) {
      const line = LINES.find((l) => l.id === item.dataset.line);
      if (line.hidden) item.dataset.reveal = shown ? 'shown' : 'hidden';
      item.querySelector('.derivation-value').textContent = line.value
        ? `= ${formatVector(pieces[line.value], language)}`
        : '';
    }
    readout('lengths').textContent = t('decomposition.lengths', language, {
      across: formatNumber(norm(pieces.across), language),
      turned: formatNumber(norm(pieces.turned), language),
    });
    derivation.dataset.values = JSON.stringify({ ...pieces, angle, revealed: shown });
    draw();
    save({ axis: [...axis], vector: [...v], angle });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    shell.$('.coordinates legend').textContent = t('decomposition.vector', next);
    shell.$('.derivation-title').textContent = t('decomposition.derivation', next);
    for (const item of derivation.querySelectorAll('li')) {
      const line = LINES.find((l) => l.id === item.dataset.line);
      item.querySelector('.derivation-tex').innerHTML = renderTex(line.tex);
    }
    axisInput.setLanguage(next);
    vectorInputs.setLanguage(next);
    angleInput.setLanguage(next);
    prediction.setLanguage(next);
    update();
  }

  setLanguage(lang);
  return { setLanguage, destroy: shell.destroy };
}
