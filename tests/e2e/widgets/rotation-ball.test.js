import { describe, expect, it } from 'vitest';
import { canvasPixels } from '../browser.js';
import {
  anglesOf,
  deg,
  expectClose,
  field,
  itFitsBothSizesAndLanguages,
  json,
  lastSaved,
  pixelsAfter,
  setAngle,
  widgetTestbed,
} from './kit.js';
import { loadRotationCore } from '../../../web/core/rotation-core.js';

// The rotation-ball widget alone on its page: a body set by Euler angles and turned further about a fixed axis, its
// rotation vector θu as a point of the ball of radius π; the student guesses what the point does past 180°, then sees
// its trail jump across the ball. Every readout is compared with the rotation core computed here in node.

const NAME = 'rotation-ball';
const GOAL = {
  fr: 'Voir chaque rotation comme un point de la boule.',
  en: 'See each rotation as a point of the ball.',
};
const PROPS = {
  sequence: 'ZYZ',
  kind: 'intrinsic',
  angles: [0, 0, 0],
  turnAxis: [0, 0, 1],
  turn: 150,
  goal: GOAL,
};
const core = await loadRotationCore();
const TALL = { width: 1280, height: 1500 };
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;

/** the rotation the widget should show: R(turn, a) times the Euler orientation, from the core in node */
function expected(angles, turn, axis = [0, 0, 1]) {
  const start = core.matrixFromEuler('ZYZ', 'intrinsic', angles.map(deg));
  return core.matMul(core.matrixFromAxisAngle(axis, deg(turn)), start);
}

async function turnOf(widget) {
  return Number((await field(widget, 'turn').inputValue()).replace(',', '.'));
}

/** checks the widget's values against the core for what its fields show */
async function expectCoreValues(widget) {
  const values = await json(widget.locator('.revealed'));
  const R = expected(await anglesOf(widget), await turnOf(widget));
  expectClose(values.matrix, R);
  expectClose(values.vector, core.rotationVectorFromMatrix(R));
  const { angle } = core.axisAngleFromMatrix(R);
  expect(values.angle).toBeCloseTo(angle, 12);
  // the point is in the ball of radius π, at the distance θ from the centre
  expect(Math.hypot(...values.vector)).toBeCloseTo(angle, 12);
  expect(Math.hypot(...values.vector)).toBeLessThanOrEqual(Math.PI + 1e-12);
  return values;
}

