import { makeFramePair } from '../../scene/frame-pair.js';
import { makeGhostBody } from '../../scene/ghost.js';
import { setObjectRotation } from '../../scene/adapter.js';
import { isProperSequence, lockFamilyMember } from '../../scene/euler-steps.js';
import { AngleInput } from '../../controls/angle-input/angle-input.js';
import { MatrixView } from '../../controls/matrix-view/matrix-view.js';
import { formatError } from '../../controls/format/format.js';
import {
  mountEulerAngles,
  PHI_THETA_PSI,
  SequencePicker,
  formatDegrees,
  formatTriple,
} from '../../controls/euler-angle-input/euler-angle-input.js';
import { degToRad, radToDeg } from '../../controls/format/units.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { t } from '../../i18n/i18n.js';
import './euler-extraction.css';

const SOLUTION_COLORS = { angles: 0x1f77b4, alternative: 0xe08a00 };

/**
 * Angles back from a matrix: the student sets angles (or draws a random rotation), the core builds the matrix and
 * reads it back (eulerFromMatrix). Away from the lock both triples it finds (angles and alternative) are shown and
 * each poses a ghost (a see-through body and a wireframe): they coincide with frame 1. At the lock, a slider moves
 * along the one-parameter family of triples, and the core checks that each rebuilds the same matrix.
 *
 * Props and their defaults: props.js. Saved: { sequence, kind, angles, free }.
 */
