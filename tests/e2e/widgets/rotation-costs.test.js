import { describe, expect, it } from 'vitest';
import { itFitsBothSizesAndLanguages, json, lastSaved, widgetTestbed } from './kit.js';

// The rotation-costs widget alone on its page: the operation counts, checked against counts made by hand
// (docs: NOTES of the lecture's errata), and a live timing with a small n, which must give the page back between
// slices and report finite figures whose ratios the verdict follows.

const NAME = 'rotation-costs';
const PROPS = { n: 20000 };
const bed = widgetTestbed(NAME, PROPS);
const open = bed.open;
const values = (widget) => json(widget.locator('.costs-results'));
const prediction = (widget) => widget.locator('[data-prediction="faster-composition"]');

/**
 * The counts by hand. R₂R₁: 9 entries, each 3M 2A. q₂q₁: 16 products, 12 sums. R p: 3 rows of 3M 2A.
 * t = 2v × p (6M 3A, the doubling as 3A), p' = p + w t + v × t (3M, 6M 3A, 6A): 15M 15A.
 * q p q* as two Hamilton products, p = [0, p] and q* kept whole: 16M 12A + 16M 12A = 32M 24A.
 */
const BY_HAND = {
  'compose-matrix': '27M 18A',
  'compose-quaternion': '16M 12A',
  'rotate-matrix': '9M 6A',
  'rotate-cross-form': '15M 15A',
  'rotate-hamilton-products': '32M 24A',
};

async function runTiming(widget) {
  await widget.locator('.costs-run').click();
  await expect
    .poll(async () => (await values(widget)).measured !== null, { timeout: 30_000, message: 'the run ends' })
    .toBe(true);
  return values(widget);
}

describe('the rotation-costs widget', () => {
  it('counts as by hand and marks the slide’s figure where it is wrong', async () => {
    const { page, errors, widget } = await open();
    const rows = widget.locator('[data-table="counts"] tbody tr[data-count]');
    expect(await rows.count()).toBe(5);
    for (const [key, count] of Object.entries(BY_HAND)) {
      const row = widget.locator(`[data-count="${key}"]`);
      expect(await row.locator('[data-cell="core"]').textContent(), key).toBe(count);
      // the slide's 15M 15A for "transformation" holds for the t = 2v × p form only
      const wrong = key === 'rotate-hamilton-products';
      expect(await row.locator('[data-cell="slide"]').getAttribute('class'), key).toBe(
        wrong ? 'costs-wrong' : null,
      );
    }
    const v = await values(widget);
    expect(v.counts.map((c) => c.batch)).toEqual(['matMul', 'quatMultiply', 'matApply', 'quatRotate', '']);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('times in slices with a progress bar, hides the figures until the guess, and judges by this machine’s ratio', async () => {
    const { page, errors, widget } = await open();
    expect(await widget.locator('.costs-results').isVisible()).toBe(false);
    expect(await widget.locator('.costs-progress').evaluate((p) => p.value)).toBe(0);
    const v = await runTiming(widget);
    expect(await widget.locator('.costs-progress').evaluate((p) => p.value)).toBe(1);
    // measured but not yet shown: the guess comes first
    expect(await widget.locator('.costs-results').isVisible()).toBe(false);
    const { results } = v.measured;
    for (const id of ['composeQuat', 'composeMatrix', 'rotateQuat', 'rotateMatrix']) {
      // at least n items and at least 40 ms each, so that a coarse clock still reads the time
      expect(results[id].items, id).toBeGreaterThanOrEqual(20000);
      expect(results[id].items % 20000, id).toBe(0);
      expect(results[id].ms, id).toBeGreaterThanOrEqual(40);
      expect(results[id].nsPerItem, id).toBeCloseTo((1e6 * results[id].ms) / results[id].items, 9);
      expect(results[id].nsPerItem, id).toBeGreaterThan(0);
    }
    // the page had the hand back between slices (one per kernel at least), none of them long
    expect(v.measured.slices).toBeGreaterThanOrEqual(4);
    expect(v.measured.longestSliceMs).toBeLessThan(500);

    const ratio = results.composeMatrix.nsPerItem / results.composeQuat.nsPerItem;
    const expected = ratio > 1.2 ? 'quaternion' : ratio < 1 / 1.2 ? 'matrix' : 'same';
    await prediction(widget).locator(`button[data-value="${expected}"]`).click();
    expect(await prediction(widget).getAttribute('data-correct')).toBe('true');
    expect(await widget.locator('.costs-results').isVisible()).toBe(true);
    expect((await values(widget)).answer).toBe(expected);
    const ratios = await widget.locator('[data-readout="ratios"]').textContent();
    expect(ratios).toContain(ratio.toFixed(2).replace('.', ','));
    expect(await lastSaved(page)).toEqual({ n: 20000, done: true });
    await widget.locator('[data-control="n"]').selectOption('100000');
    expect(await lastSaved(page)).toEqual({ n: 100000, done: true });
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(async () => {
    const opened = await open();
    await prediction(opened.widget).locator('button[data-value="quaternion"]').click();
    await runTiming(opened.widget);
    return opened;
  }, NAME);
});
