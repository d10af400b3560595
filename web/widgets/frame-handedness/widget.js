import { Group } from 'three';
import { makeFrameAxes } from '../../scene/frame-axes.js';
import { makeArrow } from '../../scene/arrow.js';
import { makeTextSprite } from '../../scene/text-sprite.js';
import { disposeObject } from '../../scene/angle-arc.js';
import { CROSS_COLOR, CROSS_CSS } from '../../scene/colors.js';
import { formatVector } from '../../controls/format/format-vector.js';
import { formatNumber } from '../../controls/format/format.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { t } from '../../i18n/i18n.js';
import './frame-handedness.css';

const AXES = ['x', 'y', 'z'];
const UNIT = [
  [1, 0, 0],
  [0, 1, 0],
  [0, 0, 1],
];

/**
 * Right- or left-handed: the frame x, y, z with a checkbox per axis that flips it (x → −x…). The core computes the
 * flipped axes (F e_i, with F the diagonal matrix of the flips), the cross product x × y = crossMatrix(x) y, drawn
 * as the yellow arrow, and det[x y z] = (x × y) · z, whose sign says whether x × y is z (right-handed, the course's
 * frames) or −z (left-handed, a mirror image).
 *
 * Props and their defaults: props.js. Saved: { flipped: [bool, bool, bool] }.
 */
export function mount(host, { core, props, lang, save }) {
  const letters = props.axisLetters;
  const names = [...letters];
  const { flipped } = props;
  let language = lang;

  const shell = widgetShell(host, {
    name: 'frame-handedness',
    title: 'handedness.title',
    sceneLabel: 'handedness.scene',
    camera: [3.5, 2.5, 1.7],
    layout: `
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <div class="controls-readout">
      <fieldset class="flips">
        <legend></legend>
        ${AXES.map(
          (axis) => `<label class="flip axis-${axis}"><input type="checkbox" data-axis="${axis}">
            <span></span></label>`,
        ).join('')}
      </fieldset>
      <div class="readout-column" aria-live="polite">
        <p class="readout-line" data-readout="axes"></p>
        <p class="readout-line" data-readout="cross"></p>
        <p class="handedness" data-readout="handedness"></p>
        <p class="readout-note" data-readout="flips"></p>
      </div>
    </div>`,
  });
  const legend = host.querySelector('legend');
  const boxes = [...host.querySelectorAll('.flip input')];
  const out = Object.fromEntries(
    [...host.querySelectorAll('[data-readout]')].map((el) => [el.dataset.readout, el]),
  );

  const { view } = shell;
  const drawn = new Group(); // the frame and the cross product, rebuilt on each flip
  view.scene.add(drawn);

  boxes.forEach((box, i) => {
    box.checked = flipped[i];
    box.addEventListener('change', () => {
      flipped[i] = box.checked;
      update();
    });
  });

  function update() {
    const F = core.matrixFromFrameAxes(...flipped.map((f, i) => (f ? UNIT[i].map((c) => -c) : UNIT[i])));
    const axes = UNIT.map((e) => core.matApply(F, e));
    const cross = core.matApply(core.crossMatrix(axes[0]), axes[1]);
    // (x × y) · z = det[x y z]: +1 when x × y = z, −1 when x × y = −z (the axes stay orthonormal)
    const det = core.matDeterminant(core.matrixFromFrameAxes(...axes));
    const right = det > 0;

    for (const child of [...drawn.children]) {
      drawn.remove(child);
      disposeObject(child);
    }
    const arrow = makeArrow(cross, { length: 1.38, radius: 0.045, color: CROSS_COLOR, opacity: 0.55 });
    const label = makeTextSprite(`${names[0]} × ${names[1]}`, CROSS_CSS, 0.2);
    label.position.set(...cross.map((c) => c * 1.56)); // past the tip, clear of the z label
    drawn.add(makeFrameAxes({ letters, directions: axes, labelHeight: 0.26 }), arrow, label);

    const [x, y, z] = names;
    out.axes.textContent = axes.map((v, i) => `${names[i]} = ${formatVector(v, language, 0)}`).join('\n');
    out.cross.textContent = `${x} × ${y} = ${formatVector(cross, language, 0)} = ${right ? '' : '−'}${z}`;
    out.handedness.dataset.handed = right ? 'right' : 'left';
    out.handedness.textContent = t(right ? 'handedness.right' : 'handedness.left', language, {
      det: formatNumber(det, language, 0),
    });
    const count = flipped.filter(Boolean).length;
    const kept = AXES.findIndex((_, i) => !flipped[i]);
    out.flips.textContent =
      count === 2
        ? t('handedness.twoFlips', language, { axis: names[kept] })
        : t(['handedness.noFlip', 'handedness.oneFlip', '', 'handedness.threeFlips'][count], language);
    view.requestRender();
    save({ flipped: [...flipped] });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    legend.textContent = t('handedness.flipLegend', next);
    boxes.forEach((box, i) => {
      box.nextElementSibling.textContent = t('handedness.flip', next, { axis: names[i] });
    });
    update();
  }

  setLanguage(language);
  return { setLanguage, destroy: shell.destroy };
}
