import { Group } from 'three';
import { makeFramePair } from '../../scene/frame-pair.js';
import { makePoint, makeProjections, makeSegment } from '../../scene/point-marker.js';
import { disposeObject } from '../../scene/angle-arc.js';
import { setObjectRotation } from '../../scene/adapter.js';
import { AXIS_COLORS } from '../../scene/colors.js';
import { mountFrameSetting } from '../../controls/frame-turn/frame-setting.js';
import { MatrixView } from '../../controls/matrix-view/matrix-view.js';
import { makeVectorInputs } from '../../controls/coordinate-input/coordinate-input.js';
import { formatCombination, formatVector, frameAxisNames } from '../../controls/format/format-vector.js';
import { renderTex } from '../../content/tex.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { t } from '../../i18n/i18n.js';
import './point-two-frames.css';

const AXES = ['x', 'y', 'z'];
const RANGE = 4;
/** how far the faint lines along each axis reach: the coordinates are read on them */
const AXIS_LINE = 4.2;

/**
 * One point, two frames: its coordinates p¹ in frame 1 and p⁰ in frame 0, with p⁰ = ⁰R₁ p¹ and back
 * p¹ = ⁰R₁ᵀ p⁰ (core.matApply, core.matTranspose). The student edits either set of coordinates (the other follows)
 * or turns frame 1 (elementary turns about frame 0's axes, web/controls/frame-turn, or with control 'euler' three
 * Euler angles; or the preset of step 2: i₁ = j₀, j₁ = k₀, k₁ = i₀); turning the frame leaves the
 * point where it is in space, so p⁰ stays and p¹ changes. The scene draws the point once with its projections on
 * both frames' axes.
 *
 * Props and their defaults: props.js. Saved: { angles | axis, angleDeg, kept, point0 } (point0: the point in space,
 * frame 0).
 */
