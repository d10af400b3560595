import { Group } from 'three';
import { makeFrameAxes } from '../../scene/frame-axes.js';
import { makeAsymmetricBody } from '../../scene/body.js';
import { makeGhostBody } from '../../scene/ghost.js';
import { makeArrow } from '../../scene/arrow.js';
import { makePoint, makeSegment } from '../../scene/point-marker.js';
import { makeOrbit } from '../../scene/orbit.js';
import { disposeObject } from '../../scene/angle-arc.js';
import { ACCENT } from '../../scene/colors.js';
import { setObjectRotation } from '../../scene/adapter.js';
import { mountEulerAngles } from '../../controls/euler-angle-input/euler-angle-input.js';
import { Prediction } from '../../controls/prediction/prediction.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { degToRad, radToDeg } from '../../controls/format/units.js';
import { formatError, formatNumber } from '../../controls/format/format.js';
import { formatVector } from '../../controls/format/format-vector.js';
import { t } from '../../i18n/i18n.js';
import './rotation-axis.css';

const NAMES = ['P₁', 'P₂', 'P₃'];
const POINT_COLORS = [0x2b2b33, 0x6a3d9a, 0x00796b];
/** below this angle (radians) the rotation is the identity for the guess: every point stays */
const IDENTITY = 1e-9;

const norm = (v) => Math.hypot(v[0], v[1], v[2]);
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

/**
 * Euler's rotation theorem, seen: the student sets a rotation R (Euler angles or dragging the body); the core gives
 * its axis u and angle θ (axisAngleFromMatrix). Three points are marked; one is on the axis (which one changes with
 * each new guess). The student guesses which stays put; then the axis, each point's image R p (core.matApply), its
 * circle in the plane ⟂ u through it (the core's images of p under R(φ, u), φ ∈ [0, 2π]) and the arc it travels
 * (φ ∈ [0, θ]) are shown, with the checks R u = u and "distance to the axis kept, no motion along u".
 * Props and their defaults: props.js. Saved: { angles }.
 */
