import { describe, expect, it } from 'vitest';
import { expectClose, field, itFitsBothSizesAndLanguages, json, lastSaved, widgetTestbed } from './kit.js';
import { matrixOfQuat, qaxis } from '../../core/reference.js';

// The quat-glm-code widget alone on its page: the slide's GLM code, corrected, and three.js, with the numbers of the
// rotation set; the numbers in the code compared with a computation in node that does not use the core.

const NAME = 'quat-glm-code';
const PROPS = { axis: [1, 1, 0], angleDeg: 90 };
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;
const values = (widget) => json(widget.locator('.code-results'));
const code = (widget, name) => widget.locator(`[data-code="${name}"] code`).textContent();
const prediction = (widget) => widget.locator('[data-prediction="slide-norm"]');
const rad = (d) => (d * Math.PI) / 180;
/** as the code prints a number: 4 decimals at most */
const lit = (x) => String(Number(x.toFixed(4)));

describe('the quat-glm-code widget', () => {
  it('hides the code until the guess; the slide’s axis (1, 1, 0) gives |q| = √1.5; the code carries the core’s numbers', async () => {
    const { page, errors, widget } = await open();
    expect(await widget.locator('.code-results').isVisible()).toBe(false);
    await prediction(widget).locator('button[data-value="between"]').click();
    expect(await prediction(widget).getAttribute('data-correct')).toBe('true');
    const v = await values(widget);
    const u = [Math.SQRT1_2, Math.SQRT1_2, 0];
    const q = qaxis(u, rad(90));
    expectClose(v.q, q, 14);
    expect(v.slideNorm).toBeCloseTo(Math.sqrt(1.5), 14);
    expect(v.answer).toBe('between');

    const glm = await code(widget, 'glm');
    // w first in the constructor, x y z w in memory
    expect(glm).toContain(`quat(${lit(q[0])}f, 0.5f, 0.5f, 0.f)`);
    expect(glm).toContain(`q0[3] ≈ 0.5f, 0.5f, 0.f, ${lit(q[0])}f`);
    expect(glm).toContain('angleAxis(radians(90.f), u)');
    expect(glm).toContain('glMultMatrixf(value_ptr(R))');
    expect(glm).toContain('glRotatef(90.f, 1.f, 1.f, 0.f)');
    // value_ptr: the first column of R comes first
    const m = matrixOfQuat(q);
    expect(glm).toContain(
      `{ ${[m[0], m[3], m[6]].map((x) => `${lit(x).includes('.') ? lit(x) : `${lit(x)}.`}f`).join(', ')}, 0.f,`,
    );
    const slide = await code(widget, 'slide');
    expect(slide).toContain('vec3(1., 1., 0.)');
    expect(slide).toContain('quad q');
    expect(slide).toContain('glmMultMatrixf');
    expect(slide).toContain(`|q| = ${lit(Math.sqrt(1.5))}`);
    const three = await code(widget, 'three');
    expect(three).toContain(`new Quaternion(0.5, 0.5, 0, ${lit(q[0])})`);
    expect(three).toContain('MathUtils.degToRad(90)');
    expect(errors).toEqual([]);
    await page.close();
  });

  it('at 180° the norm is |a|; with a unit axis it is 1; the numbers follow the rotation set', async () => {
    const { page, errors, widget } = await open();
    await prediction(widget).locator('button[data-value="one"]').click();
    expect(await prediction(widget).getAttribute('data-correct')).toBe('false');
    await field(widget, 'angle').fill('180');
    let v = await values(widget);
    expect(v.slideNorm).toBeCloseTo(Math.SQRT2, 14);
    expect(v.answer).toBe('axis');
    await field(widget, 'angle').fill('-60');
    await field(widget, 'axis-x').fill('0');
    await field(widget, 'axis-y').fill('0');
    await field(widget, 'axis-z').fill('2');
    v = await values(widget);
    const q = qaxis([0, 0, 1], rad(-60));
    expectClose(v.q, q, 14);
    expect(v.slideNorm).toBeCloseTo(Math.hypot(q[0], 2 * q[3]), 14);
    await field(widget, 'axis-z').fill('1');
    v = await values(widget);
    expect(v.slideNorm).toBeCloseTo(1, 14);
    expect(v.answer).toBe('one');
    expect(await code(widget, 'three')).toContain(`new Quaternion(0, 0, ${lit(q[3])}, ${lit(q[0])})`);
    // the guess was answered, so the goal (when the step gives one) is done, and saved as such
    expect(await lastSaved(page)).toEqual({ axis: [0, 0, 1], angleDeg: -60, done: true });
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(async () => {
    const opened = await open();
    await prediction(opened.widget).locator('button[data-value="between"]').click();
    return opened;
  }, NAME);
});
