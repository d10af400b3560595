// Messages in the reader's language (issue 12, item 7): every error a student or an instructor can meet in the
// site (a refused number, a refused answer, a refused import, a refused export, a refused file in the class report)
// is walked through its codes and found in French and in English, different, with the same placeholders.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { STRINGS, loadPageStrings } from '../../web/i18n/strings.js';
import { t } from '../../web/i18n/i18n.js';
import { REFUSAL_KEYS } from '../../web/controls/number-reader/refusals.js';
import { importRefusal } from '../../web/state/import-refusal.js';
import { validateGrades } from '../../web/report/class-report.js';
import { emptyState } from '../../web/state/schema.js';
import { Store } from '../../web/state/store.js';
import table from '../../lessons/misconceptions.json';

// The class report's words come with its page (web/i18n/strings.js).
await loadPageStrings('report');

const source = (path) => readFileSync(fileURLToPath(new URL(`../../${path}`, import.meta.url)), 'utf8');
const placeholders = (text) => [...text.matchAll(/\{(\w+)\}/g)].map((m) => m[1]).sort();

function bilingual(key) {
  const words = STRINGS[key];
  expect(words, key).toBeDefined();
  expect(words.fr.trim().length, `${key}.fr`).toBeGreaterThan(10);
  expect(words.en.trim().length, `${key}.en`).toBeGreaterThan(10);
  expect(words.fr, key).not.toBe(words.en);
  expect(placeholders(words.fr), key).toEqual(placeholders(words.en));
}

/** Every import a student can try, and the key of its message. */
const IMPORTS = [
  ['not JSON', '{', 'state.import.notJson'],
  [
    'a submission file',
    JSON.stringify({ format: 'mouvements-3d/submission', version: 1 }),
    'state.import.submission',
  ],
  ['a grades file', JSON.stringify({ format: 'mouvements-3d/grades', version: 1 }), 'state.import.grades'],
  ['another JSON', JSON.stringify({ hello: 'world' }), 'state.import.otherFile'],
  ['a newer version', JSON.stringify({ ...emptyState(), schema: 99 }), 'state.import.newer'],
  ['a damaged file', JSON.stringify({ ...emptyState(), lessons: { x: 1 } }), 'state.import.broken'],
];

describe('every error a student or an instructor can see, in French and English', () => {
  it.each(Object.entries(REFUSAL_KEYS))('the number reader’s refusal %s', (_code, key) => bilingual(key));

  it('the invalid answers the engine reports besides the reader’s', () => {
    for (const [code, entry] of Object.entries(table.invalid)) {
      for (const words of [entry, entry.noField].filter(Boolean)) {
        expect(words.fr.length, code).toBeGreaterThan(10);
        expect(words.en.length, code).toBeGreaterThan(10);
        expect(words.fr, code).not.toBe(words.en);
      }
    }
  });

  it.each(IMPORTS)('an import of %s', (_what, text, key) => {
    // the store's own problems for that file (English sentences for developers)
    const data = new Map();
    const store = new Store(
      {
        getItem: (k) => data.get(k) ?? null,
        setItem: (k, v) => data.set(k, v),
        removeItem: (k) => data.delete(k),
      },
      { schedule: (fn) => (fn(), 0), cancel: () => {} },
    );
    const problems = store.importText(text);
    expect(problems.length).toBeGreaterThan(0);
    const refusal = importRefusal(text, problems);
    expect(refusal.key).toBe(key);
    bilingual(key);
    // the French message is French all through: no sentence of the store's problems in it
    const french = t(refusal.key, 'fr', refusal.params);
    expect(french).toMatch(/^Import refusé\u202f: /);
    if (key !== 'state.import.broken') for (const p of problems) expect(french).not.toContain(p);
  });

  it('the export', () => {
    for (const key of ['state.submitted', 'state.submittedAnonymous', 'state.exportFailed']) bilingual(key);
  });

  it('each reason the class report refuses a file for', () => {
    const reasons = new Set();
    for (const value of [
      null,
      { format: 'mouvements-3d/submission' },
      { format: 'mouvements-3d/grades', version: 2 },
      { format: 'mouvements-3d/grades', version: 1, course: {}, students: [] },
    ])
      reasons.add(validateGrades(value).reason);
    // and every reason the validator's source can return
    for (const m of source('web/report/class-report.js').matchAll(/reason: '([a-z-]+)'/g)) reasons.add(m[1]);
    expect([...reasons].sort()).toEqual(['incomplete', 'not-grades', 'submission', 'version']);
    for (const reason of reasons) bilingual(`report.error.${reason}`);
    bilingual('report.notJson');
  });
});
