import { describe, expect, it } from 'vitest';
import { itFitsBothSizesAndLanguages, json, lastSaved, widgetTestbed } from './kit.js';

// The skinning-frame-time widget alone on its page: the arm deformed every frame by the core, LBS and DLB timed in
// the page. Timings differ from machine to machine, so the test checks what follows from them (the share of a
// 16.7 ms frame, how many vertices a frame holds, the verdict on the guess), that the loop runs, pauses and stops off
// screen, and that the size the student picks is the mesh the core deforms.

const NAME = 'skinning-frame-time';
const bed = widgetTestbed(NAME, { vertices: 2000 });
const open = bed.open;
const FRAME_MS = 1000 / 60;
const results = (widget) => widget.locator('.frame-times');
const values = (widget) => json(results(widget));
const measured = async (widget) => (await values(widget)).measured;
const bracket = (n) => (n < 1e4 ? 'below10k' : n < 1e5 ? 'below100k' : n < 1e6 ? 'below1m' : 'over1m');

/** Waits until the page has run `frames` more animation frames (the browser's own clock, not a fixed time). */
const animationFrames = (page, frames) =>
  page.evaluate(
    (n) =>
      new Promise((resolve) => {
        const step = (k) => (k === 0 ? resolve() : requestAnimationFrame(() => step(k - 1)));
        step(n);
      }),
    frames,
  );

describe('the skinning-frame-time widget', () => {
  it('times LBS and DLB every frame, hides the times until the guess, then judges it by what it measured', async () => {
    const { page, errors, widget } = await open();
    expect(await results(widget).isVisible()).toBe(false);
    await expect.poll(() => measured(widget), { timeout: 20_000 }).toBeGreaterThanOrEqual(5);
    let v = await values(widget);
    expect(v.vertices).toBe(42 * 48); // 2000 vertices, in whole rings of 48
    expect(v.repetitions).toBe(10); // a small mesh is timed over several runs a frame (the clock ticks in 0.1 ms)
    // the guess, then the verdict once 20 frames are measured
    const fits = bracket(v.fit);
    const wrong = fits === 'below10k' ? 'over1m' : 'below10k';
    await widget.locator(`[data-prediction="vertices-per-frame"] button[data-value="${wrong}"]`).click();
    expect(await results(widget).isVisible()).toBe(true);
    await expect.poll(async () => (await values(widget)).judged, { timeout: 20_000 }).not.toBeNull();
    v = await values(widget);
    expect(v.window).toBe(Math.min(60, v.measured));
    expect(v.lbsMs).toBeGreaterThanOrEqual(0);
    expect(v.dlbMs).toBeGreaterThan(0);
    expect(v.fit).toBe(Math.round((FRAME_MS / v.dlbMs) * v.vertices));
    expect(v.bracket).toBe(bracket(v.fit));
    expect(v.judged).toBe(v.bracket === wrong);
    const verdict = await widget
      .locator('[data-prediction="vertices-per-frame"]')
      .getAttribute('data-correct');
    expect(verdict).toBe(String(v.judged));
    const dlbLine = await widget.locator('[data-readout="dlb"]').textContent();
    expect(dlbLine).toMatch(/^DLB\s:\s[\d,]+\sms\spar\simage,\s[\d,]+\s%\sd’une\simage\sde\s16,7\sms$/);
    expect(await lastSaved(page)).toEqual({ vertices: 2000, done: true });
    expect(errors).toEqual([]);
    await page.close();
  });

  it('deforms the size the student picks, pauses, and stops while off screen', async () => {
    const { page, errors, widget } = await open({ props: { vertices: 1000, predict: false } });
    await expect.poll(() => measured(widget), { timeout: 20_000 }).toBeGreaterThanOrEqual(3);
    await widget.locator('[data-input="vertices"]').selectOption('5000');
    await expect.poll(async () => (await values(widget)).vertices).toBe(104 * 48);
    await expect.poll(() => measured(widget), { timeout: 20_000 }).toBeGreaterThanOrEqual(3);
    expect((await lastSaved(page)).vertices).toBe(5000);

    await widget.locator('[data-action="play"]').click();
    expect(await widget.locator('[data-action="play"]').getAttribute('aria-pressed')).toBe('false');
    await expect.poll(() => widget.getAttribute('data-running')).toBe('false');
    let before = await measured(widget);
    await animationFrames(page, 10);
    expect(await measured(widget), 'paused: no frame deformed').toBe(before);

    await widget.locator('[data-action="play"]').click();
    await expect.poll(() => measured(widget), { timeout: 20_000 }).toBeGreaterThan(before);
    // pushed off screen, the loop stops (the page's frames go on)
    await page.evaluate(() => {
      const spacer = document.createElement('div');
      spacer.className = 'test-spacer';
      spacer.style.height = '5000px';
      document.querySelector('main').prepend(spacer);
      window.scrollTo(0, 0);
    });
    await expect.poll(() => widget.getAttribute('data-running')).toBe('false');
    before = await measured(widget);
    await animationFrames(page, 10);
    expect(await measured(widget), 'off screen: no frame deformed').toBe(before);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('starts paused for a reader who asks for less motion, and animates when asked', async () => {
    const { page, errors } = await open({ props: { vertices: 1000, predict: false } });
    await page.emulateMedia({ reducedMotion: 'reduce' });
    await page.reload();
    await page.waitForSelector('main[data-ready]');
    const fresh = page.locator(`.widget[data-widget="${NAME}"]`);
    expect(await fresh.locator('[data-action="play"]').getAttribute('aria-pressed')).toBe('false');
    expect(await fresh.getAttribute('data-running')).toBe('false');
    const before = await measured(fresh);
    await animationFrames(page, 10);
    expect(await measured(fresh)).toBe(before);
    await fresh.locator('[data-action="play"]').click();
    await expect.poll(() => measured(fresh), { timeout: 20_000 }).toBeGreaterThan(before);
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe(`the ${NAME} widget on its page`, () => {
  itFitsBothSizesAndLanguages(async () => {
    const opened = await open({ props: { vertices: 2000, predict: false } });
    await expect.poll(() => measured(opened.widget), { timeout: 20_000 }).toBeGreaterThanOrEqual(3);
    return opened;
  }, NAME);
});
