import { SceneView } from '../../scene/scene-view.js';
import { makeFramePair } from '../../scene/frame-pair.js';
import { makeArrow, pointArrow } from '../../scene/arrow.js';
import { makeGhostBody } from '../../scene/ghost.js';
import { setObjectRotation } from '../../scene/adapter.js';
import { ACCENT } from '../../scene/colors.js';
import { orientationAt, otherReading, stepAxis } from '../../scene/euler-steps.js';
import { MatrixView } from '../../controls/matrix-view/matrix-view.js';
import { StepPlayer } from '../../controls/step-player/step-player.js';
import {
  ANGLE_NAMES,
  mountEulerAngles,
  SequencePicker,
  formatDegrees,
  stepAxisName,
} from '../../controls/euler-angle-input/euler-angle-input.js';
import { degToRad, radToDeg } from '../../controls/format/units.js';
import { renderTex } from '../../content/tex.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { t } from '../../i18n/i18n.js';
import './intrinsic-extrinsic.css';

/**
 * Intrinsic or extrinsic: one product read two ways, side by side. Left, intrinsic ABC (a, b, c) turns about the
 * moving axes z, y′, x″ (each factor on the right); right, extrinsic CBA (c, b, a) about the fixed axes x₀, y₀, z₀
 * (each factor on the left). A step player animates both at once, step by step; every intermediate orientation is
 * the core's product of elementary rotations (scene/euler-steps.js), and the readout gives the core's angle
 * between the two orientations: different after one step, zero at the end.
 *
 * Props and their defaults: props.js. Saved: { sequence, angles }.
 */
