import { describe, expect, it } from 'vitest';
import { canvasPixels } from '../browser.js';
import {
  anglesOf,
  deg,
  expectClose,
  itFitsBothSizesAndLanguages,
  json,
  lastSaved,
  pixelsAfter,
  setAngle,
  widgetTestbed,
} from './kit.js';
import { loadRotationCore } from '../../../web/core/rotation-core.js';

// The hypersphere-projection widget alone on its page: S³ projected from −1, thousands of uniform rotations drawn by
// the core's batch functions, the body as q and −q. The student guesses where −q lies; then sees it. Every readout
// is compared with the core in node and with the projection written out here, p = v / (1 + w).

const NAME = 'hypersphere-projection';
const GOAL = { fr: 'Voir q et −q.', en: 'See q and −q.' };
const PROPS = { sequence: 'ZYZ', kind: 'intrinsic', angles: [60, 80, 20], count: 4000, seed: 1, goal: GOAL };
const core = await loadRotationCore();
const TALL = { width: 1280, height: 1500 };
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;

/** the stereographic projection from −1, written here from its definition (not the core's) */
const project = (q) => [q[1], q[2], q[3]].map((c) => c / (1 + q[0]));
const lengthOf = (v) => Math.hypot(...v);

async function expectCoreValues(widget) {
  const values = await json(widget.locator('.revealed'));
  const q = core.quatFromEuler('ZYZ', 'intrinsic', (await anglesOf(widget)).map(deg));
  expectClose(values.q, q);
  expectClose(
    values.minusQ,
    q.map((c) => -c),
  );
  expect(values.theta).toBeCloseTo(core.angleFromQuatByAtan2(q), 12);
  expectClose(values.p, project(q), 12);
  expectClose(values.pMinus, project(q.map((c) => -c)), 10);
  // |p| = tan(θ/4), and −q goes to −p/|p|²: |p(q)| |p(−q)| = 1
  expect(lengthOf(values.p)).toBeCloseTo(Math.tan(values.theta / 4), 12);
  expect(lengthOf(values.p) * lengthOf(values.pMinus)).toBeCloseTo(1, 10);
  // the shells of 90°, 180°, 270°: tan 22.5°, 1, tan 67.5°
  expectClose(values.shellRadii, [Math.tan(deg(22.5)), 1, Math.tan(deg(67.5))], 12);
  return values;
}

describe('the hypersphere-projection widget', () => {
  it('draws thousands of uniform rotations from the core’s batch, the same the core gives in node', async () => {
    const { page, errors, widget } = await open();
    const values = await expectCoreValues(widget);
    expect(values.count).toBe(4000);
    // the same draw in node: how many project within the drawn radius, how many lie in the body's slice
    const quats = core.batch.randomQuatsUniform(4000, 1);
    const projected = core.batch.stereographicFromQuats(quats);
    let drawn = 0;
    let slice = 0;
    for (let i = 0; i < 4000; i++) {
      const p = projected.subarray(3 * i, 3 * i + 3);
      expectClose([...p], project(quats.subarray(4 * i, 4 * i + 4)), 9);
      if (lengthOf(p) <= 3) {
        drawn++;
        if (Math.abs(quats[4 * i] - values.q[0]) < 0.03) slice++;
      }
    }
    expect(values.drawn).toBe(drawn);
    expect(values.slice).toBe(slice);
    expect(drawn).toBeGreaterThan(3000);
    // the rotations near the body: 600 of the draw, shrunk towards the identity (their angles × 0.15)
    expect(values.near).toBe(600);
    expect(await widget.locator('[data-readout="slice"]').textContent()).toContain(`${slice} des 4000`);
    expect(await widget.locator('.revealed').isVisible()).toBe(false);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('−q of a small rotation is far out: the right guess is praised, −q drawn, the goal done', async () => {
    // a tall window, so that the scene stays on screen (and draws) while the fields below it are used
    const { page, errors, widget } = await open({ viewport: TALL });
    const canvas = widget.locator('canvas').nth(1);
    const prediction = widget.locator('[data-prediction="opposite-point"]');
    const values = await expectCoreValues(widget);
    expect(lengthOf(values.p)).toBeLessThan(1);
    const before = await canvasPixels(canvas);
    await prediction.locator('button[data-value="outside"]').click();
    expect(await prediction.getAttribute('data-correct')).toBe('true');
    expect(await widget.locator('.revealed').isVisible()).toBe(true);
    expect(await widget.locator('[data-readout="twin"]').textContent()).toContain('1,0000');
    const after = await pixelsAfter(canvas, before);
    expect(after.digest, '−q and its neighbours are drawn').not.toBe(before.digest);
    expect(await widget.locator('.step-goal').getAttribute('data-done')).toBe('true');
    expect(errors).toEqual([]);
    await page.close();
  });

  it('R_z(90°): q = (0.7071, 0, 0, 0.7071) at (0, 0, 0.4142), −q at (0, 0, −2.4142); a half turn puts both on the unit sphere', async () => {
    const { page, errors, widget } = await open({ props: { ...PROPS, angles: [90, 0, 0] } });
    let values = await expectCoreValues(widget);
    expectClose(values.q, [Math.SQRT1_2, 0, 0, Math.SQRT1_2], 12);
    expectClose(values.p, [0, 0, Math.SQRT2 - 1], 12);
    expectClose(values.pMinus, [0, 0, -(Math.SQRT2 + 1)], 10);
    await setAngle(widget, 'angle-1', 180);
    values = await expectCoreValues(widget);
    expect(lengthOf(values.p)).toBeCloseTo(1, 12);
    expect(values.answer).toBe('onSphere');
    const prediction = widget.locator('[data-prediction="opposite-point"]');
    await prediction.locator('button[data-value="inside"]').click();
    expect(await prediction.getAttribute('data-correct')).toBe('false');
    expect(await lastSaved(page)).toEqual({ angles: [180, 0, 0], done: true });
    expect(errors).toEqual([]);
    await page.close();
  });

  it('at the identity −q is the pole −1, sent to infinity, and the page says so without an error', async () => {
    const { page, errors, widget } = await open({ props: { ...PROPS, angles: [0, 0, 0] } });
    await widget.locator('[data-prediction="opposite-point"] button[data-value="outside"]').click();
    const values = await json(widget.locator('.revealed'));
    expect(values.pMinus).toBe(null);
    expectClose(values.p, [0, 0, 0], 15);
    expect(await widget.locator('[data-readout="twin"]').textContent()).toContain('infini');
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(async () => {
    const opened = await open();
    await opened.widget.locator('[data-prediction="opposite-point"] button[data-value="outside"]').click();
    return opened;
  }, NAME);
});