describe('the rotation-ball widget', () => {
  it('puts R_z(150°) at (0, 0, 5π/6) and hides the trail until the student guesses', async () => {
    const { page, errors, widget } = await open();
    const prediction = widget.locator('[data-prediction="past-half-turn"]');
    expect(await prediction.getAttribute('data-state')).toBe('open');
    expect(await widget.locator('.revealed').isVisible()).toBe(false);
    const values = await expectCoreValues(widget);
    expectClose(values.vector, [0, 0, (150 * Math.PI) / 180], 12);
    expect(await widget.locator('[data-readout="angle"]').textContent()).toContain('150,00°');
    expect(await widget.locator('.step-goal').getAttribute('data-done')).toBe('false');
    expect(errors).toEqual([]);
    await page.close();
  });

  it('past 180° the point jumps to the opposite side while the body turns by 2°: the right guess is praised, the goal done', async () => {
    // a tall window, so that the scene stays on screen (and draws) while the fields below it are used
    const { page, errors, widget } = await open({ viewport: TALL });
    const canvas = widget.locator('canvas').nth(1);
    const prediction = widget.locator('[data-prediction="past-half-turn"]');
    await prediction.locator('button[data-value="jumps"]').click();
    expect(await prediction.getAttribute('data-correct')).toBe('true');
    expect(await widget.locator('.revealed').isVisible()).toBe(true);
    expect(await widget.locator('[data-readout="jump"]').textContent()).toContain('180°');

    const before = await canvasPixels(canvas);
    await setAngle(widget, 'turn', 190);
    const values = await expectCoreValues(widget);
    // R_z(190°) = R_z(−170°): the point (0, 0, −170° in radians), on the other side of the ball from R_z(170°)
    expectClose(values.vector, [0, 0, (-170 * Math.PI) / 180], 12);
    expect(await widget.locator('[data-readout="vector"]').textContent()).toContain('−2,967');
    expect(values.jumps).toHaveLength(1);
    const [jump] = values.jumps;
    // the core in node: the samples on each side of the jump are 2° of α apart, the points nearly 2π apart
    expect(Math.abs(jump.alpha / deg(1) - 180)).toBeLessThanOrEqual(2);
    // both sides of the jump are on the boundary, on opposite sides of the ball along z, and nearly the same rotation
    for (const side of [jump.from, jump.to]) expect(Math.hypot(...side)).toBeGreaterThan(Math.PI - deg(2));
    expect(jump.from[2] * jump.to[2]).toBeLessThan(0);
    expect(jump.gap).toBeCloseTo(Math.hypot(...jump.from.map((c, i) => c - jump.to[i])), 12);
    expect(jump.gap).toBeGreaterThan(2 * Math.PI - deg(4));
    const [Rfrom, Rto] = [jump.from, jump.to].map((v) => core.matrixFromRotationVector(v));
    expect(core.geodesicAngleMatrices(Rfrom, Rto)).toBeCloseTo(jump.turned, 10);
    expect(jump.turned).toBeCloseTo(deg(2), 10);
    expect(await widget.locator('[data-readout="jump"]').textContent()).toContain('2,00°');
    expect(await widget.locator('.step-goal').getAttribute('data-done')).toBe('true');
    expect(await lastSaved(page)).toEqual({ angles: [0, 0, 0], turn: 190, done: true });
    const after = await pixelsAfter(canvas, before);
    expect(after.digest, 'the trail is drawn').not.toBe(before.digest);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('says so when the guess is wrong; the result hides again for a new guess', async () => {
    const { page, errors, widget } = await open();
    const prediction = widget.locator('[data-prediction="past-half-turn"]');
    await prediction.locator('button[data-value="leaves"]').click();
    expect(await prediction.getAttribute('data-correct')).toBe('false');
    await prediction.locator('.prediction-again').click();
    expect(await prediction.getAttribute('data-state')).toBe('open');
    expect(await widget.locator('.revealed').isVisible()).toBe(false);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('follows the Euler angles and a drag of the body; any start jumps once over a whole turn', async () => {
    const { page, errors, widget, canvas } = await open({
      props: { ...PROPS, angles: [30, 45, 60], turn: 0 },
    });
    await widget.locator('[data-prediction="past-half-turn"] button[data-value="jumps"]').click();
    await canvas.scrollIntoViewIfNeeded();
    const box = await canvas.boundingBox();
    const start = await anglesOf(widget);
    const [cx, cy] = [box.x + box.width / 2, box.y + box.height / 2];
    await page.mouse.move(cx, cy);
    await page.mouse.down();
    await page.mouse.move(cx + 40, cy, { steps: 4 });
    await page.mouse.up();
    expect((await anglesOf(widget))[0]).not.toBe(start[0]);
    await expectCoreValues(widget);
    await setAngle(widget, 'angle-1', 30);
    let values = await expectCoreValues(widget);
    // ZYZ (30°, 45°, 60°): the lesson's point (0.2247, 0.8387, 1.4822)
    expectClose(values.vector, [0.2247, 0.8387, 1.4822], 4);
    await setAngle(widget, 'angle-2', -70);
    await setAngle(widget, 'turn', 360);
    values = await expectCoreValues(widget);
    expect(
      values.jumps.length % 2,
      'a whole turn about a fixed axis crosses the boundary an odd number of times',
    ).toBe(1);

    await expectCoreValues(widget);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('comes back with the saved angles, turn and goal done', async () => {
    const { page, errors, widget } = await open({ saved: { angles: [10, 20, 30], turn: 200, done: true } });
    expect(await anglesOf(widget)).toEqual([10, 20, 30]);
    expect(await turnOf(widget)).toBe(200);
    await expectCoreValues(widget);
    expect(await widget.locator('.step-goal').getAttribute('data-done')).toBe('true');
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(async () => {
    const opened = await open();
    await opened.widget.locator('[data-prediction="past-half-turn"] button[data-value="jumps"]').click();
    await setAngle(opened.widget, 'turn', 200);
    return opened;
  }, NAME);
});
