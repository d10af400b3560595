import { Group } from 'three';
import { makeFrameAxes } from '../../scene/frame-axes.js';
import { makeAsymmetricBody } from '../../scene/body.js';
import { makeSegment } from '../../scene/point-marker.js';
import { disposeObject } from '../../scene/angle-arc.js';
import { setObjectRotation } from '../../scene/adapter.js';
import { AngleInput } from '../../controls/angle-input/angle-input.js';
import { makeAxisInput } from '../../controls/axis-input/axis-input.js';
import { Prediction } from '../../controls/prediction/prediction.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { degToRad } from '../../controls/format/units.js';
import { formatVector } from '../../controls/format/format-vector.js';
import { renderTex } from '../../content/tex.js';
import { t } from '../../i18n/i18n.js';
import './rotation-vectors.css';

/** below this, w is zero: the Gibbs vector is infinite */
const POLE = 1e-12;
/** the chart and the scene cut the vectors at this length */
const CLIP = 4;
const KINDS = [
  { key: 'rotation', color: 0x1f5fd6, css: '#1f5fd6' },
  { key: 'gibbs', color: 0xa33a00, css: '#a33a00' },
  { key: 'mrp', color: 0x00796b, css: '#00796b' },
];
const CHART = { width: 300, height: 160, left: 26, samples: 120 };
const ANSWERS = ['90', '180', '360', 'never'];

const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

/**
 * The three "Rodrigues" vectors of one rotation, all from the core's quaternion q = quatFromAxisAngle(u, θ), which
 * the core first makes canonical (w ≥ 0, i.e. the angle brought into [0, π]): the rotation vector θu
 * (rotationVectorFromQuat), the Gibbs vector tan(θ/2)u = v/w (gibbsVectorFromQuat; infinite at 180°, where w = 0,
 * and unchanged by q → −q) and the modified Rodrigues parameters tan(θ/4)u = v/(1 + w) (mrpFromQuat; with w ≥ 0
 * they stay within the unit ball and jump at 180° instead of growing to infinity at 360°). The student guesses where
 * the Gibbs vector becomes infinite; then its readout and the curves of the three over θ ∈ [0°, 360°] appear.
 * Props and their defaults: props.js. Saved: { axis, angle }.
 */
