import { makeFramePair } from '../../scene/frame-pair.js';
import { setObjectRotation } from '../../scene/adapter.js';
import { AngleInput } from '../../controls/angle-input/angle-input.js';
import { MatrixView } from '../../controls/matrix-view/matrix-view.js';
import { formatError } from '../../controls/format/format.js';
import { degToRad } from '../../controls/format/units.js';
import { renderTex } from '../../content/tex.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { t } from '../../i18n/i18n.js';

/** The three controls, in the order the prose moves them: roll Ψ about x, pitch Θ about y, yaw Φ about z. */
const CONTROLS = [
  { name: 'roll', tex: '\\Psi', text: 'Ψ', axis: 'x', key: 'rpy.roll' },
  { name: 'pitch', tex: '\\Theta', text: 'Θ', axis: 'y', key: 'rpy.pitch' },
  { name: 'yaw', tex: '\\Phi', text: 'Φ', axis: 'z', key: 'rpy.yaw' },
];

/**
 * Roll, pitch, yaw as in the lecture: R_xyz(Φ, Θ, Ψ) = Rz(Φ) Ry(Θ) Rx(Ψ), roll Ψ about x, pitch Θ about y, yaw Φ
 * about z, on the aeroplane-like body (nose +x, left wing +y, fin +z). The matrix is the core's extrinsic XYZ
 * (Ψ, Θ, Φ); the readout checks, with the core, that intrinsic ZYX (Φ, Θ, Ψ) is the same matrix. Its first column
 * is the nose (marked): rolling does not move it.
 *
 * Props and their defaults: props.js. Saved: { angles: [roll, pitch, yaw] }.
 */
export function mount(host, { core, props, lang, save }) {
  const { angles } = props;
  let language = lang;

  const shell = widgetShell(host, {
    name: 'roll-pitch-yaw',
    title: 'rpy.title',
    sceneLabel: 'rpy.scene',
    camera: [2.6, 2.4, 1.5],
    layout: `
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <div class="controls-readout">
      <fieldset class="angles"><legend></legend></fieldset>
      <div class="readout-column">
        <div class="readout"></div>
        <p class="readout-note" data-readout="nose"></p>
        <p class="readout-check" data-readout="same"></p>
      </div>
    </div>`,
  });
  const noseNote = host.querySelector('[data-readout=nose]');
  const same = host.querySelector('[data-readout=same]');

  const { view } = shell;
  const { frame0, frame1: plane } = makeFramePair();
  view.scene.add(frame0, plane);

  const inputs = CONTROLS.map(
    (control, i) =>
      new AngleInput({
        labelHtml: '',
        lang,
        value: angles[i],
        name: control.name,
        onChange: (degrees) => {
          angles[i] = degrees;
          update();
        },
      }),
  );
  host.querySelector('fieldset').append(...inputs.map((input) => input.element));
  const matrix = new MatrixView({
    nameTex: 'R = R_z(\\Phi)\\,R_y(\\Theta)\\,R_x(\\Psi)',
    name: 'R',
    lang,
    columns: ['x', 'y', 'z'].map((axis) => ({ text: `${axis}₁`, axis })),
  });
  host.querySelector('.readout').append(matrix.element);
  for (const cell of matrix.cells) cell.classList.toggle('nose-column', cell.dataset.c === '0');

  function update() {
    const [roll, pitch, yaw] = angles.map(degToRad);
    const R = core.matrixFromEuler('XYZ', 'extrinsic', [roll, pitch, yaw]);
    const intrinsic = core.matrixFromEuler('ZYX', 'intrinsic', [yaw, pitch, roll]);
    setObjectRotation(plane, R);
    matrix.update(R);
    same.textContent = t('rpy.same', language, {
      error: formatError(core.geodesicAngleMatrices(R, intrinsic), language),
    });
    view.requestRender();
    save({ angles: [...angles] });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    host.querySelector('legend').textContent = t('rpy.legend', next);
    noseNote.textContent = t('rpy.nose', next);
    const headers = matrix.element.querySelectorAll('thead th');
    ['rpy.noseAxis', 'rpy.wingAxis', 'rpy.upAxis'].forEach((key, i) => {
      headers[i].textContent = t(key, next);
    });
    CONTROLS.forEach((control, i) => {
      const about = t('rpy.about', next, {
        axis: `<span class="axis-${control.axis}">${control.axis}</span>`,
      });
      inputs[i].setLabel(
        `${t(control.key, next)} ${renderTex(control.tex)} — ${about}`,
        `${t(control.key, next)} ${control.text} — ${t('rpy.about', next, { axis: control.axis })}`,
      );
      inputs[i].setLanguage(next);
    });
    matrix.setLanguage(next);
    update();
  }

  setLanguage(lang);
  return { setLanguage, destroy: shell.destroy };
}
