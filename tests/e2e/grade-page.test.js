// The grading page in Chromium (issue 21, §5): the instructor gives the LMS's zip and the grading worksheet, offline,
// and downloads the same gradebook the command line writes from the same files; a bad roster gets its reason in the
// page's language.
import { spawnSync } from 'node:child_process';
import { createRequire } from 'node:module';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { strToU8, zipSync } from 'fflate';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { DESKTOP, PHONE, horizontalOverflow, launchBrowser, openPage, screenshot } from './browser.js';
import { readyLessons } from './course.js';
import { loadExerciseEngine } from '../../web/core/exercise-engine.js';
import { courseDefinition } from '../../web/grader/course.js';
import { studentSubmission } from '../grader/fixtures.js';

const baseUrl = inject('baseUrl');
const bin = fileURLToPath(new URL('../../bin/grade-submissions.js', import.meta.url));
const COURSE = JSON.parse(readFileSync(new URL('../../course.json', import.meta.url), 'utf8'));
const WAIT = 60_000;
const dir = mkdtempSync(join(tmpdir(), 'grade-page-'));
const AXE = createRequire(import.meta.url).resolve('axe-core/axe.min.js');

/** axe-core's serious and critical violations on the page as it is now. */
async function seriousViolations() {
  if (!(await page.evaluate(() => 'axe' in window))) await page.evaluate(readFileSync(AXE, 'utf8')); // the CSP refuses addScriptTag's inline script
  return page.evaluate(async () => {
    const result = await window.axe.run(document, { resultTypes: ['violations'] });
    return result.violations
      .filter((v) => v.impact === 'serious' || v.impact === 'critical')
      .map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`);
  });
}

let browser;
let page;
let errors;
beforeAll(async () => {
  const engine = await loadExerciseEngine();
  const lessons = Object.fromEntries(readyLessons().map(({ id, lesson }) => [id, lesson]));
  const course = courseDefinition(COURSE, lessons);
  const [first, second] = course.exercises;
  const alice = studentSubmission(engine, course, { id: 'e001', name: 'Alice' }, { [first.key]: 'right' });
  const bob = studentSubmission(engine, course, { id: 'e002', name: 'Bob' }, { [second.key]: 'right' });
  const spoof = studentSubmission(engine, course, { id: 'e001', name: 'Alice' }, {}, '2026-12-09T00:00:00Z');
  writeFileSync(
    join(dir, 'submissions.zip'),
    zipSync({
      'Alice Martin_101_assignsubmission_file_/a.json': strToU8(JSON.stringify(alice)),
      'Bob Durand_102_assignsubmission_file_/b.json': strToU8(JSON.stringify(bob)),
      'Bob Durand_102_assignsubmission_file_/hers.json': strToU8(JSON.stringify(spoof)),
    }),
  );
  writeFileSync(
    join(dir, 'worksheet.csv'),
    [
      'Identifier,Full name,ID number,Email address,Status,Grade,Maximum Grade,Grade can be changed,Last modified (submission),Last modified (grade),Feedback comments',
      '"Participant 101","Alice Martin",e001,alice@example.org,Submitted,,20.00,Yes,-,-,',
      '"Participant 102","Bob Durand",e002,bob@example.org,Submitted,,20.00,Yes,-,-,',
      '"Participant 103","Chloé Petit",e003,chloe@example.org,No submission,,20.00,Yes,-,-,',
    ].join('\r\n'),
  );
  writeFileSync(join(dir, 'bad-roster.csv'), 'Prénom;Groupe\r\nAlice;A\r\n');
  browser = await launchBrowser({ locale: 'en-GB' });
  ({ page, errors } = await openPage(browser.context));
});
afterAll(() => browser?.close());

async function gradeOnPage({ roster, scaleTo }) {
  await page.locator('input[name="submissions"]').setInputFiles(join(dir, 'submissions.zip'));
  await page.locator('input[name="roster"]').setInputFiles(join(dir, roster));
  await page.locator('input[name="scaleTo"]').fill(scaleTo);
  await page.locator('.grade-go').click();
}

describe('grade.html', () => {
  it('grades offline and offers the files the command line writes, identical', async () => {
    await page.goto(`${baseUrl}grade.html`);
    await page.waitForSelector('.grade-form', { timeout: WAIT });
    // the engine and the lessons come as the page opens: from now on, no network
    await page.waitForFunction(
      () => performance.getEntriesByType('resource').some((r) => r.name.endsWith('.wasm')),
      null,
      {
        timeout: WAIT,
      },
    );
    await browser.context.setOffline(true);
    await gradeOnPage({ roster: 'worksheet.csv', scaleTo: '20' });
    await page.waitForSelector('.grade-results[data-state="done"]', { timeout: WAIT });
    const files = await page.$$eval('.grade-downloads a', (links) =>
      links.map((a) => a.getAttribute('download')),
    );
    expect(files).toEqual([
      'gradebook.csv',
      'unmatched.csv',
      'canvas-gradebook.csv',
      'grading-worksheet.csv',
      'details.csv',
      'details.json',
    ]);
    // Downloaded as an instructor does, by clicking the link (a fetch of its blob: address is refused by the CSP's
    // connect-src, and is not what a person does).
    const text = async (name) => {
      const [download] = await Promise.all([
        page.waitForEvent('download'),
        page.click(`a[download="${name}"]`),
      ]);
      return readFileSync(await download.path(), 'utf8');
    };
    const summary = await page.textContent('.grade-summary');
    expect(summary).toMatch(/Graded: 2 student\(s\)/);
    expect(summary).toMatch(
      /Bob Durand_102_assignsubmission_file_\/hers\.json: uploaded by Bob Durand \(e002\)/,
    );
    await browser.context.setOffline(false);

    const out = join(dir, 'cli');
    const cli = spawnSync(
      process.execPath,
      [bin, '--roster', 'worksheet.csv', '--scale-to', '20', '--lang', 'en', '--out', out, 'submissions.zip'],
      { cwd: dir, encoding: 'utf8' },
    );
    expect(cli.status, cli.stderr).toBe(0);
    for (const name of [
      'gradebook.csv',
      'unmatched.csv',
      'canvas-gradebook.csv',
      'grading-worksheet.csv',
      'details.csv',
    ])
      expect(await text(name), name).toBe(readFileSync(join(out, name), 'utf8'));
    const strip = (json) => ({ ...JSON.parse(json), generatedAt: 'x' });
    expect(strip(await text('details.json'))).toEqual(strip(readFileSync(join(out, 'details.json'), 'utf8')));

    expect(await seriousViolations()).toEqual([]);
    await screenshot(page, 'grade-page-desktop');
    await page.setViewportSize(PHONE);
    expect(await horizontalOverflow(page)).toBeLessThanOrEqual(0);
    await screenshot(page, 'grade-page-phone');
    await page.setViewportSize(DESKTOP);
    expect(errors).toEqual([]);
  }, 180_000);

  it('refuses a bad roster with its reason, in French when the page is French', async () => {
    await page.click('button[data-lang="fr"]');
    await page.waitForFunction(() => document.documentElement.lang === 'fr', null, { timeout: WAIT });
    // the last run is worded again in French
    await page.waitForSelector('.grade-results[data-state="done"]', { timeout: WAIT });
    expect(await page.textContent('.grade-summary')).toMatch(/^Cours mouvements-3d\u202f: /);
    await gradeOnPage({ roster: 'bad-roster.csv', scaleTo: '' });
    await page.waitForSelector('.grade-results[data-state="failed"]', { state: 'attached', timeout: WAIT });
    expect(await page.textContent('.grade-message')).toBe(
      'Liste de la classe refusée\u202f: aucune colonne numéro d’étudiant (colonnes trouvées\u202f: prénom, groupe)',
    );
  }, 120_000);
});
