import { describe, expect, it } from 'vitest';
import { canvasPixels } from '../browser.js';
import {
  expectClose,
  itFitsBothSizesAndLanguages,
  json,
  lastSaved,
  pixelsAfter,
  widgetTestbed,
} from './kit.js';
import { loadRotationCore } from '../../../web/core/rotation-core.js';

// The random-rotations widget alone on its page: two seeded clouds, the student's guess, the histograms of θ. The
// clouds are drawn again here by the core's batch functions (the widget must show exactly those draws); every place,
// angle, count and χ² is recomputed from the quaternions with textbook formulas, not with the core.

const NAME = 'random-rotations';
const PROPS = { count: 3000, seed: 1, sequence: 'ZYZ', view: 'ball' };
const core = await loadRotationCore();
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;
const BINS = 12;

/** the angle θ ∈ [0, π] of a unit quaternion: 2 atan2(|v|, |w|) */
const angleOf = (q) => 2 * Math.atan2(Math.hypot(q[1], q[2], q[3]), Math.abs(q[0]));
/** θu/π, u = ±v/|v| with the sign of w */
function ballPlace(q) {
  const s = Math.hypot(q[1], q[2], q[3]);
  const sign = q[0] < 0 ? -1 : 1;
  return s === 0 ? [0, 0, 0] : [1, 2, 3].map((i) => (sign * q[i] * angleOf(q)) / (s * Math.PI));
}
/** the stereographic image from −1 of whichever of ±q has w ≥ 0 */
function s3Place(q) {
  const c = q[0] < 0 ? q.map((x) => -x) : q;
  return [1, 2, 3].map((i) => c[i] / (1 + c[0]));
}
/** the counts of θ in 12 bins over [0, π] and Pearson's χ² against n ∫ (1 − cos θ)/π over each bin */
function histogram(quats) {
  const n = quats.length / 4;
  const counts = new Array(BINS).fill(0);
  for (let k = 0; k < n; k++) {
    const theta = angleOf(Array.from(quats.subarray(4 * k, 4 * k + 4)));
    counts[Math.min(BINS - 1, Math.floor((theta / Math.PI) * BINS))]++;
  }
  const F = (t) => (t - Math.sin(t)) / Math.PI;
  const chi = counts.reduce((sum, c, b) => {
    const e = n * (F(((b + 1) * Math.PI) / BINS) - F((b * Math.PI) / BINS));
    return sum + (c - e) ** 2 / e;
  }, 0);
  return { counts, chi };
}

/** checks the widget's clouds for its seed against the core's draws, recomputed here */
async function expectDraws(widget, { count, sequence } = PROPS) {
  const v = await json(widget.locator('.random-results'));
  const draws = {
    uniform: core.batch.randomQuatsUniform(count, v.seed),
    euler: core.batch.randomQuatsEulerUniform(count, v.seed, sequence),
  };
  expect(new Set(Object.values(v.clouds).map((c) => c.method))).toEqual(new Set(['uniform', 'euler']));
  for (const cloud of Object.values(v.clouds)) {
    const quats = draws[cloud.method];
    expectClose(cloud.quats, Array.from(quats.subarray(0, 32)), 15);
    for (let k = 0; k < 8; k++) {
      const q = Array.from(quats.subarray(4 * k, 4 * k + 4));
      expectClose(cloud.ball.slice(3 * k, 3 * k + 3), ballPlace(q), 12);
      expectClose(cloud.s3.slice(3 * k, 3 * k + 3), s3Place(q), 12);
    }
    const { counts, chi } = histogram(quats);
    expect(cloud.observed).toEqual(counts);
    expect(cloud.chi).toBeCloseTo(chi, 9);
  }
  const uniform = Object.entries(v.clouds).find(([, c]) => c.method === 'uniform');
  const euler = Object.values(v.clouds).find((c) => c.method === 'euler');
  expect(v.uniformCloud, 'the smaller χ² is the uniform draw').toBe(uniform[0]);
  expect(uniform[1].chi).toBeLessThan(32);
  expect(euler.chi).toBeGreaterThan(100);
  return v;
}

