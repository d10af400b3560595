import { Group, Mesh, MeshBasicMaterial, SphereGeometry } from 'three';
import { makeFrameAxes } from '../../scene/frame-axes.js';
import { makeAsymmetricBody } from '../../scene/body.js';
import { makePoint, makeDashedLine } from '../../scene/point-marker.js';
import { makePointCloud } from '../../scene/point-cloud.js';
import { disposeObject } from '../../scene/angle-arc.js';
import { ACCENT } from '../../scene/colors.js';
import { setObjectRotation } from '../../scene/adapter.js';
import { mountEulerAngles } from '../../controls/euler-angle-input/euler-angle-input.js';
import { Prediction } from '../../controls/prediction/prediction.js';
import { twoScenesShell } from '../../controls/two-scenes/two-scenes.js';
import { degToRad, radToDeg } from '../../controls/format/units.js';
import { formatNumber } from '../../controls/format/format.js';
import { formatVector } from '../../controls/format/format-vector.js';
import { t } from '../../i18n/i18n.js';
import './hypersphere-projection.css';

/** projected points further than this from the centre are not drawn (−1 goes to infinity) */
const CLIP = 3;
/** a point of the draw is in the body's slice when its w is this close to the body's */
const SLICE = 0.03;
/**
 * The rotations near the body: the first NEAR_COUNT of the draw shrunk towards the identity, r^NEAR_POWER (the core's
 * quatPow of the canonical r: every angle scaled by 0.15, so all within 27° of the identity), then composed with q.
 */
const NEAR_COUNT = 600;
const NEAR_POWER = 0.15;
/** |p(−q)| this close to 1 is on the unit sphere */
const ON_SPHERE = 1e-9;
/** the shells drawn: the rotations by 90°, 180° (the unit sphere) and 270° */
const SHELLS = [90, 180, 270];
/** the answers and their words */
const ANSWERS = {
  inside: 'hypersphereProjection.inside',
  onSphere: 'hypersphereProjection.onSphere',
  outside: 'hypersphereProjection.outside',
};
const BODY = 0x1f5fd6;
const TWIN = 0x8e44ad;
/** the slice of the body's angle: green, apart from the blue and purple of the draw and the orange of the half turns */
const SLICE_COLOR = 0x00796b;

/**
 * A slice of equal angle, drawn as a faint solid sphere (a wireframe this size would hide the points).
 * @param {number} radius @param {number} color @param {number} opacity
 */
function makeShell(radius, color, opacity) {
  const material = new MeshBasicMaterial({ color, transparent: true, opacity, depthWrite: false });
  return new Mesh(new SphereGeometry(radius, 48, 24), material);
}

const lengthOf = (v) => Math.hypot(v[0], v[1], v[2]);
/** the core refuses to project the pole −1 (it goes to infinity): the same gap as its own */
const POLE_GAP = 1e-12;
const atPole = (q) => 1 + q[0] <= POLE_GAP;
/** the rotations of `quats4` (4 numbers each) that are not the pole −1 */
const projectable = (quats4) => {
  const kept = [];
  for (let i = 0; i < quats4.length / 4; i++) {
    const q = quats4.subarray(4 * i, 4 * i + 4);
    if (!atPole(q)) kept.push(...q);
  }
  return new Float64Array(kept);
};

/**
 * The hypersphere S³ of unit quaternions q = (w, v) = (cos θ/2, sin θ/2 u), seen through the stereographic projection
 * from the pole −1 onto w = 0 (core.stereographicFromQuat: p = v/(1 + w), |p| = tan θ/4): the identity at the centre,
 * the half turns on the unit sphere, −1 at infinity. Thousands of uniform rotations (core.batch.randomQuatsUniform,
 * projected by core.batch.stereographicFromQuats) fill it, blue where w > 0, purple where w < 0; those whose w is
 * the body's light the slice of its angle, a sphere. The body (Euler angles or a drag, core.quatFromEuler) is the
 * point q and the same rotation −q; around both, the rotations near the body (q r for the small r of the draw, by
 * the batch quatMultiply and projection, every change). The student first guesses where −q lies.
 * Props and their defaults: props.js. Saved: { angles, done }.
 */
