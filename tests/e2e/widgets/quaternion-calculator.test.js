import { describe, expect, it } from 'vitest';
import { expectClose, itFitsBothSizesAndLanguages, json, lastSaved, widgetTestbed } from './kit.js';
import { qconj, qmul } from '../../core/reference.js';

// The quaternion-calculator widget alone on its page: the student types q and a result computed by hand; the widget
// judges it and shows the core's. Every value is checked against q* = [w, −v], ‖q‖² = q q* (tests/core/reference.js's
// product) and q⁻¹ = q*/‖q‖², computed here.

const NAME = 'quaternion-calculator';
const PROPS = { quat: [1, 2, -2, 4], operation: 'inverse' };
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;

/** the reference results of one quaternion */
function reference(q) {
  const conjugate = qconj(q);
  const norm2 = qmul(q, conjugate)[0];
  return {
    conjugate,
    norm: Math.sqrt(norm2),
    inverse: conjugate.map((c) => c / norm2),
    normalized: q.map((c) => c / Math.sqrt(norm2)),
  };
}

const values = (widget) => json(widget.locator('.calc-compare'));

async function typeAnswer(widget, numbers) {
  for (const [i, name] of ['w', 'x', 'y', 'z'].slice(0, numbers.length).entries())
    await widget.locator(`[data-answer="${name}"]`).fill(numbers[i]);
  await widget.locator('[data-action="check"]').click();
}

async function expectReference(widget) {
  const v = await values(widget);
  const r = reference(v.quat);
  expectClose(v.conjugate, r.conjugate, 12);
  expect(v.norm).toBeCloseTo(r.norm, 12);
  expectClose(v.inverse, r.inverse, 12);
  expectClose(v.normalized, r.normalized, 12);
  expectClose(qmul(v.quat, v.inverse), [1, 0, 0, 0], 12);
  return v;
}

describe('the quaternion-calculator widget', () => {
  it('judges a hand-computed inverse, names the conjugate given for it, then shows the core’s value', async () => {
    const { page, errors, widget } = await open();
    const verdict = widget.locator('[data-readout="verdict"]');
    const coreValue = widget.locator('[data-readout="core"]');
    expect(await coreValue.textContent()).toBe('');
    await expectReference(widget);
    // the conjugate for the inverse of a quaternion of norm 5
    await typeAnswer(widget, ['1', '-2', '2', '-4']);
    expect(await verdict.getAttribute('data-correct')).toBe('false');
    expect(await verdict.textContent()).toContain('conjugué');
    expect(await verdict.textContent()).toContain('25,0000');
    // the prose's example: q⁻¹ = [0.04, (−0.08, 0.08, −0.16)], typed with French commas
    await typeAnswer(widget, ['0,04', '-0,08', '0,08', '-0,16']);
    expect(await verdict.getAttribute('data-correct')).toBe('true');
    expect(await coreValue.textContent()).toContain('(0,0400 ; −0,0800 ; 0,0800 ; −0,1600)');
    let v = await values(widget);
    expect(v.checked.right).toBe(true);
    expectClose(v.checked.expected, reference([1, 2, -2, 4]).inverse, 12);

    // the norm: one box
    await widget.locator('input[value="norm"]').check();
    expect(await widget.locator('[data-answer-box="x"]').isVisible()).toBe(false);
    await typeAnswer(widget, ['5']);
    expect(await verdict.getAttribute('data-correct')).toBe('true');
    // what is not a number gets the reader's message and no verdict
    await widget.locator('[data-answer="w"]').fill('5,,2');
    await widget.locator('[data-action="check"]').click();
    expect(await widget.locator('[data-error="answer"]').isVisible()).toBe(true);
    expect(await widget.locator('[data-error="answer"]').textContent()).toContain('w');

    // a unit quaternion: its inverse is its conjugate
    const prediction = widget.locator('[data-prediction="inverse-is-conjugate"]');
    for (const [name, value] of Object.entries({ w: '0,6', x: '0', y: '0,8', z: '0' }))
      await widget.locator(`[data-quat="${name}"]`).fill(value);
    expect(await widget.locator('.calc-compare').isVisible()).toBe(false);
    await prediction.locator('button[data-value="yes"]').click();
    expect(await prediction.getAttribute('data-correct')).toBe('true');
    v = await expectReference(widget);
    expect(v.isUnit).toBe(true);
    expectClose(v.quat, [0.6, 0, 0.8, 0], 12);
    expectClose(v.inverse, v.conjugate, 12);
    expect(await lastSaved(page)).toMatchObject({ quat: [0.6, 0, 0.8, 0], operation: 'norm' });
    expect(errors).toEqual([]);
    await page.close();
  });

  it('refuses q = 0 with a message and keeps the last quaternion; the normalised q is judged too', async () => {
    const { page, errors, widget } = await open({ props: { quat: [0, 3, 0, 4], operation: 'normalize' } });
    const prediction = widget.locator('[data-prediction="inverse-is-conjugate"]');
    await prediction.locator('button[data-value="yes"]').click();
    expect(await prediction.getAttribute('data-correct')).toBe('false');
    await typeAnswer(widget, ['0', '0,6', '0', '0,8']);
    expect(await widget.locator('[data-readout="verdict"]').getAttribute('data-correct')).toBe('true');
    for (const name of ['x', 'z']) await widget.locator(`[data-quat="${name}"]`).fill('0');
    expect(await widget.locator('[data-error="quat"]').isVisible()).toBe(true);
    const v = await expectReference(widget);
    expect(v.quat[3]).toBe(4); // x went to 0 (accepted), z to 0 would be q = 0: refused
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(async () => {
    const opened = await open();
    await opened.widget.locator('[data-prediction="inverse-is-conjugate"] button[data-value="no"]').click();
    return opened;
  }, NAME);
});
