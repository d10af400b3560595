import { Group } from 'three';
import { makeFrameAxes } from '../../scene/frame-axes.js';
import { makeAsymmetricBody } from '../../scene/body.js';
import { makeArrow } from '../../scene/arrow.js';
import { makePoint, makeDashedLine } from '../../scene/point-marker.js';
import { makeUnitSphere } from '../../scene/unit-sphere.js';
import { makeTextSprite } from '../../scene/text-sprite.js';
import { makePolyline } from '../../scene/polyline.js';
import { disposeObject } from '../../scene/angle-arc.js';
import { ACCENT } from '../../scene/colors.js';
import { setObjectRotation } from '../../scene/adapter.js';
import { AngleInput } from '../../controls/angle-input/angle-input.js';
import { Prediction } from '../../controls/prediction/prediction.js';
import { twoScenesShell } from '../../controls/two-scenes/two-scenes.js';
import { degToRad, radToDeg } from '../../controls/format/units.js';
import { formatNumber } from '../../controls/format/format.js';
import { formatVector } from '../../controls/format/format-vector.js';
import { renderTex } from '../../content/tex.js';
import { t } from '../../i18n/i18n.js';

const TURN = 2 * Math.PI;
/** the parallels drawn, rotation angles in degrees (180°, the equator, in the accent colour) */
const PARALLELS = [45, 90, 135, 180, 225, 270, 315];
/** the meridians drawn: axes of the plane z = 0 every 30° */
const MERIDIANS = 12;
const R_PLUS = 0x1f5fd6;
const R_MINUS = 0x8e44ad;
/** the answers and their words */
const ANSWERS = {
  north: 'rotationGlobe.north',
  equator: 'rotationGlobe.equator',
  south: 'rotationGlobe.south',
};
/** |w| above this is a pole */
const POLE = 1 - 1e-9;

/**
 * The slide "Espace des rotations : idée intuitive" drawn as it describes it: a globe whose North pole is the
 * identity, whose parallels are the rotations of one angle (R⁺ above the equator, R⁻ below) and whose meridians are
 * the axes. It is the part of S³ of the next step seen through three of its four numbers: for an axis u of the plane
 * z = 0, the core's q = quatFromAxisAngle(u, θ) = (cos θ/2, sin θ/2 u) has z = 0 and (x, y, w) on the unit sphere, at
 * the angular distance θ/2 from the North pole (core.angleFromQuatByAtan2(q) / 2). The student turns θ from 0 to
 * 360° and guesses where the full turn lands; then the opposite point −q, the same rotation
 * (core.geodesicAngle(q, −q) = 0), and the South pole as the identity again are shown.
 * Props and their defaults: props.js. Saved: { angle, azimuth, done }.
 */