describe('the random-rotations widget', () => {
  it('hides the histograms until the student picks; the uniform cloud is the one whose χ² is small', async () => {
    const { page, errors, widget } = await open();
    const results = widget.locator('.random-results');
    const prediction = widget.locator('[data-prediction="which-uniform"]');
    expect(await results.isVisible()).toBe(false);
    const v = await expectDraws(widget);
    // seed 1 puts the naive draw on the left
    expect(v.clouds.A.method).toBe('euler');
    await prediction.locator(`button[data-value="${v.uniformCloud}"]`).click();
    expect(await prediction.getAttribute('data-correct')).toBe('true');
    expect(await results.isVisible()).toBe(true);
    expect(await widget.locator(`[data-readout="method-${v.uniformCloud}"]`).textContent()).toContain(
      'Shoemake',
    );
    expect(await widget.locator('[data-cloud="A"] svg rect.bar').count()).toBe(BINS);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('a new draw swaps the clouds and asks again; "both" is wrong; the view moves to S³', async () => {
    const { page, errors, widget, canvas } = await open();
    const prediction = widget.locator('[data-prediction="which-uniform"]');
    await prediction.locator('button[data-value="both"]').click();
    expect(await prediction.getAttribute('data-correct')).toBe('false');

    let before = await canvasPixels(canvas);
    await widget.locator('[data-action="redraw"]').click();
    expect(await prediction.getAttribute('data-state')).toBe('open');
    expect(await widget.locator('.random-results').isVisible()).toBe(false);
    const v = await expectDraws(widget);
    expect(v.seed).toBe(2);
    expect(v.clouds.A.method).toBe('uniform');
    await canvas.scrollIntoViewIfNeeded(); // a scene off screen does not draw
    expect((await pixelsAfter(canvas, before)).digest, 'new clouds').not.toBe(before.digest);

    before = await canvasPixels(canvas);
    await widget.locator('input[value="s3"]').check();
    expect((await json(widget.locator('.random-results'))).view).toBe('s3');
    await canvas.scrollIntoViewIfNeeded(); // a scene off screen does not draw
    expect((await pixelsAfter(canvas, before)).digest, 'the clouds move to S³').not.toBe(before.digest);
    expect(await lastSaved(page)).toEqual({ seed: 2, view: 's3', done: true });
    expect(errors).toEqual([]);
    await page.close();
  });

  it('carries the step’s goal when the lesson gives it, done once the student has picked', async () => {
    const goal = {
      fr: 'Tirer des rotations uniformément, et le vérifier.',
      en: 'Draw rotations uniformly, and check it.',
    };
    const { page, errors, widget } = await open({ props: { ...PROPS, goal } });
    const status = widget.locator('.step-goal');
    expect(await status.getAttribute('data-done')).toBe('false');
    await widget.locator('[data-prediction="which-uniform"] button[data-value="A"]').click();
    expect(await status.getAttribute('data-done')).toBe('true');
    expect(await lastSaved(page)).toEqual({ seed: 1, view: 'ball', done: true });
    expect(errors).toEqual([]);
    await page.close();
  });

  it('takes another sequence and size', async () => {
    const props = { count: 800, seed: 7, sequence: 'ZYX', view: 's3' };
    const { page, errors, widget } = await open({ props });
    const v = await json(widget.locator('.random-results'));
    const draws = {
      uniform: core.batch.randomQuatsUniform(800, 7),
      euler: core.batch.randomQuatsEulerUniform(800, 7, 'ZYX'),
    };
    for (const cloud of Object.values(v.clouds)) {
      expect(cloud.observed.reduce((a, b) => a + b, 0)).toBe(800);
      expect(cloud.observed).toEqual(histogram(draws[cloud.method]).counts);
    }
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(async () => {
    const opened = await open();
    await opened.widget.locator('[data-prediction="which-uniform"] button[data-value="B"]').click();
    return opened;
  }, NAME);
});
