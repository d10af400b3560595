import { Group } from 'three';
import { makeFrameAxes } from '../../scene/frame-axes.js';
import { makeAsymmetricBody } from '../../scene/body.js';
import { makeTextSprite } from '../../scene/text-sprite.js';
import { setObjectRotation } from '../../scene/adapter.js';
import { AngleInput } from '../../controls/angle-input/angle-input.js';
import { MatrixView } from '../../controls/matrix-view/matrix-view.js';
import { formatVector } from '../../controls/format/format-vector.js';
import { formatNumber } from '../../controls/format/format.js';
import { degToRad, radToDeg } from '../../controls/format/units.js';
import { renderTex } from '../../content/tex.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { t } from '../../i18n/i18n.js';
import './order-matters.css';

const AXES = ['X', 'Y', 'Z'];
const CORE_FUNCTION = { X: 'rotationX', Y: 'rotationY', Z: 'rotationZ' };
/** where the two objects stand, apart along the screen's horizontal for the default camera (drawing only) */
const PLACES = [
  [0.95, -1.45, 0],
  [-0.95, 1.45, 0],
];

/**
 * Order matters: two copies of the same object side by side, one turned by R_first R_second and the other by
 * R_second R_first (both by the same angle), with both matrices from core.matMul and where each sends i₀. With
 * column vectors the right factor acts first, so the left object is turned about `second` first. A stage control
 * shows the object before, after the first rotation applied and after both; the core's geodesic angle says how far
 * apart the two results are.
 *
 * Props and their defaults: props.js. Saved: { first, second, angle, stage }.
 */