export function mount(host, { core, props, lang, saved, save }) {
  const { goal } = props;
  let angle = props.angle;
  let azimuth = props.azimuth;
  let language = lang;
  let done = saved?.done === true;

  const frame = twoScenesShell(host, {
    name: 'rotation-globe',
    title: 'rotationGlobe.title',
    hint: 'rotationGlobe.hint',
    lang,
    goal,
    scenes: [
      {
        key: 'body',
        title: 'rotationGlobe.bodyTitle',
        label: 'rotationGlobe.bodyScene',
        camera: [3.2, 2.3, 1.8],
      },
      {
        key: 'globe',
        title: 'rotationGlobe.globeTitle',
        label: 'rotationGlobe.globeScene',
        camera: [2.45, 1.8, 1.05],
      },
    ],
    readouts: `
        <p class="readout-formula" data-readout="quat"></p>
        <p class="readout-line" data-readout="point"></p>`,
    revealed: `
          <p class="readout-line" data-readout="twin"></p>
          <p class="readout-line" data-readout="south"></p>`,
  });
  const { shell, revealed, readout, stepGoal } = frame;
  const [bodyView, globeView] = frame.views;

  /** the axis of the plane z = 0 at `degrees` from x: Rz(φ) x, from the core */
  const axisAt = (degrees) => core.matApply(core.rotationZ(degToRad(degrees)), [1, 0, 0]);
  /** the point of the globe of the rotation by θ (radians) about u: (x, y, w) of the core's q */
  const globePoint = (u, theta) => {
    const q = core.quatFromAxisAngle(u, theta);
    return [q[1], q[2], q[0]];
  };

  const body = makeAsymmetricBody();
  const axisArrow = new Group();
  bodyView.scene.add(makeFrameAxes({ labelHeight: 0.24 }), body, axisArrow);

  // the globe: meridians (axes), parallels (angles), poles and labels, all from the core's quaternions
  globeView.scene.add(makeUnitSphere({ opacity: 0.05 }));
  for (let j = 0; j < MERIDIANS; j++) {
    const u = axisAt((360 * j) / MERIDIANS);
    const points = Array.from({ length: 73 }, (_, k) => globePoint(u, (TURN * k) / 72));
    globeView.scene.add(makePolyline(points, { color: 0x9aa0a6, opacity: 0.55 }));
  }
  for (const degrees of PARALLELS) {
    const points = Array.from({ length: 73 }, (_, k) => globePoint(axisAt(5 * k), degToRad(degrees)));
    const color = degrees === 180 ? ACCENT : degrees < 180 ? R_PLUS : R_MINUS;
    globeView.scene.add(makePolyline(points, { color, opacity: degrees === 180 ? 1 : 0.6 }));
    if (degrees % 90 === 0) {
      const label = makeTextSprite(`${degrees}°`, '#55575f', 0.13);
      label.position.set(...globePoint(axisAt(-90), degToRad(degrees)).map((c) => c * 1.1));
      globeView.scene.add(label);
    }
  }
  const north = makeTextSprite('I (0°)', '#2b2b33', 0.15);
  north.position.set(0, 0, 1.18);
  const south = makeTextSprite('I (360°)', '#2b2b33', 0.15);
  south.position.set(0, 0, -1.18);
  const rPlus = makeTextSprite('R+', '#1f5fd6', 0.16);
  rPlus.position.set(0, -1.3, 0.55);
  const rMinus = makeTextSprite('R−', '#8e44ad', 0.16);
  rMinus.position.set(0, -1.3, -0.55);
  const marker = makePoint({ label: 'q', color: R_PLUS, labelColor: '#1f5fd6', radius: 0.05 });
  const twin = makePoint({ label: '−q', color: 0x55575f, radius: 0.045 });
  const drawn = new Group(); // the meridian travelled, and after the guess the line to −q
  globeView.scene.add(north, south, rPlus, rMinus, marker, twin, drawn);

  const prediction = new Prediction({
    lang,
    name: 'full-turn',
    question: 'rotationGlobe.question',
    choices: Object.entries(ANSWERS).map(([value, label]) => ({ value, label })),
    onCommit: () => update(),
    onReset: () => update(),
  });
  shell.$('.prediction-box').append(prediction.element);

  const angleInput = new AngleInput({
    labelHtml: renderTex('\\theta'),
    labelText: 'θ',
    spoken: (l) => t('rotationGlobe.angleSpoken', l),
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
  const azimuthInput = new AngleInput({
    labelHtml: '',
    lang,
    value: azimuth,
    name: 'azimuth',
    spoken: (l) => t('rotationGlobe.azimuthSpoken', l),
    onChange: (degrees) => {
      azimuth = degrees;
      update();
    },
  });
  shell.$('.angles-box').append(angleInput.element, azimuthInput.element);

  const where = (w) => (w > POLE ? 'north' : w < -POLE ? 'south' : 'equator');

  function update() {
    const u = axisAt(azimuth);
    const theta = degToRad(angle);
    const q = core.quatFromAxisAngle(u, theta);
    const minusQ = q.map((c) => -c);
    const point = [q[1], q[2], q[0]];
    const polar = core.angleFromQuatByAtan2(q) / 2;
    setObjectRotation(body, core.matrixFromQuat(q));
    for (const child of [...axisArrow.children]) {
      axisArrow.remove(child);
      disposeObject(child);
    }
    axisArrow.add(makeArrow(u, { length: 1.3, radius: 0.025, color: ACCENT }));
    bodyView.requestRender();

    // where the core puts the full turn: the answer the guess is judged by
    const full = core.quatFromAxisAngle(u, TURN);
    const answer = where(full[0]);
    if (prediction.revealed) prediction.judge(prediction.committed === answer);
    revealed.dataset.reveal = prediction.revealed ? 'shown' : 'hidden';

    marker.position.set(...point);
    twin.visible = prediction.revealed;
    twin.position.set(minusQ[1], minusQ[2], minusQ[0]);
    for (const child of [...drawn.children]) {
      drawn.remove(child);
      disposeObject(child);
    }
    const travelled = Math.max(1, Math.ceil(angle / 5));
    drawn.add(
      makePolyline(
        Array.from({ length: travelled + 1 }, (_, k) => globePoint(u, (theta * k) / travelled)),
        { color: ACCENT },
      ),
    );
    if (prediction.revealed)
      drawn.add(makeDashedLine(point, [minusQ[1], minusQ[2], minusQ[0]], { color: 0x55575f, opacity: 0.7 }));
    globeView.requestRender();

    const gapTwin = core.geodesicAngle(q, minusQ);
    const gapFull = core.geodesicAngle(full, [1, 0, 0, 0]);
    const other = core.angleFromQuatByAtan2(minusQ);
    const degreesText = (radians) => `${formatNumber(radToDeg(radians), language, 2)}°`;
    readout('quat').textContent = t('rotationGlobe.quat', language, { q: formatVector(q, language) });
    readout('point').textContent = t('rotationGlobe.point', language, {
      point: formatVector(q.slice(0, 3), language),
      polar: degreesText(polar),
      theta: degreesText(2 * polar),
    });
    readout('twin').textContent = t('rotationGlobe.twin', language, {
      q: formatVector(minusQ, language),
      other: degreesText(other),
      gap: degreesText(gapTwin),
    });
    readout('south').textContent = t('rotationGlobe.south360', language, {
      q: formatVector(full, language),
      gap: degreesText(gapFull),
    });

    if (prediction.revealed && angle > 180) done = true;
    stepGoal?.setDone(done);
    revealed.dataset.values = JSON.stringify({
      axis: u,
      q,
      point,
      polar,
      minusQ,
      other,
      gapTwin,
      full,
      gapFull,
      answer,
    });
    save({ angle, azimuth, done });
  }

  function setLanguage(next) {
    language = next;
    frame.setLanguage(next);
    angleInput.setLabel(
      `${renderTex('\\theta')} — ${t('rotationGlobe.angleLabel', next)}`,
      t('rotationGlobe.angleLabel', next),
    );
    azimuthInput.setLabel(
      `${renderTex('\\varphi')} — ${t('rotationGlobe.azimuth', next)}`,
      t('rotationGlobe.azimuth', next),
    );
    angleInput.setLanguage(next);
    azimuthInput.setLanguage(next);
    prediction.setLanguage(next);
    update();
  }

  setLanguage(lang);
  return { setLanguage, destroy: shell.destroy };
}
