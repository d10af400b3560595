import { describe, expect, it } from 'vitest';
import { validate } from './schema.js';
import {
  lessonFileExists,
  lessonFolders,
  lessonSchema,
  manifest,
  manifestSchema,
  readLesson,
  readLessonFile,
  readyIds,
} from './course-files.js';
import { splitSections } from '../../web/content/sections.js';
import { WIDGETS, loadAllWidgetSchemas } from '../../web/widgets/registry.js';

// the schemas load with their widget; these tests read them all
await loadAllWidgetSchemas();
import { readdirSync } from 'node:fs';
import { lessonsDir } from './course-files.js';

describe('lessons/manifest.json', () => {
  it('validates against its schema', () => {
    expect(validate(manifestSchema, manifest)).toEqual([]);
  });

  it('lists each lesson once, with the first two ready', () => {
    const ids = manifest.lessons.map((l) => l.id);
    expect(new Set(ids).size).toBe(ids.length);
    expect(readyIds().slice(0, 2)).toEqual(['frames-cosine', 'euler-angles']);
  });

  it('lists every lesson folder (adding a lesson is a folder plus a manifest entry)', () => {
    const listed = manifest.lessons.map((l) => l.id);
    expect(lessonFolders().filter((folder) => !listed.includes(folder))).toEqual([]);
  });
});

// Every ready lesson, and any other folder that already holds a lesson.json (a lesson being written is checked too).
const lessonIds = [
  ...new Set([...readyIds(), ...lessonFolders().filter((id) => lessonFileExists(id, 'lesson.json'))]),
];

describe.each(lessonIds)('lesson %s', (id) => {
  it('has a lesson.json', () => {
    expect(lessonFileExists(id, 'lesson.json'), `lessons/${id}/lesson.json is missing`).toBe(true);
  });
  if (!lessonFileExists(id, 'lesson.json')) return;
  const lesson = readLesson(id);
  const stepIds = (lesson.steps ?? []).map((s) => s.id);

  it('validates against lessons/lesson.schema.json', () => {
    expect(validate(lessonSchema, lesson)).toEqual([]);
  });

  it('is named like its folder and has unique step ids', () => {
    expect(lesson.id).toBe(id);
    expect(new Set(stepIds).size).toBe(stepIds.length);
  });

  it.each(['fr', 'en'])('has %s.md with one section per step, in the order of the steps', (lang) => {
    expect(lessonFileExists(id, `${lang}.md`), `lessons/${id}/${lang}.md is missing`).toBe(true);
    const { sections } = splitSections(readLessonFile(id, `${lang}.md`));
    expect(sections.map((s) => s.id)).toEqual(stepIds);
    for (const section of sections)
      expect(section.title.length, `${lang}.md #${section.id} title`).toBeGreaterThan(0);
  });

  it('names only widgets that exist in web/widgets/registry.js, with props they accept', () => {
    const uses = lesson.steps.flatMap((step) =>
      (step.widgets ?? []).map(({ widget, props }, index) => ({
        where: `${step.id}/${index}`,
        widget,
        props,
      })),
    );
    const missing = uses
      .filter((u) => !Object.hasOwn(WIDGETS, u.widget))
      .map((u) => `${u.where}: ${u.widget}`);
    expect(missing, 'widgets named by the lesson but not in the registry').toEqual([]);
    for (const { where, widget, props } of uses) {
      expect(validate(WIDGETS[widget].props, props ?? {}), `${where} ${widget} props`).toEqual([]);
    }
  });

  it('has a code file for every step that asks for one, and no code file without a step', () => {
    const codeDir = `${lessonsDir}${id}/code`;
    const files = lessonFileExists(id, 'code') ? readdirSync(codeDir) : [];
    for (const step of lesson.steps) {
      if (typeof step.code === 'string' || step.code === true) {
        const file = typeof step.code === 'string' ? step.code : `${step.id}.cpp`;
        expect(files, `${id} step ${step.id}: code/${file}`).toContain(file);
      }
    }
    const named = new Set(
      lesson.steps.flatMap((s) => [`${s.id}.cpp`, typeof s.code === 'string' ? s.code : []]),
    );
    expect(files.filter((f) => !named.has(f))).toEqual([]);
  });
});
