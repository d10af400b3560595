import { describe, expect, it } from 'vitest';
import {
  deg,
  expectClose,
  itFitsBothSizesAndLanguages,
  json,
  lastSaved,
  setAngle,
  widgetTestbed,
} from './kit.js';
import { loadRotationCore } from '../../../web/core/rotation-core.js';

// The rotation-vectors widget alone on its page: θ over a whole turn, the three vectors from the core, the Gibbs one
// hidden until the student has guessed where it becomes infinite. Every number is compared with the core in node and
// with tan(θ/2), tan(θ/4) computed here.

const NAME = 'rotation-vectors';
const PROPS = { axis: [0, 0, 1], angle: 90 };
const core = await loadRotationCore();
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;
const values = (widget) => json(widget.locator('.revealed'));
const prediction = (widget) => widget.locator('[data-prediction="gibbs-pole"]');

describe('the rotation-vectors widget', () => {
  it('at 90° about z: θu = (0, 0, π/2), tan(θ/2)u = (0, 0, 1) once guessed, tan(θ/4)u = (0, 0, √2 − 1)', async () => {
    const { page, errors, widget } = await open();
    expect(await widget.locator('[data-readout="gibbs"]').isVisible()).toBe(false);
    let v = await values(widget);
    const q = core.quatFromAxisAngle([0, 0, 1], deg(90));
    expectClose(v.rotation, core.rotationVectorFromQuat(q));
    expectClose(v.rotation, [0, 0, Math.PI / 2]);
    expectClose(v.gibbs, [0, 0, 1]);
    expectClose(v.mrp, [0, 0, Math.SQRT2 - 1]);
    expect(await widget.locator('[data-readout="mrp"]').textContent()).toContain('0,414');

    await prediction(widget).locator('button[data-value="360"]').click();
    expect(await prediction(widget).getAttribute('data-correct')).toBe('false');
    expect(await widget.locator('[data-readout="gibbs"]').textContent()).toContain('(0,000 ; 0,000 ; 1,000)');
    expect(await widget.locator('.vectors-chart polyline').count()).toBeGreaterThanOrEqual(3);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('at 180° the Gibbs vector is infinite, θu = (0, 0, π) and tan(θ/4)u = (0, 0, 1); past 180° θu and p jump, g does not', async () => {
    const { page, errors, widget } = await open();
    await prediction(widget).locator('button[data-value="180"]').click();
    expect(await prediction(widget).getAttribute('data-correct')).toBe('true');
    await setAngle(widget, 'theta', 180);
    let v = await values(widget);
    expect(v.gibbs).toBeNull();
    expect(await widget.locator('[data-readout="gibbs"]').textContent()).toContain('infini');
    expectClose(v.rotation, [0, 0, Math.PI]);
    expectClose(v.mrp, [0, 0, 1]);

    for (const degrees of [200, 300, 359]) {
      await setAngle(widget, 'theta', degrees);
      v = await values(widget);
      const theta = deg(degrees);
      // the core describes it by 360° − θ about −u
      expectClose(v.rotation, [0, 0, theta - 2 * Math.PI]);
      expectClose(v.gibbs, [0, 0, Math.tan(theta / 2)], 10);
      expectClose(v.mrp, [0, 0, -Math.tan((2 * Math.PI - theta) / 4)]);
      expect(Math.hypot(...v.mrp)).toBeLessThanOrEqual(1);
    }
    expect(await widget.locator('[data-readout="jump"]').textContent()).toContain('360° − θ');
    expect(await lastSaved(page)).toEqual({ axis: [0, 0, 1], angle: 359 });
    expect(errors).toEqual([]);
    await page.close();
  });

  it('about a slanted axis every vector lies along the core’s unit axis', async () => {
    const { page, errors, widget } = await open({ props: { axis: [1, 2, 2], angle: 130 } });
    const v = await values(widget);
    const u = [1 / 3, 2 / 3, 2 / 3];
    expectClose(v.axis, u);
    const theta = deg(130);
    expectClose(
      v.rotation,
      u.map((c) => theta * c),
    );
    expectClose(
      v.gibbs,
      u.map((c) => Math.tan(theta / 2) * c),
      11,
    );
    expectClose(
      v.mrp,
      u.map((c) => Math.tan(theta / 4) * c),
    );
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(async () => {
    const opened = await open();
    await prediction(opened.widget).locator('button[data-value="180"]').click();
    return opened;
  }, NAME);
});
