// The Content-Security-Policy of the built site (web/security/content-security-policy.js, docs/security.md): every
// page carries it, nothing in the site violates it (openPage fails a test on any violation), it is live (an injected
// inline script does not run), and what a student or an instructor loads from a file is shown as text, never markup.
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { readFileSync, readdirSync } from 'node:fs';
import { writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { gotoLesson, launchBrowser, openPage } from './browser.js';
import { lessonAddress, readyLessons } from './course.js';
import { META_POLICY } from '../../web/security/content-security-policy.js';
import { emptyState } from '../../web/state/schema.js';
import { loadExerciseEngine } from '../../web/core/exercise-engine.js';
import { detailsJson, gradeClass } from '../../web/grader/gradebook.js';
import { course, studentSubmission } from '../grader/fixtures.js';

const baseUrl = inject('baseUrl');
const dist = fileURLToPath(new URL('../../dist/', import.meta.url));
// Markup that runs code if a page ever inserts it as HTML; as text it is harmless.
const HOSTILE = `<img src=x onerror="window.__pwned=1"><script>window.__pwned=2</script>"'&`;
let browser;
beforeAll(async () => {
  browser = await launchBrowser({ locale: 'en-GB' });
});
afterAll(() => browser?.close());

/** The directives of a policy text, as a map from name to its source list. */
const directives = (policy) =>
  new Map(
    policy
      .split(';')
      .map((d) => d.trim().split(/\s+/))
      .filter((d) => d[0])
      .map(([name, ...sources]) => [name, sources]),
  );

describe('the policy on every built page', () => {
  const pages = readdirSync(dist).filter((f) => f.endsWith('.html'));

  it('is the first thing in each page’s head, and it is strict', () => {
    expect(pages.length).toBeGreaterThanOrEqual(4);
    for (const file of pages) {
      const html = readFileSync(join(dist, file), 'utf8');
      const meta = html.match(/<head>\s*<meta http-equiv="Content-Security-Policy" content="([^"]+)"/);
      expect(meta, file).not.toBeNull();
      const content = meta[1].replaceAll('&#39;', "'"); // the HTML attribute's escaping
      const policy = directives(content);
      expect(content).toBe(META_POLICY);
      expect(policy.get('script-src')).toEqual(["'self'", "'wasm-unsafe-eval'"]);
      expect(policy.get('style-src')).toEqual(["'self'"]);
      expect(policy.get('connect-src')).toEqual(["'self'"]);
      expect(policy.get('object-src')).toEqual(["'none'"]);
      expect(policy.get('base-uri')).toEqual(["'none'"]);
      for (const [name, sources] of policy) {
        expect(sources, name).not.toContain("'unsafe-eval'");
        // KaTeX's style attributes only (docs/security.md): never for scripts or style sheets
        if (name !== 'style-src-attr') expect(sources, name).not.toContain("'unsafe-inline'");
      }
      // no inline script: every <script> has a src
      for (const tag of html.match(/<script\b[^>]*>/g) ?? []) expect(tag, file).toMatch(/\ssrc=/);
    }
  });

  it('is obeyed by the pages, with their wasm, formulas, scenes and exercises; an injected inline script never runs', async () => {
    const { page, errors } = await openPage(browser.context);
    await page.goto(baseUrl);
    await page.waitForSelector('.lesson-card');
    for (const { id } of readyLessons()) {
      await gotoLesson(page, lessonAddress(baseUrl, id));
      await page.locator('.step-exercises').first().scrollIntoViewIfNeeded();
      await page.waitForSelector('.step-exercises[data-engine="ready"]');
      await page.locator('.katex').first().waitFor();
    }
    await page.goto(`${baseUrl}report.html`);
    await page.waitForSelector('#grades-file');
    expect(errors).toEqual([]);

    // The policy is live: an inline script a bug (or an attacker) would insert is refused, and reported.
    page.allowCspViolations = true;
    const ran = await page.evaluate(async () => {
      const reported = new Promise((resolve) =>
        document.addEventListener('securitypolicyviolation', (e) => resolve(e.violatedDirective), {
          once: true,
        }),
      );
      const script = document.createElement('script');
      script.textContent = 'window.__inline = true';
      document.head.append(script);
      return { inline: window.__inline === true, directive: await reported };
    });
    expect(ran).toEqual({ inline: false, directive: 'script-src-elem' });
    await page.close();
  }, 120_000); // every ready lesson is opened with all its widgets: about 6 s each on a loaded 2-core machine
});

describe('files are data, never markup', () => {
  it('an imported progress file with hostile names and strings is shown as text', async () => {
    const { page, errors } = await openPage(browser.context);
    const { id, lesson } = readyLessons()[0];
    const state = emptyState();
    state.student = { id: HOSTILE.slice(0, 60), name: HOSTILE, localId: null };
    state.lessons[id] = {
      lastStep: lesson.steps[0].id,
      understood: [],
      widgets: { [`${lesson.steps[0].id}/0`]: { label: HOSTILE, angles: [HOSTILE, 1, 2] } },
      answers: {},
      updatedAt: 1,
    };
    const file = join(tmpdir(), `m3d-hostile-${process.pid}.json`);
    await writeFile(file, JSON.stringify(state));
    await page.goto(baseUrl);
    await page.setInputFiles('#state-panel input[type=file]', file);
    await page.waitForSelector('.state-message.ok');
    await gotoLesson(page, lessonAddress(baseUrl, id));
    await page.locator('.step-exercises').first().scrollIntoViewIfNeeded();
    await page.waitForSelector('.step-exercises[data-engine="ready"]');
    expect(await page.evaluate(() => window.__pwned)).toBeUndefined();
    expect(await page.locator('img[src="x"]').count()).toBe(0);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('a details.json with hostile exercise keys and misconception codes is shown as text', async () => {
    const engine = await loadExerciseEngine();
    const c = course();
    const files = [{ 'l1/frame': ['transposed', 'right'] }, { 'l1/frame': 'right' }].map((plan, i) => ({
      name: `${i}.json`,
      content: JSON.stringify(studentSubmission(engine, c, { id: `s${i}`, name: `Student ${i}` }, plan)),
    }));
    const details = JSON.stringify(detailsJson(c, gradeClass(engine, c, files, null), engine.version));
    const json = (s) => JSON.stringify(s).slice(1, -1);
    const hostile = details
      .replaceAll('l1/frame', json(HOSTILE))
      .replaceAll('transposed', json(`${HOSTILE}x`));
    const { page, errors } = await openPage(browser.context);
    await page.goto(`${baseUrl}report.html`);
    await page.setInputFiles('#grades-file', {
      name: 'details.json',
      mimeType: 'application/json',
      buffer: Buffer.from(hostile),
    });
    await page.waitForSelector('#report-body table');
    expect(await page.textContent('#report-body')).toContain(HOSTILE);
    expect(await page.evaluate(() => window.__pwned)).toBeUndefined();
    expect(await page.locator('img[src="x"]').count()).toBe(0);
    expect(errors).toEqual([]);
    await page.close();
  });
});
