// The French and English prose of a lesson go paragraph for paragraph: the same blocks (paragraphs, formulas,
// lists, notes) in each step. A language switch finds the reader's paragraph again by its place in the step
// (web/app/reading-place.js), so a lesson whose two texts differ in shape would lose the reader.
import { describe, expect, it } from 'vitest';
import { lessonFileExists, lessonFolders, readLessonFile } from './course-files.js';
import { markdownRenderer } from '../../web/content/markdown.js';
import { introWithoutTitle, splitSections } from '../../web/content/sections.js';

/** The top-level blocks of a Markdown text, as the renderer parses it: "paragraph", "math_block", … */
function blocks(markdown, lang) {
  return markdownRenderer(lang)
    .parse(markdown, {})
    .filter((token) => token.level === 0 && token.nesting !== -1)
    .map((token) => token.type.replace(/_open$/, ''));
}

/** @returns {Record<string, string[]>} "intro" and each step id → its blocks */
function shape(markdown, lang) {
  const { intro, sections } = splitSections(markdown);
  return {
    intro: blocks(introWithoutTitle(intro), lang),
    ...Object.fromEntries(sections.map(({ id, body }) => [id, blocks(body, lang)])),
  };
}

it('tells shapes apart', () => {
  expect(shape('## A {#a}\n\nOne.\n\nTwo.', 'en')).not.toEqual(shape('## A {#a}\n\nOne. Two.', 'en'));
  expect(shape('## A {#a}\n\nOne.\n\n$$x$$', 'en').a).toEqual(['paragraph', 'math_block']);
});

const lessons = lessonFolders().filter(
  (id) => lessonFileExists(id, 'fr.md') && lessonFileExists(id, 'en.md'),
);
describe.each(lessons)('lesson %s', (id) => {
  it('fr.md and en.md have the same blocks, step by step', () => {
    expect(shape(readLessonFile(id, 'en.md'), 'en')).toEqual(shape(readLessonFile(id, 'fr.md'), 'fr'));
  });
});
