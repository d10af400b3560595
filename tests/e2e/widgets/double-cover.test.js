import { describe, expect, it } from 'vitest';
import { canvasPixels } from '../browser.js';
import {
  expectClose,
  field,
  itFitsBothSizesAndLanguages,
  json,
  lastSaved,
  pixelsAfter,
  widgetTestbed,
} from './kit.js';
import { PI, qaxis, qmul } from '../../core/reference.js';

// The double-cover widget alone on its page: a turn about x from 0 to 720°, the belt of plates, q on its great
// circle. Every value is checked against the textbook quaternion formulas of tests/core/reference.js (not the core).

const NAME = 'double-cover';
const bed = widgetTestbed(NAME, { angleDeg: 0 });
const open = bed.open;
const X = [1, 0, 0];
const PLATES = 25;
const dot = (a, b) => a.reduce((sum, c, i) => sum + c * b[i], 0);
/** the angle of the rotation from a to b, from the quaternions' dot product: 2 acos |a·b| */
const rotationAngle = (a, b) => 2 * Math.acos(Math.min(1, Math.abs(dot(a, b))));
/** plate k of the belt: half of its turn about x, half about the axis tilted by `untangle` half-turns */
const plate = (theta, untangle, k) => {
  const half = ((k / (PLATES - 1)) * theta) / 2;
  const n = [Math.cos(PI * untangle), Math.sin(PI * untangle), 0];
  return qmul(qaxis(X, half), qaxis(n, half));
};

async function setTurn(widget, degrees) {
  await field(widget, 'turn').fill(String(degrees));
}

async function values(widget) {
  return json(widget.locator('.cover-s3'));
}

/** the checks every state passes: q, −q, the plates and the distances as the reference formulas give them */
function expectReference(v) {
  const theta = (v.angleDeg * PI) / 180;
  const q = qaxis(X, theta);
  expectClose(v.q, q);
  expectClose(
    v.minusQ,
    q.map((c) => -c),
  );
  expect(v.home).toBeCloseTo(Math.hypot(q[0] - 1, q[1], q[2], q[3]), 12);
  expect(v.sameError).toBeLessThan(1e-15);
  for (let k = 0; k < PLATES; k++) expectClose(v.plates.slice(4 * k, 4 * k + 4), plate(theta, v.untangle, k));
  expect(v.bodyTurned).toBeCloseTo(rotationAngle(plate(theta, v.untangle, PLATES - 1), [1, 0, 0, 0]), 7);
}

