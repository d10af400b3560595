import { makeFrameAxes } from '../../scene/frame-axes.js';
import { makeAsymmetricBody } from '../../scene/body.js';
import { makeGhostBody } from '../../scene/ghost.js';
import { setObjectRotation } from '../../scene/adapter.js';
import { mountEulerAngles } from '../../controls/euler-angle-input/euler-angle-input.js';
import { GreatCircle } from '../../controls/great-circle/great-circle.js';
import { Prediction } from '../../controls/prediction/prediction.js';
import { StepGoal } from '../../controls/step-goal/step-goal.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { degToRad, radToDeg } from '../../controls/format/units.js';
import { formatNumber } from '../../controls/format/format.js';
import { formatVector } from '../../controls/format/format-vector.js';
import { PROPER_EULER_SEQUENCES } from '../../core/euler-sequences.js';
import { t } from '../../i18n/i18n.js';
import './rotation-distance.css';

/** the bodies' places in the scene */
const LEFT = [-0.95, 0, 0];
const RIGHT = [0.95, 0, 0];
/** the answer's threshold: closer than this (degrees), the rotations are "close" */
const CLOSE_DEG = 30;
/** below this (radians) the two triples give one rotation */
const SAME = 1e-9;
const PRESETS = ['wrap', 'lock', 'far'];

const degrees = (value, lang, digits = 1) => `${formatNumber(value, lang, digits)}°`;

/**
 * How far apart two rotations are: R₁ and R₂ set by Euler angles (core.matrixFromEuler, core.quatFromEuler); their
 * distance is the angle of the one turn R₁ᵀR₂ that takes one to the other (core.axisAngleFromMatrix), which is also
 * 2 acos |q₁·q₂| (core.geodesicAngle, the same for q₂ and −q₂): twice the shortest arc of S³ from q₁ to ±q₂, drawn on
 * the great circle through q₁ and q₂. Beside it the naive Euclidean distance of the two triples, which can be huge for
 * two close rotations (angles either side of ±180°, or near the lock where a whole family of triples gives one
 * rotation). The student first says whether the rotations are close; the distance stays hidden until then.
 * Props and their defaults: props.js. Saved: { angles1, angles2, done }.
 */
