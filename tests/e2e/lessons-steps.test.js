import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import {
  DESKTOP,
  PHONE,
  gotoLesson,
  horizontalOverflow,
  launchBrowser,
  openPage,
  screenshot,
} from './browser.js';
import { lessonAddress } from './course.js';

// The steps issue 13 rewrote, in French at desktop and phone sizes: they render without an error, nothing
// sticks out sideways, the corrected widget words are on screen, and a screenshot of each is kept
// (test-output/screenshots/lesson-step-*.png) for a look.

const baseUrl = inject('baseUrl');
let browser;
beforeAll(async () => {
  browser = await launchBrowser({ locale: 'fr-FR' });
});
afterAll(() => browser?.close());

const STEPS = [
  ['frames-cosine', 'points-frames'],
  ['frames-cosine', 'two-frames'],
  ['frames-cosine', 'change-of-frame'],
  ['frames-cosine', 'compose-frames'],
  ['frames-cosine', 'is-rotation'],
  ['euler-angles', 'euler-sequences'],
  ['euler-angles', 'roll-pitch-yaw'],
  ['euler-angles', 'gimbal-lock'],
  ['euler-angles', 'angles-from-matrix'],
];

describe.each([
  ['desktop', DESKTOP],
  ['phone', PHONE],
])('at %s size', (size, viewport) => {
  it.each(STEPS)('%s #%s renders in French without overflow', async (lessonId, stepId) => {
    const { page, errors } = await openPage(browser.context);
    await page.setViewportSize(viewport);
    await gotoLesson(page, lessonAddress(baseUrl, lessonId, stepId));
    const step = page.locator(`section.step#${stepId}`);
    await step.locator('h2').scrollIntoViewIfNeeded();
    await page.evaluate(() => document.fonts.ready);
    expect(await horizontalOverflow(page)).toBe(0);
    expect(await step.locator('.katex-error').count()).toBe(0);
    await screenshot(page, `lesson-step-${lessonId}-${stepId}-${size}`);
    if (stepId === 'gimbal-lock') {
      const nudge = step.locator('.widget[data-widget="gimbal-rig"] .nudge span');
      expect(await nudge.textContent()).toContain('après R\u202f: Rx·R');
      await nudge.scrollIntoViewIfNeeded();
      await screenshot(page, `lesson-step-${lessonId}-${stepId}-widget-${size}`);
    }
    expect(errors).toEqual([]);
    await page.close();
  });
});