describe('the double-cover widget', () => {
  it('hides q until the student guesses; after 360° q is −1 while the body is back, and the belt cannot be undone', async () => {
    const { page, errors, widget, canvas } = await open();
    const s3 = widget.locator('.cover-s3');
    const prediction = widget.locator('[data-prediction="after-full-turn"]');
    expect(await s3.isVisible()).toBe(false);
    await prediction.locator('button[data-value="minusOne"]').click();
    expect(await prediction.getAttribute('data-correct')).toBe('true');
    expect(await s3.isVisible()).toBe(true);
    expectReference(await values(widget));

    const before = await canvasPixels(canvas);
    await setTurn(widget, 360);
    const v = await values(widget);
    expectReference(v);
    expectClose(v.q, [-1, 0, 0, 0]);
    expect(v.home).toBeCloseTo(2, 12);
    expect(v.bodyTurned).toBeLessThan(1e-7); // the body is back…
    expect(v.beltState).toBe('stuck');
    // …but untwisting turns it: at the half-way tilt its end is i·j = k, a half-turn about z
    expect(v.largestBodyMotion).toBeCloseTo(PI, 6);
    expect(await widget.locator('[data-readout="belt"]').textContent()).toContain('q = −1');
    await canvas.scrollIntoViewIfNeeded(); // a scene off screen does not draw
    expect((await pixelsAfter(canvas, before)).digest, 'the belt twists').not.toBe(before.digest);
    expect(await lastSaved(page)).toEqual({ angleDeg: 360, done: true });
    expect(errors).toEqual([]);
    await page.close();
  });

  it('brings q home at 720°, where the belt untwists with the body still', async () => {
    const { page, errors, widget, canvas } = await open({ props: { angleDeg: 720 } });
    await widget.locator('[data-prediction="after-full-turn"] button[data-value="one"]').click();
    expect(await widget.locator('[data-prediction="after-full-turn"]').getAttribute('data-correct')).toBe(
      'false',
    );
    let v = await values(widget);
    expectReference(v);
    expectClose(v.q, [1, 0, 0, 0]);
    expect(v.beltState).toBe('untangles');
    expect(v.largestBodyMotion).toBeLessThan(1e-7);

    const slider = widget.locator('[data-input="untangle"]');
    for (const percent of [50, 100]) {
      const before = await canvasPixels(canvas);
      await slider.fill(String(percent));
      v = await values(widget);
      expect(v.untangle).toBeCloseTo(percent / 100, 12);
      expect(await slider.getAttribute('aria-valuetext')).toBe(String(percent));
      expectReference(v);
      expect(v.bodyTurned, 'the body stays still').toBeLessThan(1e-7);
      await canvas.scrollIntoViewIfNeeded(); // a scene off screen does not draw
      expect((await pixelsAfter(canvas, before)).digest, 'the belt moves').not.toBe(before.digest);
    }
    // untwisted completely: every plate is back to ±1, the belt lies flat
    for (let k = 0; k < PLATES; k++) expect(Math.abs(v.plates[4 * k])).toBeCloseTo(1, 12);
    // a new turn twists the belt evenly again
    await setTurn(widget, 700);
    v = await values(widget);
    expect(v.untangle).toBe(0);
    expect(v.beltState).toBe('turned');
    expectReference(v);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('carries the step’s goal when the lesson gives it: done once the student has guessed, and still done on return', async () => {
    const goal = {
      fr: 'Voir qu’il faut deux tours pour ramener q en 1.',
      en: 'See that it takes two turns to bring q back to 1.',
    };
    let { page, errors, widget } = await open({ props: { angleDeg: 0, goal } });
    const status = widget.locator('.step-goal');
    expect(await status.textContent()).toContain(goal.fr);
    expect(await status.getAttribute('data-done')).toBe('false');
    await widget.locator('[data-prediction="after-full-turn"] button[data-value="equator"]').click();
    expect(await status.getAttribute('data-done')).toBe('true');
    expect(await lastSaved(page)).toEqual({ angleDeg: 0, done: true });
    expect(errors).toEqual([]);
    await page.close();
    ({ page, errors, widget } = await open({
      props: { angleDeg: 0, goal },
      saved: { angleDeg: 90, done: true },
    }));
    expect(await widget.locator('.step-goal').getAttribute('data-done')).toBe('true');
    expect((await values(widget)).angleDeg).toBe(90);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('plays the turn to 720° and the untwisting to the end', async () => {
    const { page, errors, widget } = await open({ props: { angleDeg: 600, predict: false } });
    expect(await widget.locator('.cover-s3').isVisible()).toBe(true);
    await widget.locator('[data-action="play"]').click();
    await expect.poll(async () => (await values(widget)).angleDeg, { timeout: 20_000 }).toBe(720);
    await widget.locator('[data-action="untangle"]').click();
    await expect.poll(async () => (await values(widget)).untangle, { timeout: 20_000 }).toBe(1);
    const v = await values(widget);
    expectReference(v);
    expect(v.bodyTurned).toBeLessThan(1e-7);
    expect(errors).toEqual([]);
    await page.close();
  });
  it('plays in a few whole jumps for a reader who asks for less motion', async () => {
    const { page, errors, widget } = await open({ props: { angleDeg: 600, predict: false } });
    await page.emulateMedia({ reducedMotion: 'reduce' });
    const seen = new Set();
    await widget.locator('[data-action="play"]').click();
    await expect
      .poll(
        async () => {
          const { angleDeg } = await values(widget);
          seen.add(angleDeg);
          return angleDeg;
        },
        { timeout: 20_000, interval: 50 },
      )
      .toBe(720);
    // eight jumps of 15° from 600° to 720°: no angle in between them is ever shown
    for (const angle of seen) expect((angle - 600) % 15, `angle ${angle}`).toBe(0);
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(async () => {
    const opened = await open({ props: { angleDeg: 400 } });
    await opened.widget.locator('[data-prediction="after-full-turn"] button[data-value="minusOne"]').click();
    return opened;
  }, NAME);
});