export function mount(host, { core, props, lang, save }) {
  const { sequence, kind } = props;
  let angles = props.angles;
  let language = lang;
  let onAxis = 1; // the marked point placed on the axis, for the current question

  const shell = widgetShell(host, {
    name: 'rotation-axis',
    title: 'rotationAxis.title',
    hint: 'rotationAxis.hint',
    sceneLabel: 'rotationAxis.scene',
    camera: [3.2, 2.3, 1.8],
    layout: `
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <div class="controls-readout">
      <div class="angles-box"></div>
      <div class="readout-column" aria-live="polite">
        <div class="prediction-box"></div>
        <div class="revealed" data-reveal="hidden">
          <p class="readout-formula" data-readout="axis-angle"></p>
          <p class="readout-line" data-readout="fixed"></p>
          <p class="readout-line" data-readout="point-0"></p>
          <p class="readout-line" data-readout="point-1"></p>
          <p class="readout-line" data-readout="point-2"></p>
        </div>
      </div>
    </div>`,
  });
  const revealed = shell.$('.revealed');
  const readout = (name) => shell.$(`[data-readout="${name}"]`);

  const { view } = shell;
  const body = makeAsymmetricBody();
  const start = makeGhostBody({ color: 0x9aa0a6, opacity: 0.25, wireframe: true });
  const markers = NAMES.map((name, i) => makePoint({ label: name, color: POINT_COLORS[i], radius: 0.06 }));
  const drawn = new Group(); // the axis, images and circles: rebuilt on each change, shown once the student guessed
  view.scene.add(makeFrameAxes({ labelHeight: 0.24 }), start, body, ...markers, drawn);

  const prediction = new Prediction({
    lang,
    name: 'fixed-point',
    question: 'rotationAxis.question',
    choices: NAMES.map((name, i) => ({ value: String(i), label: () => name })),
    onCommit: () => update(),
    onReset: () => {
      onAxis = (onAxis + 2) % 3;
      update();
    },
  });
  shell.$('.prediction-box').append(prediction.element);

  const euler = mountEulerAngles(shell.$('.angles-box'), { sequence, kind, angles, lang }, (next) => {
    angles = next;
    update();
  });
  // sideways drags turn about the first axis of the sequence, up/down about the second (as the sliders do)
  view.enableObjectDrag([body], (dx, dy) => euler.dragBy(dx, dy));

  /** the marked points: one on the axis, two off it, all from the core's axis and cross-product matrix */
  function markedPoints(u) {
    const U = core.crossMatrix(u);
    // u × e for the unit axis e least aligned with u: a direction ⟂ u that is never zero
    const least = [0, 1, 2].reduce((best, i) => (Math.abs(u[i]) < Math.abs(u[best]) ? i : best), 0);
    const w = core.matApply(
      U,
      [0, 1, 2].map((i) => (i === least ? 1 : 0)),
    );
    const across = w.map((c) => (0.85 * c) / norm(w));
    const heights = [0.15, -0.4];
    let off = 0;
    return [0, 1, 2].map((i) => {
      if (i === onAxis) return u.map((c) => 0.9 * c);
      const k = off++;
      const turned = core.matApply(core.matrixFromAxisAngle(u, (2 * Math.PI * (k + 1)) / 3), across);
      return turned.map((c, j) => c + heights[k] * u[j]);
    });
  }

  function clear() {
    for (const child of [...drawn.children]) {
      drawn.remove(child);
      disposeObject(child);
    }
  }

  function update() {
    const R = core.matrixFromEuler(sequence, kind, angles.map(degToRad));
    const { axis: u, angle } = core.axisAngleFromMatrix(R);
    setObjectRotation(body, R);
    const points = markedPoints(u);
    points.forEach((p, i) => markers[i].position.set(...p));
    const images = points.map((p) => core.matApply(R, p));
    const identity = angle < IDENTITY;

    if (prediction.revealed) {
      const moved = images.map((image, i) => norm(image.map((c, j) => c - points[i][j])));
      const still = moved.indexOf(Math.min(...moved));
      prediction.judge(identity || String(still) === prediction.committed);
    }
    revealed.dataset.reveal = prediction.revealed ? 'shown' : 'hidden';
    clear();
    if (prediction.revealed) {
      const rotationBy = (phi) => core.matrixFromAxisAngle(u, phi);
      drawn.add(
        makeSegment(
          u.map((c) => -1.5 * c),
          u.map((c) => 1.5 * c),
          { color: ACCENT, radius: 0.012 },
        ),
        makeArrow(u, { length: 1.25, radius: 0.03, color: ACCENT }),
      );
      points.forEach((p, i) => {
        if (i === onAxis) return;
        const image = makePoint({ label: `${NAMES[i]}′`, color: POINT_COLORS[i], radius: 0.045 });
        image.position.set(...images[i]);
        drawn.add(
          makeOrbit(rotationBy, core.matApply, p, { color: POINT_COLORS[i], opacity: 0.45 }),
          makeOrbit(rotationBy, core.matApply, p, { to: angle, samples: 36, color: ACCENT }),
          image,
        );
      });
    }

    const U = core.crossMatrix(u);
    const Ru = core.matApply(R, u);
    readout('axis-angle').textContent = identity
      ? t('rotationAxis.identity', language)
      : t('rotationAxis.axisAngle', language, {
          axis: formatVector(u, language),
          angle: `${formatNumber(radToDeg(angle), language, 2)}°`,
        });
    readout('fixed').textContent = t('rotationAxis.fixed', language, {
      error: formatError(norm(Ru.map((c, i) => c - u[i])), language),
    });
    const rows = points.map((p, i) => {
      const before = norm(core.matApply(U, p));
      const after = norm(core.matApply(U, images[i]));
      const along = dot(
        images[i].map((c, j) => c - p[j]),
        u,
      );
      readout(`point-${i}`).textContent = t('rotationAxis.point', language, {
        name: NAMES[i],
        before: formatNumber(before, language),
        after: formatNumber(after, language),
        along: formatNumber(along, language),
      });
      return { point: p, image: images[i], distance: [before, after], along };
    });
    revealed.dataset.values = JSON.stringify({ matrix: R, axis: u, angle, onAxis, points: rows });
    view.requestRender();
    save({ angles: [...angles] });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    euler.setLanguage(next);
    prediction.setLanguage(next);
    update();
  }

  setLanguage(lang);
  return { setLanguage, destroy: shell.destroy };
}
