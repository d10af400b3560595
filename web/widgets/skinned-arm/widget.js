import { Group } from 'three';
import { AngleInput } from '../../controls/angle-input/angle-input.js';
import { Prediction } from '../../controls/prediction/prediction.js';
import { StepGoal } from '../../controls/step-goal/step-goal.js';
import { widgetShell } from '../../controls/widget-shell/widget-shell.js';
import { degToRad } from '../../controls/format/units.js';
import { formatNumber } from '../../controls/format/format.js';
import { renderTex } from '../../content/tex.js';
import { t } from '../../i18n/i18n.js';
import { ARM, armMesh, drawnArm, fillWorkspace, poseArm, ringArea } from '../../scene/skinned-mesh.js';
import './skinned-arm.css';

const SEGMENTS = 48;
const X = [1, 0, 0];
const Z = [0, 0, 1];
/** LBS's joint keeps less than this share of its rest area at a half-turn: "collapses" */
const COLLAPSED = 0.05;
const LBS_COLOR = 0xe08a00;
const DLB_COLOR = 0x1f5fd6;
/** the vertices whose numbers the widget shows in data-values (a few along the arm, for the tests) */
const SAMPLE_RINGS = [0, 0.4, 0.5, 0.6, 1];

/**
 * Lesson 7's candy wrapper: one arm mesh (web/scene/skinned-mesh.js), two bones, drawn twice, deformed by the core's
 * skinning batch (core.skinning) on every change, by LBS on the left and by DLB on the right. The forearm is turned
 * about the elbow by q = bend(z) · twist(x) (the twist first, about the forearm's own axis). The elbow's
 * cross-section of each arm is read out against its rest area; at a half-turn twist LBS's falls to nothing. The
 * student first says what LBS does to the wrist at a half turn; the areas stay hidden until then.
 * Props and their defaults: props.js. Saved: { twistDeg, bendDeg, done }.
 */