export function mount(host, { core, props, lang, saved, save }) {
  let { sequence, kind, angles } = props;
  let free = Number.isFinite(saved?.free) && Math.abs(saved.free) <= 180 ? saved.free : 0;
  let language = lang;

  const shell = widgetShell(host, {
    name: 'euler-extraction',
    title: 'extract.title',
    hint: 'extract.hint',
    sceneLabel: 'extract.scene',
    layout: `
    <div class="picker-slot"></div>
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <div class="controls-readout">
      <div class="angles-slot"><button type="button" class="random"></button></div>
      <div class="readout-column"><div class="readout"></div></div>
    </div>
    <section class="readback">
      <h4 class="readback-title"></h4>
      <p class="readout-note" data-readout="ranges"></p>
      <ul class="solutions">
        <li data-solution="angles"><span class="swatch"></span> <span class="solution-name"></span>
          <strong data-readout="angles"></strong> <span class="readout-check" data-check="angles"></span></li>
        <li data-solution="alternative"><span class="swatch"></span> <span class="solution-name"></span>
          <strong data-readout="alternative"></strong> <span class="readout-check" data-check="alternative"></span></li>
      </ul>
      <p class="lock-status" data-readout="lock" aria-live="polite"></p>
      <div class="family" hidden>
        <div class="family-slot"></div>
        <p><span class="family-name"></span> <strong data-readout="family"></strong>
          <span class="readout-check" data-check="family"></span></p>
      </div>
    </section>`,
  });
  const { $ } = shell;
  const familyBox = $('.family');

  const { view } = shell;
  const { frame0, frame1 } = makeFramePair({ body: false });
  const ghosts = {
    angles: makeGhostBody({ color: SOLUTION_COLORS.angles, opacity: 0.55 }),
    alternative: makeGhostBody({ color: SOLUTION_COLORS.alternative, opacity: 0.9, wireframe: true }),
  };
  view.scene.add(frame0, frame1, ghosts.angles, ghosts.alternative);

  const picker = new SequencePicker({
    lang,
    sequence,
    kind,
    onChange: (nextSequence, nextKind) => {
      sequence = nextSequence;
      kind = nextKind;
      triple.setSequence(sequence, kind);
      setLanguage(language);
    },
  });
  $('.picker-slot').append(picker.element);
  const triple = mountEulerAngles(
    $('.angles-slot'),
    { lang, sequence, kind, angles },
    (values) => {
      angles = values;
      update();
    },
    { first: true },
  );
  const matrix = new MatrixView({ nameTex: '', name: 'M', lang });
  $('.readout').append(matrix.element);
  const freeInput = new AngleInput({
    labelHtml: '',
    lang,
    value: free,
    name: 'free',
    onChange: (degrees) => {
      free = degrees;
      update();
    },
  });
  $('.family-slot').append(freeInput.element);

  $('button.random').addEventListener('click', () => {
    // Any angles will do (this is a sample to read back, not a uniform draw on the rotations); the middle one in
    // its range so the first solution reads back as typed.
    const [low, high] = isProperSequence(sequence) ? [0, 180] : [-90, 90];
    const whole = (min, max) => Math.round(min + Math.random() * (max - min));
    angles = [whole(-179, 180), whole(low + 1, high - 1), whole(-179, 180)];
    triple.show(angles);
    update();
  });

  /** Slot of the free angle at the lock (the core sets it to 0) and of the one that takes the sum or difference. */
  const slots = () => (kind === 'intrinsic' ? { free: 2, other: 0 } : { free: 0, other: 2 });

  function update() {
    const M = core.matrixFromEuler(sequence, kind, angles.map(degToRad));
    matrix.setNameTex(`M = R_{${sequence}}(\\varphi, \\theta, \\psi)`);
    matrix.update(M);
    setObjectRotation(frame1, M);
    const read = core.eulerFromMatrix(sequence, kind, M);
    for (const which of ['angles', 'alternative']) {
      const rebuilt = core.matrixFromEuler(sequence, kind, read[which]);
      setObjectRotation(ghosts[which], rebuilt);
      $(`[data-readout=${which}]`).textContent = formatTriple(read[which], language);
      $(`[data-check=${which}]`).textContent = t('extract.rebuilds', language, {
        error: formatError(core.geodesicAngleMatrices(rebuilt, M), language),
      });
    }
    const readback = $('.readback');
    readback.dataset.angles = JSON.stringify(read.angles);
    readback.dataset.alternative = JSON.stringify(read.alternative);
    readback.dataset.gimbalLock = String(read.gimbalLock);
    host.dataset.lock = String(read.gimbalLock);
    $('[data-solution=alternative]').hidden = read.gimbalLock;

    const names = PHI_THETA_PSI.map((n) => n.text);
    const { free: freeSlot, other } = slots();
    familyBox.hidden = !read.gimbalLock;
    if (read.gimbalLock) {
      const member = lockFamilyMember(core, sequence, kind, M, read.angles, degToRad(free));
      setObjectRotation(ghosts.alternative, core.matrixFromEuler(sequence, kind, member.angles));
      $('[data-readout=family]').textContent = formatTriple(member.angles, language);
      $('[data-check=family]').textContent = t('extract.rebuilds', language, {
        error: formatError(member.error, language),
      });
      $('.family').dataset.angles = JSON.stringify(member.angles);
      $('.family').dataset.error = String(member.error);
      $('[data-readout=lock]').textContent = t('extract.locked', language, {
        relation: `${names[other]} ${member.relation === 'sum' ? '+' : '−'} ${names[freeSlot]}`,
        value: formatDegrees(radToDeg(read.angles[other]), language),
        free: names[freeSlot],
      });
    } else {
      $('[data-readout=lock]').textContent = t('extract.twoSolutions', language);
    }
    view.requestRender();
    save({ sequence, kind, angles: [...angles], free });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    $('button.random').textContent = t('extract.random', next);
    $('.readback-title').textContent = t('extract.readback', next);
    $('[data-readout=ranges]').textContent = t(
      isProperSequence(sequence) ? 'extract.rangesProper' : 'extract.rangesTaitBryan',
      next,
    );
    $('[data-solution=angles] .solution-name').textContent = t('euler.readAngles', next);
    $('[data-solution=alternative] .solution-name').textContent = t('euler.readAlternative', next);
    $('.family-name').textContent = t('extract.familyMember', next);
    const freeName = PHI_THETA_PSI[slots().free];
    freeInput.setLabel(
      t('extract.freeAngle', next, { angle: freeName.text }),
      t('extract.freeAngle', next, { angle: freeName.text }),
    );
    freeInput.setLanguage(next);
    picker.setLanguage(next);
    triple.setLanguage(next);
    matrix.setLanguage(next);
    update();
  }

  setLanguage(lang);
  return { setLanguage, destroy: shell.destroy };
}