export function mount(host, { core, props, lang, saved, save }) {
  const { axisLetters: letters } = props;
  const { names0, names1 } = frameAxisNames(letters);
  let R; // ⁰R₁, from the turns or the Euler angles (web/controls/frame-turn/frame-setting.js)
  let p0; // the point in space, in frame 0
  let language = lang;
  let show = 'both';

  const shell = widgetShell(host, {
    name: 'point-two-frames',
    title: 'twoFrames.title',
    sceneLabel: 'twoFrames.scene',
    camera: [5.7, 3.8, 3.3],
    layout: `
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <div class="show-projections" role="radiogroup"></div>
    <div class="controls-readout">
      <div class="controls-column">
        <div class="angles-box"></div>
        <button type="button" class="preset" data-preset="step2"></button>
      </div>
      <div class="readout-column">
        <div class="readout"></div>
      </div>
    </div>
    <div class="two-points">
      <fieldset class="coordinates" data-frame="1"><legend></legend></fieldset>
      <fieldset class="coordinates" data-frame="0"><legend></legend></fieldset>
    </div>
    <div class="point-readout" aria-live="polite">
      <p class="readout-formula" data-readout="p0"></p>
      <p class="readout-formula" data-readout="p1"></p>
    </div>`,
  });
  const preset = host.querySelector('.preset');
  const legends = [...host.querySelectorAll('.two-points legend')];
  const readP0 = host.querySelector('[data-readout="p0"]');
  const readP1 = host.querySelector('[data-readout="p1"]');
  const radios = host.querySelector('.show-projections');
  const radioName = `projections-${Math.random().toString(36).slice(2)}`;
  radios.innerHTML = ['both', 'frame1', 'frame0']
    .map((value) => `<label><input type="radio" name="${radioName}" value="${value}"> <span></span></label>`)
    .join('');
  radios.querySelectorAll('input').forEach((radio) => {
    radio.checked = radio.value === show;
    radio.addEventListener('change', () => {
      show = radio.value;
      update();
    });
  });

  const { view } = shell;
  const { frame0, frame1 } = makeFramePair({ letters, body: false, labelHeight: 0.42 });
  // the lines of the axes, on which the coordinates are read (frame 1's turn with it)
  for (const [i, axis] of AXES.entries()) {
    const end = [0, 1, 2].map((j) => (j === i ? AXIS_LINE : 0));
    const start = end.map((c) => -c);
    frame0.add(makeSegment(start, end, { color: AXIS_COLORS[axis], radius: 0.008, opacity: 0.35 }));
    frame1.add(makeSegment(start, end, { color: AXIS_COLORS[axis], radius: 0.01, opacity: 0.5 }));
  }
  const point = makePoint({ label: 'P', radius: 0.1 });
  const drawn = new Group();
  view.scene.add(frame0, frame1, point, drawn);

  const matrix = new MatrixView({
    nameTex: '{}^{0}R_{1}',
    name: '⁰R₁',
    lang,
    columns: AXES.map((axis, i) => ({ text: names1[i], axis })),
  });
  host.querySelector('.readout').append(matrix.element);

  const frame = mountFrameSetting(host.querySelector('.angles-box'), {
    core,
    lang,
    letters,
    props,
    saved,
    onChange: () => update(),
  });
  R = frame.matrix();
  p0 = validPoint(saved?.point0) ?? core.matApply(R, props.point1);

  // The frame of step 2: kept as R′ by the turns, or as the Euler angles the core reads back from its axes.
  preset.addEventListener('click', () => {
    const step2 = core.matrixFromFrameAxes([0, 1, 0], [0, 0, 1], [1, 0, 0]);
    frame.setMatrix(step2);
  });

  const coordinateInputs = (frame, names) =>
    makeVectorInputs({
      lang,
      value: [0, 0, 0],
      min: -RANGE,
      max: RANGE,
      label: (i) => ({
        html: `${renderTex(`p^{${frame}}_{${i + 1}}`)} <span class="along">(${names[i]})</span>`,
        text: `p${frame === 0 ? '⁰' : '¹'}${'₁₂₃'[i]}`,
      }),
      spoken: (l, i) => t('twoFrames.coordinateSpoken', l, { n: i + 1, frame, axis: names[i] }),
      name: (i) => `p${frame}-${i + 1}`,
      onChange: (_, i, value) => {
        // the other two coordinates as the core has them, not as rounded in the fields
        if (frame === 0) p0 = p0.map((old, j) => (j === i ? value : old));
        else {
          const p1 = core.matApply(core.matTranspose(R), p0).map((old, j) => (j === i ? value : old));
          p0 = core.matApply(R, p1);
        }
        update(frame);
      },
    });
  const inputs1 = coordinateInputs(1, names1);
  const inputs0 = coordinateInputs(0, names0);
  host.querySelector('[data-frame="1"]').append(...inputs1.elements);
  host.querySelector('[data-frame="0"]').append(...inputs0.elements);

  /** @param {0|1} [editing] the frame whose fields the student is typing in (left as typed) */
  function update(editing) {
    R = frame.matrix();
    matrix.setNameTex(frame.nameTex());
    const p1 = core.matApply(core.matTranspose(R), p0);
    setObjectRotation(frame1, R);
    matrix.update(R);
    if (editing !== 1) inputs1.show(p1.map(round));
    if (editing !== 0) inputs0.show(p0.map(round));

    point.position.set(...p0);
    for (const child of [...drawn.children]) {
      drawn.remove(child);
      disposeObject(child);
    }
    const along = (frameMatrix, coordinates, i) =>
      core.matApply(
        frameMatrix,
        [0, 1, 2].map((j) => (j === i ? coordinates[i] : 0)),
      );
    const identity = core.matrixFromFrameAxes([1, 0, 0], [0, 1, 0], [0, 0, 1]);
    if (show !== 'frame1')
      drawn.add(
        makeProjections(
          p0,
          [0, 1, 2].map((i) => along(identity, p0, i)),
          { radius: 0.03, opacity: 0.6, dashColor: 0xb4b8bf },
        ),
      );
    if (show !== 'frame0')
      drawn.add(
        makeProjections(
          p0,
          [0, 1, 2].map((i) => along(R, p1, i)),
          { radius: 0.05 },
        ),
      );

    readP1.dataset.values = JSON.stringify(p1);
    readP0.dataset.values = JSON.stringify(p0);
    readP0.textContent = `p⁰ = ⁰R₁ p¹ = ${formatVector(p0, language)}   (P = ${formatCombination(p0, names0, language)})`;
    readP1.textContent = `p¹ = ⁰R₁ᵀ p⁰ = ${formatVector(p1, language)}   (P = ${formatCombination(p1, names1, language)})`;
    view.requestRender();
    save({ ...frame.state(), point0: [...p0] });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    preset.textContent = t('twoFrames.preset', next);
    legends[0].textContent = t('twoFrames.in1', next);
    legends[1].textContent = t('twoFrames.in0', next);
    radios.setAttribute('aria-label', t('twoFrames.projections', next));
    const radioText = {
      both: t('twoFrames.showBoth', next),
      frame1: t('twoFrames.show1', next),
      frame0: t('twoFrames.show0', next),
    };
    radios.querySelectorAll('label').forEach((label) => {
      label.querySelector('span').textContent = radioText[label.querySelector('input').value];
    });
    frame.setLanguage(next);
    matrix.setLanguage(next);
    [inputs0, inputs1].forEach((input) => input.setLanguage(next));
    update();
  }

  setLanguage(language);
  return { setLanguage, destroy: shell.destroy };
}

/** A coordinate as its field shows it (the readouts keep the core's full value). */
const round = (value) => Math.round(value * 100) / 100;

function validPoint(value) {
  return Array.isArray(value) &&
    value.length === 3 &&
    value.every((c) => Number.isFinite(c) && Math.abs(c) <= RANGE)
    ? [...value]
    : null;
}
