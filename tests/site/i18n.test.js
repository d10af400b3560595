import { describe, expect, it } from 'vitest';
import { readdirSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { join } from 'node:path';
import { STRINGS, loadAllWidgetStrings } from '../../web/i18n/strings.js';
import { LANGUAGES, languageFromBrowser, t } from '../../web/i18n/i18n.js';

// A widget's strings load with the widget; this test reads the whole table.
await loadAllWidgetStrings();

const webDir = fileURLToPath(new URL('../../web/', import.meta.url));

/** every .js and .html file of the site, except the core (no interface text there) */
function siteSources(dir = webDir) {
  return readdirSync(dir, { withFileTypes: true }).flatMap((entry) => {
    const path = join(dir, entry.name);
    if (entry.isDirectory()) return entry.name === 'core' ? [] : siteSources(path);
    return /\.(js|html)$/.test(entry.name) ? [path] : [];
  });
}

const placeholders = (text) => [...text.matchAll(/\{(\w+)\}/g)].map((m) => m[1]).sort();

describe('interface strings', () => {
  it.each(Object.keys(STRINGS))('%s has French and English, with the same placeholders', (key) => {
    const entry = STRINGS[key];
    expect(Object.keys(entry).sort()).toEqual([...LANGUAGES].sort());
    for (const lang of LANGUAGES) expect(entry[lang].trim().length, `${key}.${lang}`).toBeGreaterThan(0);
    expect(placeholders(entry.fr)).toEqual(placeholders(entry.en));
  });

  it('has every key the site uses, and the site uses every key', () => {
    const sources = siteSources().map((file) => readFileSync(file, 'utf8'));
    const asked = new Set();
    for (const text of sources) {
      for (const m of text.matchAll(/\bt\(\s*'([\w.]+)'/g)) asked.add(m[1]);
      for (const m of text.matchAll(/data-i18n(?:-[\w-]+)?="([\w.]+)"/g)) asked.add(m[1]);
    }
    expect(
      [...asked].filter((key) => !(key in STRINGS)),
      'used but missing',
    ).toEqual([]);
    // A key counts as used when the code names it anywhere (some are picked by a condition, e.g. a ternary);
    // the two Euler kinds are looked up as `euler.${kind}`.
    const named = (key) =>
      sources.some((text) => text.includes(`'${key}'`) || text.includes(`"${key}"`)) ||
      (key.startsWith('euler.') && ['euler.intrinsic', 'euler.extrinsic'].includes(key));
    expect(
      Object.keys(STRINGS).filter((key) => !named(key)),
      'defined but never used',
    ).toEqual([]);
  });

  it('fills placeholders and leaves unknown ones visible', () => {
    expect(t('home.progress', 'en', { done: 2, total: 7 })).toBe('2 of 7 steps understood');
    expect(t('home.progress', 'fr', { done: 2 })).toContain('{total}');
  });
});

describe('the default language', () => {
  it('follows the browser: the first of its languages that the course has', () => {
    expect(languageFromBrowser(['fr-CA', 'en'])).toBe('fr');
    expect(languageFromBrowser(['de-DE', 'en-GB', 'fr'])).toBe('en');
    expect(languageFromBrowser(['FR'])).toBe('fr');
    expect(languageFromBrowser(['de'])).toBe('en');
    expect(languageFromBrowser([])).toBe('en');
  });
});
