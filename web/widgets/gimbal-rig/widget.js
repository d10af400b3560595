import { Group } from 'three';
import { makeFrameAxes } from '../../scene/frame-axes.js';
import { makeAsymmetricBody } from '../../scene/body.js';
import { makeArrow, pointArrow } from '../../scene/arrow.js';
import { makeGimbalRing } from '../../scene/gimbal-ring.js';
import { makeTextSprite } from '../../scene/text-sprite.js';
import { setObjectRotation } from '../../scene/adapter.js';
import {
  UNIT_AXES,
  gimbalPoses,
  isProperSequence,
  lockFamilyMember,
  stepAxis,
  thirdAxis,
} from '../../scene/euler-steps.js';
import { MatrixView } from '../../controls/matrix-view/matrix-view.js';
import { formatError, formatNumber } from '../../controls/format/format.js';
import {
  mountEulerAngles,
  PHI_THETA_PSI,
  SequencePicker,
  degreesTex,
  formatDegrees,
  formatTriple,
  productTex,
  stepAxisName,
} from '../../controls/euler-angle-input/euler-angle-input.js';
import { showPointers } from '../../controls/lesson-pointer/lesson-pointer.js';
import { degToRad, radToDeg } from '../../controls/format/units.js';
import { renderTex } from '../../content/tex.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { pick, t } from '../../i18n/i18n.js';
import './gimbal-rig.css';

/** The extra turn about x₀ of the prose ("an extra rotation of 0.2° about i₀"), to show the read-back jump. */
const NUDGE_DEGREES = 0.2;
/** Below this |det| of the three ring axes the rig is "close to the lock" (about 6° from it). */
const NEAR_LOCK = 0.1;
const RADII = [1.32, 1.12, 0.92];

/**
 * The gimbal rig of the lecture's Blender wheel example: three nested rings for the chosen sequence (intrinsic,
 * moving axes), the wheel inside. Ring k is posed by the core's partial product P_k (scene/euler-steps.js) and turns
 * about its axis P_{k-1} e_k. At the lock (the core's eulerFromMatrix says gimbalLock) the outer and inner rings
 * are coplanar and highlighted, the direction no slider can start is drawn, the matrix is shown collapsed (ZYZ at
 * θ = 0: Rz(φ + ψ)) and checked by the core, and the angles the core reads back (angles, alternative, gimbalLock) are
 * shown, optionally after a 0.2° turn about x₀.
 *
 * Props and their defaults: props.js. Saved: { sequence, angles, nudge }.
 */