export function mount(host, { core, props, lang, save }) {
  let { sequence, angles } = props;
  const angleNames = ANGLE_NAMES[props.angleNames];
  let progress = 0;
  let language = lang;

  const shell = widgetShell(host, {
    name: 'intrinsic-extrinsic',
    title: 'ie.title',
    hint: 'ie.hint',
    layout: `
    <div class="picker-slot"></div>
    <div class="player-slot"></div>
    <div class="side-by-side">
      <section class="side" data-side="intrinsic">
        <h4 class="side-title"></h4>
        <div class="scene-box"></div>
        <ol class="step-list"></ol>
        <div class="readout"></div>
      </section>
      <section class="side" data-side="extrinsic">
        <h4 class="side-title"></h4>
        <div class="scene-box"></div>
        <ol class="step-list"></ol>
        <div class="readout"></div>
      </section>
    </div>
    <p class="readout-check" data-readout="between"></p>
    <p class="scene-hint"></p>
    <div class="angles-slot"></div>`,
  });
  const between = host.querySelector('[data-readout=between]');

  const sides = ['intrinsic', 'extrinsic'].map((kind) => {
    const element = host.querySelector(`.side[data-side=${kind}]`);
    const view = new SceneView(element.querySelector('.scene-box'), {
      label: '',
      cameraPosition: [2.7, 1.9, 1.5],
    });
    const { frame0, frame1: turned } = makeFramePair();
    const ghost = makeGhostBody({ color: 0x7f8c8d, opacity: 0.22 });
    const axisArrow = makeArrow([0, 0, 1], { length: 1.55, radius: 0.03, color: ACCENT, opacity: 0.75 });
    view.scene.add(frame0, ghost, turned, axisArrow);
    const matrix = new MatrixView({ nameTex: '', name: kind, lang });
    element.querySelector('.readout').append(matrix.element);
    return {
      kind,
      element,
      view,
      turned,
      ghost,
      axisArrow,
      matrix,
      list: element.querySelector('.step-list'),
    };
  });

  const picker = new SequencePicker({
    lang,
    sequence,
    showKind: false,
    onChange: (next) => {
      sequence = next;
      triple.setSequence(sequence, 'intrinsic');
      player.jump(0);
      refreshText();
    },
  });
  host.querySelector('.picker-slot').append(picker.element);
  const triple = mountEulerAngles(
    host.querySelector('.angles-slot'),
    { lang, sequence, kind: 'intrinsic', angles, names: angleNames },
    (values) => {
      angles = values;
      refreshText();
      draw();
    },
  );
  const player = new StepPlayer({
    steps: 3,
    lang,
    onProgress: (p) => {
      progress = p;
      draw();
    },
  });
  host.querySelector('.player-slot').append(player.element);

  /** The two readings: [intrinsic sequence, angles] and [extrinsic reversed sequence, reversed angles]. */
  function readings() {
    const radians = angles.map(degToRad);
    const other = otherReading(sequence, 'intrinsic', radians);
    return [
      { sequence, kind: 'intrinsic', angles: radians, names: angleNames },
      { sequence: other.sequence, kind: 'extrinsic', angles: other.angles, names: [...angleNames].reverse() },
    ];
  }

  function draw() {
    const now = [];
    readings().forEach((reading, i) => {
      const side = sides[i];
      const R = orientationAt(core, reading.sequence, reading.kind, reading.angles, progress);
      now.push(R);
      setObjectRotation(side.turned, R);
      setObjectRotation(side.ghost, orientationAt(core, reading.sequence, reading.kind, reading.angles, 3));
      side.matrix.update(R);
      const current = Math.min(2, Math.floor(progress + 1e-9));
      const moving = progress < 3 - 1e-9;
      side.axisArrow.visible = moving;
      if (moving)
        pointArrow(side.axisArrow, stepAxis(core, reading.sequence, reading.kind, reading.angles, current));
      [...side.list.children].forEach((item, k) => {
        item.classList.toggle('done', progress >= k + 1 - 1e-9);
        item.classList.toggle('current', moving && k === current);
      });
      side.matrix.setNameTex(`R = ${productSoFar(reading, Math.floor(progress + 1e-9))}`);
      side.view.requestRender();
    });
    between.textContent = t('ie.between', language, {
      angle: formatDegrees(radToDeg(core.geodesicAngleMatrices(now[0], now[1])), language),
    });
    between.dataset.same = String(core.geodesicAngleMatrices(now[0], now[1]) < 1e-9);
    save({ sequence, angles: [...angles] });
  }

  /** Texts that depend on the sequence and the language: titles and the step lists. */
  function refreshText() {
    readings().forEach((reading, i) => {
      const side = sides[i];
      const names = `(${reading.names.map((n) => n.text).join(', ')})`;
      side.element.querySelector('.side-title').textContent = t(
        reading.kind === 'intrinsic' ? 'ie.intrinsicTitle' : 'ie.extrinsicTitle',
        language,
        { seq: reading.sequence, angles: names },
      );
      side.view.setLabel(
        t('scene.label', language, {
          what: t(reading.kind === 'intrinsic' ? 'ie.intrinsicScene' : 'ie.extrinsicScene', language),
        }),
      );
      side.list.innerHTML = [0, 1, 2]
        .map((k) => {
          const axis = stepAxisName(reading.sequence, reading.kind, k);
          const text = t('ie.stepAbout', language, {
            axis: `<span class="axis-${axis.letter}">${renderTex(axis.tex)}</span>`,
            angle: renderTex(reading.names[k].tex),
            product: renderTex(productSoFar(reading, k + 1)),
          });
          return `<li data-step="${k + 1}">${text}</li>`;
        })
        .join('');
      side.matrix.setLanguage(language);
    });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    picker.setLanguage(next);
    triple.setLanguage(next);
    player.setLanguage(next);
    refreshText();
    draw();
  }

  setLanguage(lang);
  return {
    setLanguage,
    destroy: () => {
      player.destroy();
      for (const side of sides) side.view.dispose();
    },
  };
}

/**
 * The product after `steps` steps, in TeX: intrinsic adds each factor on the right, extrinsic on the left.
 * @param {{ sequence: string, kind: string, names: {tex: string}[] }} reading
 */
function productSoFar({ sequence, kind, names }, steps) {
  if (steps === 0) return 'I';
  const factors = [];
  for (let i = 0; i < steps; i++) {
    const factor = `R_${sequence[i].toLowerCase()}(${names[i].tex})`;
    if (kind === 'intrinsic') factors.push(factor);
    else factors.unshift(factor);
  }
  return factors.join('\\,');
}
