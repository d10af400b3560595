import { Group } from 'three';
import { makeFrameAxes } from '../../scene/frame-axes.js';
import { makeAsymmetricBody } from '../../scene/body.js';
import { makeArrow } from '../../scene/arrow.js';
import { makeAngleArc, disposeObject } from '../../scene/angle-arc.js';
import { setObjectRotation } from '../../scene/adapter.js';
import { ACCENT } from '../../scene/colors.js';
import { AngleInput } from '../../controls/angle-input/angle-input.js';
import { MatrixView } from '../../controls/matrix-view/matrix-view.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { degToRad } from '../../controls/format/units.js';
import { renderTex } from '../../content/tex.js';
import { t } from '../../i18n/i18n.js';
import './elementary-rotations.css';

const UNIT = { x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] };
/** The axis whose tip the arc follows: the next one in the cycle x → y → z → x, which the rotation turns. */
const ARC_FROM = { x: UNIT.y, y: UNIT.z, z: UNIT.x };
const CORE_FUNCTION = { x: 'rotationX', y: 'rotationY', z: 'rotationZ' };

/**
 * The elementary rotations Rx(θ), Ry(θ), Rz(θ): a slider and the core's matrix for each, and one scene showing the
 * rotation last moved (or chosen): the turned frame and body, the rotation axis, and the angle as an arc.
 *
 * Props and their defaults: props.js. Saved: { angles: {x, y, z}, show }.
 */
export function mount(host, { core, props, lang, save }) {
  const { axes } = props;
  const angles = Object.fromEntries(axes.map((a) => [a, props.angles[a]]));
  let shown = axes.includes(props.show) ? props.show : axes[0];
  let language = lang;
  const radioName = `elementary-${Math.random().toString(36).slice(2)}`;

  const shell = widgetShell(host, {
    name: 'elementary-rotations',
    title: 'elementary.title',
    sceneLabel: 'elementary.scene',
    layout: `
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <div class="elementary-panels"></div>`,
  });
  const { view } = shell;
  const turned = new Group();
  turned.add(makeFrameAxes({ index: 1 }), makeAsymmetricBody());
  const decorations = new Group(); // the axis arrow and the arc of the rotation shown
  view.scene.add(
    makeFrameAxes({ index: 0, length: 1.25, radius: 0.012, opacity: 0.55 }),
    turned,
    decorations,
  );

  const panels = axes.map((axis) => {
    const panel = document.createElement('section');
    panel.className = 'elementary-panel';
    panel.dataset.axis = axis;
    panel.innerHTML = `
      <div class="panel-head">
        <h4 class="axis-${axis}"></h4>
        <label class="show-choice"><input type="radio" name="${radioName}" value="${axis}"> <span></span></label>
      </div>
      <div class="panel-body"></div>`;
    const input = new AngleInput({
      labelHtml: renderTex(`\\theta_${axis}`),
      labelText: `θ${axis}`,
      spoken: (l) => t('elementary.angleSpoken', l, { axis }),
      lang,
      value: angles[axis],
      name: axis,
      onChange: (degrees) => {
        angles[axis] = degrees;
        shown = axis;
        update();
      },
    });
    const matrix = new MatrixView({
      nameTex: `R_${axis}(\\theta_${axis})`,
      name: `R${axis}(θ${axis})`,
      lang,
    });
    panel.querySelector('.panel-body').append(input.element, matrix.element);
    const radio = panel.querySelector('input[type=radio]');
    radio.addEventListener('change', () => {
      shown = axis;
      update();
    });
    host.querySelector('.elementary-panels').append(panel);
    return { axis, panel, input, matrix, radio };
  });

  function update() {
    for (const { axis, matrix, radio, panel } of panels) {
      matrix.update(core[CORE_FUNCTION[axis]](degToRad(angles[axis])));
      radio.checked = axis === shown;
      panel.classList.toggle('shown', axis === shown);
    }
    const rotationBy = (angle) => core[CORE_FUNCTION[shown]](angle);
    setObjectRotation(turned, rotationBy(degToRad(angles[shown])));
    for (const child of [...decorations.children]) {
      decorations.remove(child);
      disposeObject(child);
    }
    decorations.add(
      makeArrow(UNIT[shown], { length: 1.5, radius: 0.03, color: ACCENT, opacity: 0.5 }),
      makeAngleArc(rotationBy, core.matApply, {
        from: ARC_FROM[shown],
        angle: degToRad(angles[shown]),
        label: `θ${shown}`,
      }),
    );
    view.requestRender();
    save({ angles: { ...angles }, show: shown });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    for (const { axis, panel, input, matrix } of panels) {
      panel.querySelector('h4').textContent = t('elementary.about', next, { axis });
      panel.querySelector('.show-choice span').textContent = t('elementary.show', next);
      input.setLanguage(next);
      matrix.setLanguage(next);
    }
    update();
  }

  setLanguage(language);
  return { setLanguage, destroy: shell.destroy };
}