export function mount(host, { core, props, lang, saved, save }) {
  let { sequence, angles } = props;
  let nudge = saved?.nudge === true;
  let language = lang;

  const shell = widgetShell(host, {
    name: 'gimbal-rig',
    title: 'gimbal.title',
    hint: 'gimbal.hint',
    sceneLabel: 'gimbal.scene',
    camera: [3.3, 2.3, 2.2],
    layout: `
    <div class="picker-slot"></div>
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <p class="lock-status" data-readout="lock" aria-live="polite"></p>
    <div class="controls-readout">
      <div class="angles-slot"></div>
      <div class="readout-column">
        <div class="readout"></div>
        <p class="readout-note" data-readout="collapsed"></p>
        <p class="readout-check" data-readout="det"></p>
      </div>
    </div>
    <section class="readback">
      <h4 class="readback-title"></h4>
      <label class="nudge"><input type="checkbox" name="nudge"> <span></span></label>
      <dl class="readback-list">
        <dt data-term="angles"></dt><dd data-readout="angles"></dd>
        <dt data-term="alternative"></dt><dd data-readout="alternative"></dd>
        <dt>gimbalLock</dt><dd data-readout="gimbalLock"></dd>
      </dl>
    </section>
    <p class="pointer" data-readout="pointer"></p>`,
  });
  const { $ } = shell;
  const lockStatus = $('[data-readout=lock]');
  const collapsed = $('[data-readout=collapsed]');
  const detLine = $('[data-readout=det]');
  const nudgeBox = $('input[name=nudge]');
  nudgeBox.checked = nudge;

  const { view } = shell;
  const rig = new Group();
  const wheel = makeAsymmetricBody();
  wheel.scale.setScalar(0.85);
  const wheelHolder = new Group();
  wheelHolder.add(wheel);
  const lost = new Group();
  const lostArrow = makeArrow([1, 0, 0], { length: 1.7, radius: 0.02, color: 0x6b6b75, opacity: 0.8 });
  lost.add(lostArrow);
  view.scene.add(
    makeFrameAxes({ index: 0, length: 1.6, radius: 0.01, opacity: 0.4 }),
    rig,
    wheelHolder,
    lost,
  );
  let rings = [];
  let lostLabel = null;

  const picker = new SequencePicker({
    lang,
    sequence,
    showKind: false,
    onChange: (next) => {
      sequence = next;
      triple.setSequence(sequence, 'intrinsic');
      buildRings();
      update();
    },
  });
  $('.picker-slot').append(picker.element);
  const triple = mountEulerAngles(
    $('.angles-slot'),
    { lang, sequence, kind: 'intrinsic', angles },
    (values) => {
      angles = values;
      update();
    },
  );
  const matrix = new MatrixView({ nameTex: '', name: 'R', lang });
  $('.readout').append(matrix.element);
  nudgeBox.addEventListener('change', () => {
    nudge = nudgeBox.checked;
    update();
  });

  /** The rings of the current sequence, outermost first, labelled with their moving axis and angle. */
  function buildRings() {
    for (const ring of rings) {
      rig.remove(ring);
      ring.traverse((node) => {
        node.geometry?.dispose();
        node.material?.map?.dispose();
        node.material?.dispose();
      });
    }
    rings = [0, 1, 2].map((k) => {
      const axis = stepAxisName(sequence, 'intrinsic', k);
      return makeGimbalRing({
        axis: axis.letter,
        radius: RADII[k],
        label: `${axis.text} (${PHI_THETA_PSI[k].text})`,
      });
    });
    rig.add(...rings);
    if (lostLabel) {
      lost.remove(lostLabel);
      lostLabel.material.map.dispose();
      lostLabel.material.dispose();
    }
    const letter = thirdAxis(sequence[0], sequence[1]).toLowerCase();
    lostLabel = makeTextSprite(`${letter}′ ?`, '#4b4b55', 0.17);
    lost.add(lostLabel);
  }

  function update() {
    const radians = angles.map(degToRad);
    const poses = gimbalPoses(core, sequence, radians);
    poses.forEach((pose, k) => setObjectRotation(rings[k], pose));
    setObjectRotation(wheelHolder, poses[2]);
    const R = poses[2];
    matrix.setNameTex(`R = ${productTex(sequence, 'intrinsic')}`);
    matrix.update(R);

    // The three axes the sliders turn about; their determinant is |sin θ| (proper) or |cos θ| (Tait–Bryan).
    const axes = [0, 1, 2].map((k) => stepAxis(core, sequence, 'intrinsic', radians, k));
    const det = core.matDeterminant(core.matrixFromFrameAxes(...axes));
    const readSelf = core.eulerFromMatrix(sequence, 'intrinsic', R);
    const locked = readSelf.gimbalLock;
    rings[0].userData.setHighlight(locked);
    rings[2].userData.setHighlight(locked);
    const near = !locked && Math.abs(det) < NEAR_LOCK;
    host.dataset.lock = locked ? 'locked' : near ? 'near' : 'free';

    const axisNames = [0, 1, 2].map((k) => stepAxisName(sequence, 'intrinsic', k).text);
    const lostName = `${thirdAxis(sequence[0], sequence[1]).toLowerCase()}′`;
    lockStatus.textContent = locked
      ? t('gimbal.locked', language, { outer: axisNames[0], inner: axisNames[2], lost: lostName })
      : near
        ? t('gimbal.near', language)
        : t('gimbal.free', language);
    detLine.textContent = t(
      isProperSequence(sequence) ? 'gimbal.detProper' : 'gimbal.detTaitBryan',
      language,
      {
        axes: axisNames.join(', '),
        det: formatNumber(det, language),
      },
    );

    // At the lock: the direction no slider can start (P1 applied to the third unit axis), and the collapsed matrix
    lost.visible = locked;
    if (locked) {
      const direction = core.matApply(poses[0], UNIT_AXES[thirdAxis(sequence[0], sequence[1])]);
      pointArrow(lostArrow, direction);
      lostLabel.position.set(...direction.map((c) => c * 1.9));
      const family = lockFamilyMember(core, sequence, 'intrinsic', R, readSelf.angles, 0);
      const first = sequence[0].toLowerCase();
      const sign = family.relation === 'sum' ? '+' : '-';
      // R_B(0) = I drops out (ZYZ at θ = 0 is Rz(φ + ψ)); at θ = π or ±90° the middle factor stays
      const middle =
        Math.abs(angles[1]) < 1e-9
          ? ''
          : `\\,R_{${sequence[1].toLowerCase()}}(${degreesTex(angles[1], language)})`;
      const combined = degreesTex(radToDeg(readSelf.angles[0]), language);
      const check = core.geodesicAngleMatrices(
        core.matrixFromEuler(sequence, 'intrinsic', readSelf.angles),
        R,
      );
      collapsed.innerHTML = `${renderTex(
        `R = R_{${first}}(\\varphi ${sign} \\psi)${middle} = R_{${first}}(${combined})${middle}`,
      )} ${t('gimbal.collapsedCheck', language, { error: formatError(check, language) })}`;
    } else {
      collapsed.textContent = t('gimbal.independent', language);
    }

    const read = nudge
      ? core.eulerFromMatrix(sequence, 'intrinsic', core.matMul(core.rotationX(degToRad(NUDGE_DEGREES)), R))
      : readSelf;
    $('[data-readout=angles]').textContent = formatTriple(read.angles, language);
    $('[data-readout=alternative]').textContent = formatTriple(read.alternative, language);
    $('[data-readout=gimbalLock]').textContent = String(read.gimbalLock);
    $('.readback').dataset.angles = JSON.stringify(read.angles);
    $('.readback').dataset.alternative = JSON.stringify(read.alternative);
    $('.readback').dataset.gimbalLock = String(read.gimbalLock);
    view.requestRender();
    save({ sequence, angles: [...angles], nudge });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    $('.readback-title').textContent = t('gimbal.readback', next);
    $('.nudge span').textContent = t('gimbal.nudge', next, { angle: formatDegrees(NUDGE_DEGREES, next) });
    $('[data-term=angles]').textContent = t('euler.readAngles', next);
    $('[data-term=alternative]').textContent = t('euler.readAlternative', next);
    const { seeAlso } = props;
    showPointers($('[data-readout=pointer]'), pick(seeAlso?.text, next), seeAlso?.pointers ?? [], next);
    picker.setLanguage(next);
    triple.setLanguage(next);
    matrix.setLanguage(next);
    update();
  }

  buildRings();
  setLanguage(lang);
  return { setLanguage, destroy: shell.destroy };
}
