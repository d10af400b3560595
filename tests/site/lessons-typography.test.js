// French typography of the lessons' French text (fr.md and every "fr" string of lesson.json and
// misconceptions.json): curly apostrophes, a no-break space before ; : ! ? and inside « ». Maths,
// code, placeholders and heading ids are left alone: a prime in $y'$ is not an apostrophe.
import { describe, expect, it } from 'vitest';
import { lessonFileExists, lessonFolders, readLesson, readLessonFile } from './course-files.js';
import misconceptions from '../../lessons/misconceptions.json';
import manifest from '../../lessons/manifest.json';

const PROTECTED = /(\$\$[\s\S]*?\$\$|\$[^$\n]*?\$|`[^`\n]*`|\{#[^}]*\}|\{\{[^}]*\}\}|\]\([^)]*\))/;
/** The text of `s` outside maths, code, placeholders, heading ids and link targets. */
const prose = (s) =>
  s
    .split(PROTECTED)
    .filter((_, i) => i % 2 === 0)
    .join(' ');

/** @returns {string[]} the typographic faults of a French text, each with its context */
export function frenchTypographyFaults(text) {
  const t = prose(text);
  const faults = [];
  const context = (i) => JSON.stringify(t.slice(Math.max(0, i - 20), i + 5));
  for (const m of t.matchAll(/'/g)) faults.push(`straight apostrophe ${context(m.index)}`);
  for (const m of t.matchAll(/ [;:!?](?=\s|$)/g))
    faults.push(`plain space before ${m[0][1]} ${context(m.index)}`);
  for (const m of t.matchAll(/«(?![\u00a0\u202f])/g))
    faults.push(`no no-break space after « ${context(m.index)}`);
  for (const m of t.matchAll(/(?<![\u00a0\u202f])»/g))
    faults.push(`no no-break space before » ${context(m.index)}`);
  return faults;
}

function frStrings(node, where, out = []) {
  if (Array.isArray(node)) node.forEach((v, i) => frStrings(v, `${where}[${i}]`, out));
  else if (node && typeof node === 'object')
    for (const [k, v] of Object.entries(node))
      if (k === 'fr' && typeof v === 'string') out.push([`${where}.fr`, v]);
      else frStrings(v, `${where}.${k}`, out);
  return out;
}

it('finds the faults it is meant to find', () => {
  expect(frenchTypographyFaults("l'axe : x ; « a » ?")).toHaveLength(6);
  expect(frenchTypographyFaults("l’axe\u00a0: $y'$ et `a ? b`\u202f; «\u00a0a\u00a0»")).toEqual([]);
});

const lessons = lessonFolders().filter((id) => lessonFileExists(id, 'fr.md'));
describe.each(lessons)('lesson %s', (id) => {
  it('fr.md follows French typography', () => {
    expect(frenchTypographyFaults(readLessonFile(id, 'fr.md'))).toEqual([]);
  });
  it('the French strings of lesson.json follow French typography', () => {
    const faults = frStrings(readLesson(id), id).flatMap(([where, s]) =>
      frenchTypographyFaults(s).map((f) => `${where}: ${f}`),
    );
    expect(faults).toEqual([]);
  });
});

it('the French strings of misconceptions.json follow French typography', () => {
  const faults = frStrings(misconceptions, 'misconceptions').flatMap(([where, s]) =>
    frenchTypographyFaults(s).map((f) => `${where}: ${f}`),
  );
  expect(faults).toEqual([]);
});

it('the French strings of manifest.json (course and lesson titles) follow French typography', () => {
  const faults = frStrings(manifest, 'manifest').flatMap(([where, s]) =>
    frenchTypographyFaults(s).map((f) => `${where}: ${f}`),
  );
  expect(faults).toEqual([]);
});