export function mount(host, { core, props, lang, saved, save }) {
  let { first, second, angleDeg: angle } = props;
  let stage = [0, 1, 2].includes(saved?.stage) ? saved.stage : 2;
  let language = lang;
  const radioName = `order-${Math.random().toString(36).slice(2)}`;

  const shell = widgetShell(host, {
    name: 'order-matters',
    title: 'order.title',
    sceneLabel: 'order.scene',
    camera: [3.9, 2.45, 2.2],
    layout: `
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <div class="order-controls">
      <label class="axis-choice"><span data-label="first"></span>
        <select data-choice="first">${AXES.map((a) => `<option value="${a}">${a.toLowerCase()}</option>`).join('')}</select></label>
      <label class="axis-choice"><span data-label="second"></span>
        <select data-choice="second">${AXES.map((a) => `<option value="${a}">${a.toLowerCase()}</option>`).join('')}</select></label>
      <div class="angle-slot"></div>
      <fieldset class="stages"><legend></legend>
        ${[0, 1, 2]
          .map((n) => `<label><input type="radio" name="${radioName}" value="${n}"> <span></span></label>`)
          .join('')}
      </fieldset>
    </div>
    <div class="order-results">
      <div class="order-result" data-side="left"><div class="readout"></div><p class="readout-line" data-readout="image"></p></div>
      <div class="order-result" data-side="right"><div class="readout"></div><p class="readout-line" data-readout="image"></p></div>
    </div>
    <p class="readout-check" data-readout="difference" aria-live="polite"></p>`,
  });
  const selects = {
    first: host.querySelector('[data-choice="first"]'),
    second: host.querySelector('[data-choice="second"]'),
  };
  const stageRadios = [...host.querySelectorAll('.stages input')];
  const difference = host.querySelector('[data-readout="difference"]');
  const sides = [...host.querySelectorAll('.order-result')];

  const { view } = shell;
  const objects = PLACES.map((place) => {
    const fixed = makeFrameAxes({ length: 1.1, radius: 0.01, opacity: 0.4, labels: false });
    fixed.position.set(...place);
    const turned = new Group();
    turned.add(makeFrameAxes({ letters: 'ijk', labelHeight: 0.24 }), makeAsymmetricBody());
    const caption = { sprite: null, place };
    view.scene.add(fixed, turned);
    return { turned, caption };
  });

  const matrices = [0, 1].map(() => new MatrixView({ nameTex: '', name: '', lang }));
  matrices.forEach((m, i) => sides[i].querySelector('.readout').append(m.element));

  const angleInput = new AngleInput({
    labelHtml: renderTex('\\theta'),
    labelText: 'θ',
    spoken: (l) => t('order.angleSpoken', l),
    lang,
    value: angle,
    name: 'theta',
    onChange: (degrees) => {
      angle = degrees;
      update();
    },
  });
  host.querySelector('.angle-slot').append(angleInput.element);

  for (const [key, select] of Object.entries(selects)) {
    select.value = key === 'first' ? first : second;
    select.addEventListener('change', () => {
      if (key === 'first') first = select.value;
      else second = select.value;
      update();
    });
  }
  stageRadios.forEach((radio) => {
    radio.checked = Number(radio.value) === stage;
    radio.addEventListener('change', () => {
      stage = Number(radio.value);
      update();
    });
  });

  /** The products shown: [R_first R_second, R_second R_first] and the stage's partial products. */
  function update() {
    const rotation = (axis) => core[CORE_FUNCTION[axis]](degToRad(angle));
    const A = rotation(first);
    const B = rotation(second);
    const products = [core.matMul(A, B), core.matMul(B, A)];
    // after one rotation: the right factor of each product, which acts first
    const identity = core.matrixFromFrameAxes([1, 0, 0], [0, 1, 0], [0, 0, 1]);
    const partial = [B, A];
    const shown = stage === 2 ? products : stage === 1 ? partial : [identity, identity];
    const names = [
      [first, second],
      [second, first],
    ];
    objects.forEach(({ turned, caption }, i) => {
      setObjectRotation(turned, shown[i], caption.place);
      if (caption.sprite) {
        view.scene.remove(caption.sprite);
        caption.sprite.material.map.dispose();
        caption.sprite.material.dispose();
      }
      caption.sprite = makeTextSprite(`R${sub(names[i][0])}·R${sub(names[i][1])}`, '#1d1d22', 0.3);
      caption.sprite.position.set(caption.place[0], caption.place[1], 1.55);
      view.scene.add(caption.sprite);
    });
    products.forEach((m, i) => {
      const [l, r] = names[i];
      const tex = `R_${l.toLowerCase()}(${formatNumber(angle, language, Number.isInteger(angle) ? 0 : 1)}°)\\,R_${r.toLowerCase()}(${formatNumber(angle, language, Number.isInteger(angle) ? 0 : 1)}°)`;
      matrices[i].name = `R${l.toLowerCase()} R${r.toLowerCase()}`;
      matrices[i].setNameTex(tex);
      matrices[i].setLanguage(language);
      matrices[i].update(m);
      const image = core.matApply(m, [1, 0, 0]);
      const line = sides[i].querySelector('[data-readout="image"]');
      line.dataset.values = JSON.stringify(image);
      line.textContent = t('order.image', language, {
        first: r.toLowerCase(),
        then: l.toLowerCase(),
        image: formatVector(image, language),
      });
    });
    const apart = radToDeg(core.geodesicAngleMatrices(products[0], products[1]));
    difference.dataset.degrees = String(apart);
    difference.textContent =
      apart < 1e-9
        ? t('order.same', language)
        : t('order.apart', language, { angle: formatNumber(apart, language, apart < 1 ? 4 : 1) });
    view.requestRender();
    save({ first, second, angle, stage });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    host.querySelector('[data-label="first"]').textContent = t('order.first', next);
    host.querySelector('[data-label="second"]').textContent = t('order.second', next);
    host.querySelector('.stages legend').textContent = t('order.stage', next);
    const stageText = [t('order.stage0', next), t('order.stage1', next), t('order.stage2', next)];
    stageRadios.forEach((radio, i) => (radio.nextElementSibling.textContent = stageText[i]));
    angleInput.setLanguage(next);
    update();
  }

  setLanguage(language);
  return { setLanguage, destroy: shell.destroy };
}

const sub = (axis) => ({ X: 'x', Y: 'y', Z: 'z' })[axis];