export function mount(host, { core, props, lang, saved, save }) {
  const { sequence, kind, count, seed, goal } = props;
  let angles = props.angles;
  let language = lang;
  let done = saved?.done === true;

  const frame = twoScenesShell(host, {
    name: 'hypersphere-projection',
    title: 'hypersphereProjection.title',
    hint: 'hypersphereProjection.hint',
    lang,
    goal,
    scenes: [
      {
        key: 'body',
        title: 'hypersphereProjection.bodyTitle',
        label: 'hypersphereProjection.bodyScene',
        camera: [3.2, 2.3, 1.8],
      },
      {
        key: 'sphere',
        title: 'hypersphereProjection.sphereTitle',
        label: 'hypersphereProjection.sphereScene',
        camera: [5.4, 4.0, 3.0],
      },
    ],
    readouts: `
        <p class="readout-formula" data-readout="quat"></p>
        <p class="readout-line" data-readout="angle"></p>
        <p class="readout-line" data-readout="point"></p>
        <p class="readout-line" data-readout="slice"></p>`,
    revealed: `
          <p class="readout-line" data-readout="twin"></p>`,
  });
  const { shell, revealed, readout, stepGoal } = frame;
  const [bodyView, sphereView] = frame.views;

  const body = makeAsymmetricBody();
  bodyView.scene.add(makeFrameAxes({ labelHeight: 0.24 }), body);

  // The draw, once: n uniform rotations and their projections, from the core's batch functions.
  const quats = core.batch.randomQuatsUniform(count, seed);
  const projected = core.batch.stereographicFromQuats(quats);
  const shown = [];
  for (let i = 0; i < count; i++) if (lengthOf(projected.subarray(3 * i, 3 * i + 3)) <= CLIP) shown.push(i);
  const positionsOf = (indices) =>
    new Float64Array(indices.flatMap((i) => [...projected.subarray(3 * i, 3 * i + 3)]));
  // w ≥ 0 (angles up to 180°, inside the unit sphere) in blue, w < 0 (their opposites, outside) in purple
  const positive = shown.filter((i) => quats[4 * i] >= 0);
  const negative = shown.filter((i) => quats[4 * i] < 0);
  const cloudPlus = makePointCloud(positive.length, { color: BODY, size: 0.04, opacity: 0.35 });
  const cloudMinus = makePointCloud(negative.length, { color: TWIN, size: 0.04, opacity: 0.35 });
  cloudPlus.set(positionsOf(positive));
  cloudMinus.set(positionsOf(negative));
  sphereView.scene.add(cloudPlus.object, cloudMinus.object);

  // The shells: the slices of the rotations by 90°, 180° and 270° about any axis, of radius |p| for one of them.
  const shellRadii = SHELLS.map((degrees) =>
    lengthOf(core.stereographicFromQuat(core.quatFromAxisAngle([0, 0, 1], degToRad(degrees)))),
  );
  SHELLS.forEach((degrees, i) =>
    sphereView.scene.add(
      makeShell(shellRadii[i], degrees === 180 ? ACCENT : 0x9aa0a6, degrees === 180 ? 0.16 : 0.07),
    ),
  );

  // Rotations near the identity, from the draw: composed with q, they are the rotations near the body.
  const near = Math.min(NEAR_COUNT, count);
  const small = new Float64Array(4 * near);
  for (let i = 0; i < near; i++)
    small.set(core.quatPow(core.quatCanonical([...quats.subarray(4 * i, 4 * i + 4)]), NEAR_POWER), 4 * i);

  const markerQ = makePoint({ label: 'q', color: BODY, labelColor: '#1f5fd6', radius: 0.12 });
  const markerMinus = makePoint({ label: '−q', color: TWIN, labelColor: '#8e44ad', radius: 0.12 });
  const centre = makePoint({ label: 'I', radius: 0.035, color: 0x55575f });
  // the slice, the neighbourhoods of q and −q: their buffers rewritten on each change; the line q — −q rebuilt
  const sliceCloud = makePointCloud(shown.length, { color: SLICE_COLOR, size: 0.12, opacity: 1 });
  const nearCloud = makePointCloud(near, { color: BODY, size: 0.06, opacity: 0.9 });
  const twinCloud = makePointCloud(near, { color: TWIN, size: 0.06, opacity: 0.9 });
  const live = new Group();
  sphereView.scene.add(
    markerQ,
    markerMinus,
    centre,
    sliceCloud.object,
    nearCloud.object,
    twinCloud.object,
    live,
  );

  const prediction = new Prediction({
    lang,
    name: 'opposite-point',
    question: 'hypersphereProjection.question',
    choices: Object.entries(ANSWERS).map(([value, label]) => ({ value, label })),
    onCommit: () => update(),
    onReset: () => update(),
  });
  shell.$('.prediction-box').append(prediction.element);

  const euler = mountEulerAngles(shell.$('.angles-box'), { sequence, kind, angles, lang }, (next) => {
    angles = next;
    update();
  });
  bodyView.enableObjectDrag([body], (dx, dy) => euler.dragBy(dx, dy));

  /** the projections of `quats4` (4 numbers per rotation) that are within CLIP, as positions for a cloud */
  function projectedWithin(quats4) {
    const p = core.batch.stereographicFromQuats(quats4);
    const positions = [];
    for (let i = 0; i < p.length / 3; i++) {
      const point = p.subarray(3 * i, 3 * i + 3);
      if (lengthOf(point) <= CLIP) positions.push(...point);
    }
    return new Float64Array(positions);
  }

  function clear() {
    for (const child of [...live.children]) {
      live.remove(child);
      disposeObject(child);
    }
  }

  function update() {
    const q = core.quatFromEuler(sequence, kind, angles.map(degToRad));
    const minusQ = q.map((c) => -c);
    setObjectRotation(body, core.matrixFromQuat(q));
    bodyView.requestRender();

    const theta = core.angleFromQuatByAtan2(q);
    // q or −q is the pole −1 when the body is where it started: that one goes to infinity (null here)
    const p = atPole(q) ? null : core.stereographicFromQuat(q);
    const pMinus = atPole(minusQ) ? null : core.stereographicFromQuat(minusQ);
    const answer =
      pMinus === null || lengthOf(pMinus) > 1 + ON_SPHERE
        ? 'outside'
        : lengthOf(pMinus) < 1 - ON_SPHERE
          ? 'inside'
          : 'onSphere';
    if (prediction.revealed) prediction.judge(prediction.committed === answer);
    revealed.dataset.reveal = prediction.revealed ? 'shown' : 'hidden';

    markerQ.visible = p !== null && lengthOf(p) <= CLIP;
    if (p) markerQ.position.set(...p);
    markerMinus.visible = prediction.revealed && pMinus !== null && lengthOf(pMinus) <= CLIP;
    if (pMinus) markerMinus.position.set(...pMinus);

    // the slice of the body's angle: the drawn rotations whose w is the body's
    const slice = shown.filter((i) => Math.abs(quats[4 * i] - q[0]) < SLICE);
    // the rotations near the body, q r, and the same rotations −q r (the batch product, then the batch projection)
    const n = small.length / 4;
    const repeated = new Float64Array(4 * n);
    for (let i = 0; i < n; i++) repeated.set(q, 4 * i);
    const nearQ = core.batch.quatMultiply(repeated, small);
    const nearMinus = nearQ.map((c) => -c);

    sliceCloud.set(positionsOf(slice));
    nearCloud.set(projectedWithin(projectable(nearQ)));
    twinCloud.set(prediction.revealed ? projectedWithin(projectable(nearMinus)) : new Float64Array(0));
    clear();
    if (prediction.revealed && p && pMinus && lengthOf(pMinus) <= CLIP && lengthOf(p) <= CLIP)
      live.add(makeDashedLine(p, pMinus, { color: 0x55575f, opacity: 0.7 }));
    sphereView.requestRender();

    const degreesText = (radians) => `${formatNumber(radToDeg(radians), language, 2)}°`;
    const norm = core.quatNorm(q);
    readout('quat').textContent = t('hypersphereProjection.quat', language, {
      q: formatVector(q, language),
      norm2: formatNumber(norm * norm, language, 6),
    });
    readout('angle').textContent = t('hypersphereProjection.angle', language, { theta: degreesText(theta) });
    readout('point').textContent =
      p === null
        ? t('hypersphereProjection.qAtInfinity', language)
        : t('hypersphereProjection.point', language, {
            p: formatVector(p, language),
            length: formatNumber(lengthOf(p), language, 4),
          });
    // the slice w = −1 is the pole alone, at infinity: nothing to say of its radius
    readout('slice').textContent =
      p === null
        ? ''
        : t('hypersphereProjection.slice', language, {
            w: formatNumber(q[0], language, 3),
            theta: degreesText(theta),
            radius: formatNumber(lengthOf(p), language, 4),
            count: String(slice.length),
            total: String(count),
          });
    readout('twin').textContent =
      pMinus === null || p === null
        ? t(pMinus === null ? 'hypersphereProjection.atInfinity' : 'hypersphereProjection.atCentre', language)
        : t('hypersphereProjection.twin', language, {
            p: formatVector(pMinus, language),
            length: formatNumber(lengthOf(pMinus), language, 4),
            product: formatNumber(lengthOf(p) * lengthOf(pMinus), language, 4),
          });

    if (prediction.revealed) done = true;
    stepGoal?.setDone(done);
    revealed.dataset.values = JSON.stringify({
      q,
      minusQ,
      theta,
      p,
      pMinus,
      answer,
      count,
      drawn: shown.length,
      slice: slice.length,
      near: n,
      shellRadii,
    });
    save({ angles: [...angles], done });
  }

  function setLanguage(next) {
    language = next;
    frame.setLanguage(next);
    euler.setLanguage(next);
    prediction.setLanguage(next);
    update();
  }

  setLanguage(lang);
  return { setLanguage, destroy: shell.destroy };
}
