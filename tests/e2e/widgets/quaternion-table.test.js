import { describe, expect, it } from 'vitest';
import { canvasPixels } from '../browser.js';
import {
  deg,
  expectClose,
  field,
  itFitsBothSizesAndLanguages,
  json,
  lastSaved,
  pixelsAfter,
  widgetTestbed,
} from './kit.js';
import { qmul } from '../../core/reference.js';

// The quaternion-table widget alone on its page: e^(iθ) z in the plane, then Hamilton's table filled by the student.
// The plane is checked against complex multiplication written out here; the table against Hamilton's rules
// i² = j² = k² = ijk = −1 as the products of tests/core/reference.js give them, and against the table as Hamilton
// wrote it.

const NAME = 'quaternion-table';
const PROPS = { point: [2, 1], angleDeg: 30 };
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;

const UNITS = { 1: [1, 0, 0, 0], i: [0, 1, 0, 0], j: [0, 0, 1, 0], k: [0, 0, 0, 1] };
/** Hamilton's table, row a, column b: a b */
const TABLE = {
  1: { 1: '1', i: 'i', j: 'j', k: 'k' },
  i: { 1: 'i', i: '-1', j: 'k', k: '-j' },
  j: { 1: 'j', i: '-k', j: '-1', k: 'i' },
  k: { 1: 'k', i: 'j', j: '-i', k: '-1' },
};
const signed = (answer) => (answer.startsWith('-') ? UNITS[answer.slice(1)].map((c) => -c) : UNITS[answer]);

const values = (widget) => json(widget.locator('.qtable-ji'));

describe('the quaternion-table widget', () => {
  it('turns z by e^(iθ) as complex multiplication does, and follows θ', async () => {
    const { page, errors, widget } = await open();
    let v = await values(widget);
    const check = (theta) => {
      const [a, b] = [2, 1];
      const [c, s] = [Math.cos(theta), Math.sin(theta)];
      expectClose(v.e, [c, s, 0, 0], 12);
      expectClose(v.image, [a * c - b * s, a * s + b * c, 0, 0], 12);
    };
    check(deg(30));
    // the prose's example: e^(i 30°)(2 + i) = 1.2321 + 1.8660 i
    expect(await widget.locator('[data-readout="complex"]').textContent()).toContain('1,2321 + 1,8660 i');
    await field(widget, 'theta').fill('-120');
    v = await values(widget);
    check(deg(-120));
    expect(Math.hypot(v.image[0], v.image[1])).toBeCloseTo(Math.sqrt(5), 12);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('checks each cell against Hamilton’s rules, hides j i until the guess, and shows each unit as a half turn', async () => {
    const { page, errors, widget, canvas } = await open();
    // the reference table is Hamilton's rules
    for (const a of Object.keys(UNITS))
      for (const b of Object.keys(UNITS)) expectClose(qmul(UNITS[a], UNITS[b]), signed(TABLE[a][b]), 15);

    const prediction = widget.locator('[data-prediction="j-times-i"]');
    expect(await widget.locator('.qtable-ji').isVisible()).toBe(false);
    await prediction.locator('button[data-value="k"]').click();
    expect(await prediction.getAttribute('data-correct')).toBe('false');
    expect(await widget.locator('.qtable-ji').isVisible()).toBe(true);
    let v = await values(widget);
    expectClose(v.ji, [0, 0, 0, -1], 15);
    expectClose(v.ij, [0, 0, 0, 1], 15);
    // j i = −k: a half turn about z, like k
    expect(v.shown).toBe('j·i');
    expect(v.angle).toBeCloseTo(Math.PI, 12);
    expectClose(v.axis.map(Math.abs), [0, 0, 1], 12);

    // a wrong cell, then every cell right
    await widget.locator('select[data-cell="i·j"]').selectOption('-k');
    expect(await widget.locator('select[data-cell="i·j"]').locator('..').getAttribute('data-state')).toBe(
      'wrong',
    );
    for (const a of Object.keys(UNITS))
      for (const b of Object.keys(UNITS))
        await widget.locator(`select[data-cell="${a}·${b}"]`).selectOption(TABLE[a][b]);
    v = await values(widget);
    expect(Object.values(v.judged).every((right) => right === true)).toBe(true);
    expect(await widget.locator('[data-readout="progress"]').textContent()).toContain('16');
    expect((await lastSaved(page)).done).toBe(true);

    // i is the half turn about x
    const before = await canvasPixels(canvas);
    await widget.locator('[data-show="j"]').click();
    v = await values(widget);
    expectClose(v.q, UNITS.j, 15);
    expect(v.angle).toBeCloseTo(Math.PI, 12);
    expectClose(v.axis, [0, 1, 0], 12);
    await canvas.scrollIntoViewIfNeeded();
    expect((await pixelsAfter(canvas, before)).digest, 'the body turns').not.toBe(before.digest);
    await widget.locator('[data-show="1"]').click();
    expect((await values(widget)).angle).toBe(0);
    expect(await widget.locator('[data-readout="rotation"]').textContent()).toContain('identité');
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(async () => {
    const opened = await open();
    await opened.widget.locator('[data-prediction="j-times-i"] button[data-value="-k"]').click();
    return opened;
  }, NAME);
});
