import { makeFramePair } from '../../scene/frame-pair.js';
import { makeUnitSphere } from '../../scene/unit-sphere.js';
import { setObjectRotation } from '../../scene/adapter.js';
import { MatrixView } from '../../controls/matrix-view/matrix-view.js';
import {
  mountEulerAngles,
  PHI_THETA_PSI,
  SequencePicker,
  productTex,
} from '../../controls/euler-angle-input/euler-angle-input.js';
import { degToRad } from '../../controls/format/units.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { t } from '../../i18n/i18n.js';

/**
 * The Euler explorer: any of the 12 sequences, intrinsic or extrinsic, three angles (sliders and fields, degrees),
 * the object turned by the core's matrixFromEuler and that matrix. The column and the row of the matrix that do not
 * depend on an angle are marked (intrinsic ABC: column C does not move with c, row A not with a), as the lesson's
 * prose asks the student to notice.
 *
 * Props and their defaults: props.js. Saved: { sequence, kind, angles }.
 */
export function mount(host, { core, props, lang, save }) {
  let { sequence, kind, angles } = props;
  let language = lang;

  const shell = widgetShell(host, {
    name: 'euler-explorer',
    title: 'explorer.title',
    sceneLabel: 'explorer.scene',
    layout: `
    <div class="picker-slot"></div>
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <div class="controls-readout">
      <div class="angles-slot"></div>
      <div class="readout-column">
        <div class="readout"></div>
        <p class="readout-note" data-readout="independent"></p>
      </div>
    </div>`,
  });
  const note = host.querySelector('[data-readout=independent]');

  const { view } = shell;
  const { frame0, frame1: turned } = makeFramePair();
  view.scene.add(makeUnitSphere(), frame0, turned);

  const picker = new SequencePicker({
    lang,
    sequence,
    kind,
    onChange: (nextSequence, nextKind) => {
      sequence = nextSequence;
      kind = nextKind;
      triple.setSequence(sequence, kind);
      update();
    },
  });
  host.querySelector('.picker-slot').append(picker.element);
  const triple = mountEulerAngles(
    host.querySelector('.angles-slot'),
    { lang, sequence, kind, angles },
    (values) => {
      angles = values;
      update();
    },
  );
  const matrix = new MatrixView({
    nameTex: '',
    name: 'R',
    lang,
    columns: ['x', 'y', 'z'].map((axis) => ({ text: `${axis}₁`, axis })),
  });
  host.querySelector('.readout').append(matrix.element);

  function update() {
    const R = core.matrixFromEuler(sequence, kind, angles.map(degToRad));
    setObjectRotation(turned, R);
    matrix.setNameTex(`R = ${productTex(sequence, kind)}`);
    matrix.update(R);
    // intrinsic R_A R_B R_C: R e_C and e_Aᵀ R lose the last and the first angle; extrinsic R_C R_B R_A the reverse
    const column = 'XYZ'.indexOf(kind === 'intrinsic' ? sequence[2] : sequence[0]);
    const row = 'XYZ'.indexOf(kind === 'intrinsic' ? sequence[0] : sequence[2]);
    const columnAngle = PHI_THETA_PSI[kind === 'intrinsic' ? 2 : 0].text;
    const rowAngle = PHI_THETA_PSI[kind === 'intrinsic' ? 0 : 2].text;
    for (const cell of matrix.cells) {
      cell.classList.toggle('independent-column', Number(cell.dataset.c) === column);
      cell.classList.toggle('independent-row', Number(cell.dataset.r) === row);
    }
    note.textContent = t('explorer.independent', language, {
      column: column + 1,
      row: row + 1,
      columnAngle,
      rowAngle,
    });
    view.requestRender();
    save({ sequence, kind, angles: [...angles] });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    picker.setLanguage(next);
    triple.setLanguage(next);
    matrix.setLanguage(next);
    update();
  }

  setLanguage(lang);
  return { setLanguage, destroy: shell.destroy };
}