export function mount(host, { core, props, lang, save }) {
  let axis = props.axis;
  let angle = props.angle;
  let language = lang;

  const shell = widgetShell(host, {
    name: 'rotation-vectors',
    title: 'rotationVectors.title',
    sceneLabel: 'rotationVectors.scene',
    camera: [4.2, 3.1, 2.5],
    layout: `
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <div class="controls-readout">
      <div class="vector-inputs"></div>
      <div class="readout-column" aria-live="polite">
        <div class="prediction-box"></div>
        <p class="readout-formula legend-rotation" data-readout="rotation"></p>
        <p class="readout-line" data-readout="jump"></p>
        <p class="readout-formula legend-mrp" data-readout="mrp"></p>
        <div class="revealed" data-reveal="hidden">
          <p class="readout-formula legend-gibbs" data-readout="gibbs"></p>
        </div>
      </div>
    </div>
    <figure class="vectors-figure" data-reveal="hidden">
      <svg class="vectors-chart" viewBox="0 0 ${CHART.width + CHART.left + 16} ${CHART.height + 18}" role="img"></svg>
      <figcaption class="readout-line"><span data-label="chart"></span>
        <span class="legend-rotation">θu</span> · <span class="legend-gibbs">tan(θ/2) u</span> ·
        <span class="legend-mrp">tan(θ/4) u</span></figcaption>
    </figure>`,
  });
  const revealed = shell.$('.revealed');
  const chart = shell.$('.vectors-chart');
  const figure = shell.$('.vectors-figure');
  const readout = (name) => shell.$(`[data-readout="${name}"]`);

  const { view } = shell;
  const body = makeAsymmetricBody();
  const drawn = new Group();
  view.scene.add(makeFrameAxes({ labelHeight: 0.26 }), body, drawn);

  const angleInput = new AngleInput({
    labelHtml: renderTex('\\theta'),
    labelText: 'θ',
    spoken: (l) => t('rotationVectors.angleSpoken', l),
    lang,
    value: angle,
    min: 0,
    max: 360,
    name: 'theta',
    onChange: (degrees) => {
      angle = degrees;
      update();
    },
  });
  const axisInput = makeAxisInput({
    lang,
    value: axis,
    onChange: (next) => {
      axis = next;
      update();
    },
  });
  shell.$('.vector-inputs').append(axisInput.element, angleInput.element);

  const prediction = new Prediction({
    lang,
    name: 'gibbs-pole',
    question: 'rotationVectors.question',
    choices: ANSWERS.map((value) => ({
      value,
      label: value === 'never' ? 'rotationVectors.never' : () => `${value}°`,
    })),
    onCommit: () => update(),
    onReset: () => update(),
  });
  shell.$('.prediction-box').append(prediction.element);

  /** The three vectors at θ (radians) about `axis`; the Gibbs vector null where it is infinite. */
  function vectorsAt(theta) {
    const q = core.quatFromAxisAngle(axis, theta);
    return {
      quat: q,
      rotation: core.rotationVectorFromQuat(q),
      gibbs: Math.abs(q[0]) < POLE ? null : core.gibbsVectorFromQuat(q),
      mrp: core.mrpFromQuat(q),
    };
  }

  /** The chart: each vector's component along u over a whole turn, cut where it leaves [−CLIP, CLIP] or jumps. */
  function drawChart(u) {
    const x = (deg) => CHART.left + (deg / 360) * CHART.width;
    const y = (value) => CHART.height / 2 - (value / CLIP) * (CHART.height / 2 - 4);
    const samples = [];
    for (let i = 0; i <= CHART.samples; i++) {
      const deg = (360 * i) / CHART.samples;
      samples.push([deg, vectorsAt(degToRad(deg))]);
    }
    const curves = KINDS.map(({ key, css }) => {
      const runs = [[]];
      let last = null;
      for (const [deg, vectors] of samples) {
        const v = vectors[key];
        const along = v === null ? null : dot(v, u);
        const broken =
          along === null || Math.abs(along) > CLIP || (last !== null && Math.abs(along - last) > 2);
        if (broken && runs[runs.length - 1].length) runs.push([]);
        if (along !== null && Math.abs(along) <= CLIP) runs[runs.length - 1].push(`${x(deg)},${y(along)}`);
        last = along;
      }
      return runs
        .filter((run) => run.length > 1)
        .map((run) => `<polyline class="curve" stroke="${css}" points="${run.join(' ')}"/>`)
        .join('');
    }).join('');
    const ticks = [0, 90, 180, 270, 360]
      .map(
        (deg) =>
          `<line x1="${x(deg)}" x2="${x(deg)}" y1="0" y2="${CHART.height}" stroke="#d0d0c8"/>` +
          `<text x="${x(deg)}" y="${CHART.height + 14}" font-size="10" text-anchor="middle">${deg}°</text>`,
      )
      .join('');
    const levels = [-CLIP, 0, CLIP]
      .map((value) => `<text x="2" y="${y(value) + 4}" font-size="10">${value}</text>`)
      .join('');
    chart.innerHTML = `${ticks}${levels}<line x1="${x(0)}" x2="${x(360)}" y1="${y(0)}" y2="${y(0)}" stroke="#9aa0a6"/>${curves}<line class="now" x1="${x(angle)}" x2="${x(angle)}" y1="0" y2="${CHART.height}" stroke="#2b2b33" stroke-dasharray="3 2"/>`;
  }

  function update() {
    const theta = degToRad(angle);
    const vectors = vectorsAt(theta);
    // the unit axis as the core normalizes it: the vector part of the half-turn quaternion [0, u]
    const u = core.quatFromAxisAngle(axis, Math.PI).slice(1);
    setObjectRotation(body, core.matrixFromAxisAngle(axis, theta));
    const show = (v) => (v === null ? t('rotationVectors.infinite', language) : formatVector(v, language));
    readout('rotation').textContent = t('rotationVectors.rotation', language, {
      value: show(vectors.rotation),
    });
    readout('jump').textContent = angle > 180 ? t('rotationVectors.jump', language) : '';
    readout('mrp').textContent = t('rotationVectors.mrp', language, { value: show(vectors.mrp) });
    readout('gibbs').textContent = t('rotationVectors.gibbs', language, { value: show(vectors.gibbs) });

    if (prediction.revealed) prediction.judge(prediction.committed === '180');
    revealed.dataset.reveal = prediction.revealed ? 'shown' : 'hidden';
    figure.dataset.reveal = revealed.dataset.reveal;
    if (prediction.revealed) drawChart(u);

    for (const child of [...drawn.children]) {
      drawn.remove(child);
      disposeObject(child);
    }
    // each vector drawn from near the origin, side by side (shifted ⟂ u so that none hides the other or an axis),
    // cut at CLIP
    const least = [0, 1, 2].reduce((best, i) => (Math.abs(u[i]) < Math.abs(u[best]) ? i : best), 0);
    const across = core.matApply(
      core.crossMatrix(u),
      [0, 1, 2].map((i) => (i === least ? 1 : 0)),
    );
    KINDS.forEach(({ key, color }, i) => {
      const v = vectors[key];
      if (v === null || (key === 'gibbs' && !prediction.revealed)) return;
      const length = Math.hypot(...v);
      if (length < 1e-9) return;
      const scale = Math.min(1, CLIP / length);
      const offset = across.map((c) => 0.16 * (i + 1) * c);
      drawn.add(
        makeSegment(
          offset,
          v.map((c, j) => c * scale + offset[j]),
          { color, radius: 0.04 },
        ),
      );
    });
    revealed.dataset.values = JSON.stringify({ angle, axis: u, ...vectors });
    view.requestRender();
    save({ axis: [...axis], angle });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    shell.$('[data-label="chart"]').textContent = t('rotationVectors.chart', next);
    chart.setAttribute('aria-label', t('rotationVectors.chart', next));
    angleInput.setLanguage(next);
    axisInput.setLanguage(next);
    prediction.setLanguage(next);
    update();
  }

  setLanguage(lang);
  return { setLanguage, destroy: shell.destroy };
}
