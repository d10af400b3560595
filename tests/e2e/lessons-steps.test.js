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

/** The steps of STEPS grouped by lesson, in order: one page per lesson and size checks all of its steps. */
const LESSON_STEPS = [...new Set(STEPS.map(([lessonId]) => lessonId))].map((lessonId) => [
  lessonId,
  STEPS.filter(([l]) => l === lessonId).map(([, stepId]) => stepId),
]);

describe.each([
  ['desktop', DESKTOP],
  ['phone', PHONE],
])('at %s size', (size, viewport) => {
  // One load of the lesson, then each step scrolled to in turn (CI time, docs/testing.md): a step renders the same
  // whether the page was opened at it or scrolled to it (the deep link itself is lesson-smoke's test).
  it.each(LESSON_STEPS)('%s: the steps %j render in French without overflow', async (lessonId, stepIds) => {
    const { page, errors } = await openPage(browser.context);
    await page.setViewportSize(viewport);
    await gotoLesson(page, lessonAddress(baseUrl, lessonId, stepIds[0]));
    for (const stepId of stepIds) {
      const step = page.locator(`section.step#${stepId}`);
      // where its deep link lands: the step's top just below the sticky header (scroll-padding-top)
      await step.evaluate((section) => section.scrollIntoView({ block: 'start', behavior: 'instant' }));
      await step.locator('h2').scrollIntoViewIfNeeded();
      await page.evaluate(() => document.fonts.ready);
      expect(await horizontalOverflow(page), `overflow at #${stepId}`).toBe(0);
      expect(await step.locator('.katex-error').count(), `formula errors in #${stepId}`).toBe(0);
      await screenshot(page, `lesson-step-${lessonId}-${stepId}-${size}`);
      if (stepId === 'gimbal-lock') {
        const nudge = step.locator('.widget[data-widget="gimbal-rig"] .nudge span');
        expect(await nudge.textContent()).toContain('après R\u202f: Rx·R');
        await nudge.scrollIntoViewIfNeeded();
        await screenshot(page, `lesson-step-${lessonId}-${stepId}-widget-${size}`);
      }
    }
    expect(errors).toEqual([]);
    await page.close();
  });
});