export function mount(host, { core, props, lang, saved, save }) {
  let done = saved?.done === true;
  const { sequence, kind } = props;
  let angles1 = props.angles1;
  let angles2 = props.angles2;
  let language = lang;

  const shell = widgetShell(host, {
    name: 'rotation-distance',
    title: 'rotationDistance.title',
    hint: 'rotationDistance.hint',
    sceneLabel: 'rotationDistance.scene',
    camera: [0, -3.6, 1.6],
    layout: `
    <div class="goal-box"></div>
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <div class="distance-presets"><span data-label="presets"></span>${PRESETS.map(
      (name) => `<button type="button" data-preset="${name}"></button>`,
    ).join('')}</div>
    <div class="distance-inputs">
      <div data-body="1"><p class="distance-heading" data-label="first"></p></div>
      <div data-body="2"><p class="distance-heading" data-label="second"></p></div>
    </div>
    <p class="readout-line" data-readout="naive"></p>
    <div class="prediction-box"></div>
    <div class="distance-s3" data-reveal="hidden">
      <figure class="distance-circle"><div class="circle-slot"></div><figcaption data-label="caption"></figcaption></figure>
      <div class="distance-numbers">
        <p class="readout-formula" data-readout="quats"></p>
        <p class="readout-line" data-readout="dot"></p>
        <p class="readout-line" data-readout="geodesic"></p>
        <p class="readout-line" data-readout="ratio"></p>
        <label class="distance-along"><span data-label="along"></span>
          <input type="range" data-input="along" min="0" max="100" step="1" value="0"></label>
        <p class="readout-line" data-readout="along"></p>
      </div>
    </div>`,
  });
  const readout = (name) => shell.$(`[data-readout="${name}"]`);
  const s3 = shell.$('.distance-s3');

  const { view } = shell;
  const bodies = [makeAsymmetricBody(), makeAsymmetricBody()];
  const frames = [LEFT, RIGHT].map((at, i) => {
    const axes = makeFrameAxes({ index: String(i + 1), labelHeight: 0.18, opacity: 0.45 });
    axes.position.set(...at);
    return axes;
  });
  // the rotation part way along the geodesic from R₁ to R₂ (core.slerp), travelling from one body to the other
  const between = makeGhostBody({ color: 0x1f6fd1, opacity: 0.4 });
  view.scene.add(...frames, ...bodies, between);
  let along = 0;
  const alongInput = shell.$('[data-input="along"]');
  alongInput.addEventListener('input', () => {
    along = Number(alongInput.value) / 100;
    update();
  });

  const circle = new GreatCircle({ name: 'geodesic' });
  shell.$('.circle-slot').append(circle.element);

  const inputs = [
    mountEulerAngles(shell.$('[data-body="1"]'), { sequence, kind, angles: angles1, lang }, (next) => {
      angles1 = next;
      update();
    }),
    mountEulerAngles(shell.$('[data-body="2"]'), { sequence, kind, angles: angles2, lang }, (next) => {
      angles2 = next;
      update();
    }),
  ];

  /** the Euclidean distance of the two triples, degrees: the naive measure this widget argues against */
  const naiveDistance = () => Math.hypot(...angles1.map((a, i) => a - angles2[i]));

  const prediction = new Prediction({
    lang,
    name: 'close-or-far',
    question: (l) => t('rotationDistance.question', l, { distance: degrees(naiveDistance(), l) }),
    choices: [
      { value: 'near', label: 'rotationDistance.near' },
      { value: 'far', label: 'rotationDistance.far' },
    ],
    onCommit: () => update(),
    onReset: () => update(),
  });
  shell.$('.prediction-box').append(prediction.element);
  // the step's goal, when the lesson gives it here: reached once the student has guessed and seen the result
  const stepGoal = props.goal ? new StepGoal({ lang, text: props.goal }) : null;
  if (stepGoal) shell.$('.goal-box').append(stepGoal.element);

  for (const button of shell.$$('[data-preset]')) {
    button.addEventListener('click', () => {
      const [a1, a2] = preset(button.dataset.preset);
      inputs[0].show(a1);
      inputs[1].show(a2);
      angles1 = inputs[0].value;
      angles2 = inputs[1].value;
      prediction.reset();
    });
  }

  /**
   * The examples' triples, degrees. Near the lock (middle angle 2° from it), the second triple moves both outer
   * angles by 60°, in the direction that keeps the rotation nearly the same: of the two directions, the core's
   * geodesic angle picks the closer one (which depends on the sequence and kind).
   */
  function preset(name) {
    if (name === 'wrap')
      return [
        [170, 20, 30],
        [-170, 20, 30],
      ];
    if (name === 'far')
      return [
        [10, 20, 30],
        [100, -50, 120],
      ];
    const middle = PROPER_EULER_SEQUENCES.includes(sequence) ? 2 : 88;
    const first = [40, middle, 10];
    const quat = (angles) => core.quatFromEuler(sequence, kind, angles.map(degToRad));
    const candidates = [
      [100, middle, 70],
      [100, middle, -50],
    ];
    const distance = (angles) => core.geodesicAngle(quat(first), quat(angles));
    return [first, distance(candidates[0]) < distance(candidates[1]) ? candidates[0] : candidates[1]];
  }

  function update() {
    const R1 = core.matrixFromEuler(sequence, kind, angles1.map(degToRad));
    const R2 = core.matrixFromEuler(sequence, kind, angles2.map(degToRad));
    const q1 = core.quatFromEuler(sequence, kind, angles1.map(degToRad));
    const q2 = core.quatFromEuler(sequence, kind, angles2.map(degToRad));
    setObjectRotation(bodies[0], R1, LEFT);
    setObjectRotation(bodies[1], R2, RIGHT);
    const geodesic = core.geodesicAngle(q1, q2);
    const relative = core.axisAngleFromMatrix(core.matMul(core.matTranspose(R1), R2)).angle;
    // q₁·q₂ is the real part of q₁* q₂ (the quaternion of R₁ᵀR₂)
    const dot = core.quatMultiply(core.quatConjugate(q1), q2)[0];
    const naive = naiveDistance();

    readout('naive').textContent = t('rotationDistance.naive', language, {
      distance: degrees(naive, language),
    });
    prediction.setLanguage(language); // the question quotes the triples' distance
    readout('quats').textContent = t('rotationDistance.quats', language, {
      q1: formatVector(q1, language),
      q2: formatVector(q2, language),
    });
    readout('dot').textContent = t('rotationDistance.dot', language, { dot: formatNumber(dot, language, 4) });
    readout('geodesic').textContent = t('rotationDistance.geodesic', language, {
      geodesic: degrees(radToDeg(geodesic), language, 2),
      relative: degrees(radToDeg(relative), language, 2),
    });
    readout('ratio').textContent =
      geodesic < SAME
        ? t('rotationDistance.same', language)
        : t('rotationDistance.ratio', language, {
            ratio: formatNumber(naive / radToDeg(geodesic), language, 1),
          });

    // the plane of q₁ and q₂: e₁ = q₁, e₂ the unit part of q₂ across q₁; q₂ sits at (q₁·q₂, |q₂ − (q₁·q₂) q₁|)
    const across = Math.sqrt(Math.max(0, 1 - dot * dot));
    const at2 = Math.atan2(across, dot);
    const nearer = dot >= 0 ? at2 : at2 - Math.PI; // the arc to q₂, or to −q₂ when it is shorter
    // part way along: slerp(q₁, q₂, t) takes the short way, to q₂ or −q₂, at a constant rate
    const qt = core.slerp(q1, q2, along);
    const fromFirst = core.geodesicAngle(q1, qt);
    const toSecond = core.geodesicAngle(qt, q2);
    setObjectRotation(
      between,
      core.matrixFromQuat(qt),
      LEFT.map((c, i) => c + along * (RIGHT[i] - c)),
    );
    between.visible = prediction.revealed && along > 0 && along < 1;
    alongInput.value = String(Math.round(along * 100));
    alongInput.setAttribute('aria-valuetext', String(Math.round(along * 100)));
    readout('along').textContent = t('rotationDistance.along', language, {
      t: formatNumber(along, language, 2),
      from: degrees(radToDeg(fromFirst), language, 2),
      to: degrees(radToDeg(toSecond), language, 2),
    });

    circle.draw({
      axes: { e1: '', e2: '' }, // q₁ and its opposite are named as points
      arcs: [{ from: 0, to: nearer, kind: 'geodesic' }],
      points: [
        { name: '−q₁', at: [-1, 0], kind: 'muted' },
        { name: '−q₂', at: [-dot, -across], kind: 'hollow' },
        { name: 'q₁', at: [1, 0], kind: 'filled' },
        { name: 'q₂', at: [dot, across], kind: 'filled' },
        ...(along > 0 && along < 1
          ? [{ name: 'q(t)', at: [Math.cos(along * nearer), Math.sin(along * nearer)], kind: 'hollow' }]
          : []),
      ],
    });

    if (prediction.revealed) {
      prediction.judge((prediction.committed === 'near') === radToDeg(geodesic) < CLOSE_DEG);
    }
    s3.dataset.reveal = prediction.revealed ? 'shown' : 'hidden';
    s3.dataset.values = JSON.stringify({
      angles1,
      angles2,
      q1,
      q2,
      dot,
      geodesic,
      relative,
      naive,
      arc: nearer,
      along,
      qt,
      fromFirst,
      toSecond,
    });
    view.requestRender();
    if (prediction.revealed) done = true;
    stepGoal?.setDone(done);
    save({ angles1: [...angles1], angles2: [...angles2], done });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    inputs.forEach((input) => input.setLanguage(next));
    const labels = {
      presets: 'rotationDistance.presets',
      first: 'rotationDistance.first',
      second: 'rotationDistance.second',
      caption: 'rotationDistance.caption',
      along: 'rotationDistance.alongLabel',
    };
    for (const [name, key] of Object.entries(labels))
      shell.$(`[data-label="${name}"]`).textContent = t(key, next);
    const presetWords = {
      wrap: 'rotationDistance.preset.wrap',
      lock: 'rotationDistance.preset.lock',
      far: 'rotationDistance.preset.far',
    };
    for (const button of shell.$$('[data-preset]'))
      button.textContent = t(presetWords[button.dataset.preset], next);
    circle.setLabel(t('rotationDistance.circle', next));
    alongInput.setAttribute('aria-label', t('rotationDistance.alongSpoken', next));
    update();
  }

  setLanguage(lang);
  return { setLanguage, destroy: shell.destroy };
}