export function mount(host, { core, props, lang, saved, save }) {
  let done = saved?.done === true;
  let twistDeg = props.twistDeg;
  let bendDeg = props.bendDeg;
  let language = lang;
  let lastMs = 0;

  const shell = widgetShell(host, {
    name: 'skinned-arm',
    title: 'skinnedArm.title',
    hint: 'skinnedArm.hint',
    sceneLabel: 'skinnedArm.scene',
    camera: [0, -4.4, 0.5],
    layout: `
    <div class="goal-box"></div>
    <div class="scene-box"></div>
    <p class="scene-hint"></p>
    <div class="arm-controls">
      <div class="angle-slot" data-slot="twist"></div>
      <div class="angle-slot" data-slot="bend"></div>
      <button type="button" data-action="half-turn"></button>
    </div>
    <p class="readout-line" data-readout="mesh"></p>
    <div class="prediction-box"></div>
    <div class="arm-areas" data-reveal="hidden">
      <p class="readout-line" data-readout="lbs"></p>
      <p class="readout-line" data-readout="dlb"></p>
      <p class="readout-line" data-readout="why"></p>
    </div>`,
  });
  const readout = (name) => shell.$(`[data-readout="${name}"]`);
  const areas = shell.$('.arm-areas');

  const mesh = armMesh({ rings: props.rings, segments: SEGMENTS });
  const ws = core.skinning.workspace({ vertices: mesh.vertices, bonesPerVertex: 2, bones: 2 });
  fillWorkspace(ws, mesh);
  shell.onDestroy(() => ws.free());
  const restArea = ringArea(mesh.rest, mesh, mesh.jointRing);

  // The mesh's x (along the arm) drawn upwards, its z (the bend's axis) towards the viewer's depth: the arm stands,
  // and bends within the picture.
  const { view } = shell;
  const lbsArm = drawnArm(mesh, LBS_COLOR);
  const dlbArm = drawnArm(mesh, DLB_COLOR);
  const place = (arm, x) => {
    const g = new Group();
    g.add(arm.object);
    // mesh x → world z, mesh y → world x, mesh z → world y (a cyclic permutation: a rotation)
    g.matrixAutoUpdate = false;
    g.matrix.set(0, 1, 0, x, 0, 0, 1, 0, 1, 0, 0, -ARM.length / 2, 0, 0, 0, 1);
    return g;
  };
  view.scene.add(place(lbsArm, -0.95), place(dlbArm, 0.95));
  shell.onDestroy(() => (lbsArm.dispose(), dlbArm.dispose()));

  const angleInput = (name, value, min, max, spoken) =>
    new AngleInput({
      labelHtml: renderTex(name === 'twist' ? '\\tau' : '\\beta'),
      labelText: name === 'twist' ? 'τ' : 'β',
      spoken: (l) => t(spoken, l),
      lang,
      value,
      min,
      max,
      name,
      onChange: (degrees) => {
        if (name === 'twist') twistDeg = degrees;
        else bendDeg = degrees;
        update();
      },
    });
  const twistInput = angleInput('twist', twistDeg, -180, 180, 'skinnedArm.twist');
  const bendInput = angleInput('bend', bendDeg, -135, 135, 'skinnedArm.bend');
  shell.$('[data-slot="twist"]').append(twistInput.element);
  shell.$('[data-slot="bend"]').append(bendInput.element);
  shell.$('[data-action="half-turn"]').addEventListener('click', () => {
    twistDeg = 180;
    twistInput.show(twistDeg);
    update();
  });

  const prediction = new Prediction({
    lang,
    name: 'half-turn-wrist',
    question: 'skinnedArm.question',
    choices: [
      { value: 'keeps', label: 'skinnedArm.keeps' },
      { value: 'collapses', label: 'skinnedArm.collapses' },
      { value: 'swells', label: 'skinnedArm.swells' },
    ],
    onCommit: () => update(),
    onReset: () => update(),
  });
  shell.$('.prediction-box').append(prediction.element);
  const stepGoal = props.goal ? new StepGoal({ lang, text: props.goal }) : null;
  if (stepGoal) shell.$('.goal-box').append(stepGoal.element);

  /** The forearm's quaternion for a twist and a bend (degrees): the twist about x first, then the bend about z. */
  const forearm = (twist, bend) =>
    core.quatMultiply(core.quatFromAxisAngle(Z, degToRad(bend)), core.quatFromAxisAngle(X, degToRad(twist)));

  /** What LBS does to the elbow at a half-turn twist (with no bend), by the core's numbers: the prediction's answer. */
  function halfTurnAnswer() {
    poseArm(core, ws, mesh, forearm(180, 0));
    const share = ringArea(ws.run('lbs'), mesh, mesh.jointRing) / restArea;
    return share < COLLAPSED ? 'collapses' : share > 1 + COLLAPSED ? 'swells' : 'keeps';
  }

  const answer = halfTurnAnswer();

  function update() {
    const q = forearm(twistDeg, bendDeg);
    const bone = poseArm(core, ws, mesh, q);
    const start = performance.now();
    const lbs = ws.run('lbs');
    const dlb = ws.run('dlb');
    lastMs = performance.now() - start;
    lbsArm.draw(lbs);
    dlbArm.draw(dlb);
    const lbsShare = ringArea(lbs, mesh, mesh.jointRing) / restArea;
    const dlbShare = ringArea(dlb, mesh, mesh.jointRing) / restArea;
    readout('mesh').textContent = t('skinnedArm.mesh', language, {
      vertices: formatNumber(mesh.vertices, language, 0),
      ms: formatNumber(lastMs, language, 2),
    });
    readout('lbs').textContent = t('skinnedArm.areaLbs', language, {
      area: formatNumber(100 * lbsShare, language, 1),
    });
    readout('dlb').textContent = t('skinnedArm.areaDlb', language, {
      area: formatNumber(100 * dlbShare, language, 1),
    });
    const samples = SAMPLE_RINGS.map((f) => Math.round(f * (mesh.rings - 1)) * mesh.segments);
    const pick = (array, i, n) => Array.from(array.subarray(n * i, n * i + n));
    const ring = (array) => pick(array, mesh.jointRing, 3 * mesh.segments);
    areas.dataset.values = JSON.stringify({
      twistDeg,
      bendDeg,
      vertices: mesh.vertices,
      forearm: bone,
      restArea,
      lbsShare,
      dlbShare,
      joint: { rest: ring(mesh.rest), lbs: ring(ws.out('lbs')), dlb: ring(ws.out('dlb')) },
      samples: samples.map((i) => ({
        rest: pick(mesh.rest, i, 3),
        bones: pick(mesh.boneIndices, i, 2),
        weights: pick(mesh.weights, i, 2),
        lbs: pick(ws.out('lbs'), i, 3),
        dlb: pick(ws.out('dlb'), i, 3),
      })),
    });
    if (prediction.revealed) prediction.judge(prediction.committed === answer);
    areas.dataset.reveal = prediction.revealed ? 'shown' : 'hidden';
    view.requestRender();
    if (prediction.revealed) done = true;
    stepGoal?.setDone(done);
    save({ twistDeg, bendDeg, done });
  }

  function setLanguage(next) {
    language = next;
    shell.setLanguage(next);
    twistInput.setLanguage(next);
    bendInput.setLanguage(next);
    prediction.setLanguage(next);
    stepGoal?.setLanguage(next);
    shell.$('[data-action="half-turn"]').textContent = t('skinnedArm.halfTurn', next);
    readout('why').textContent = t('skinnedArm.why', next);
    update();
  }

  setLanguage(lang);
  if (!props.predict) {
    prediction.element.hidden = true;
    prediction.commit(answer);
  }
  return { setLanguage, destroy: shell.destroy };
}
