import { existsSync, readFileSync, readdirSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { runnerImport } from 'vite';
import { introWithoutTitle, splitSections } from './sections.js';
import { writeKatexSubsets } from './katex-font-subsets.js';

/**
 * The lessons' prose rendered at build time: markdown-it and KaTeX run here, in node, when vite builds (or serves)
 * the site, and a page receives HTML. So KaTeX's CSS and fonts ship to the browser, and markdown-it does not; the
 * home page's summaries need no JS renderer at all (issue 11, page weight).
 *
 * Two views of a lesson's `<lang>.md`, imported with a query:
 * - `lessons/<id>/<lang>.md?prose` (the lesson page): summary, introduction and every step, as HTML;
 * - `lessons/<id>/<lang>.md?card` (the home page): the summary as HTML and the steps' titles as written.
 *
 * The renderer is the site's own (web/content/markdown.js, the one the exercises use live), passed in as `md`.
 */

/** @typedef {{ renderMarkdown(markdown: string, lang: string): string, renderInline(text: string, lang: string): string }} Renderer */

/**
 * @param {Renderer} md
 * @param {string} markdown the lesson's fr.md or en.md
 * @param {string} summary the lesson's summary in that language (lesson.json; it may hold $…$)
 * @param {'fr'|'en'} lang
 * @returns {{ summaryHtml: string, introHtml: string, sections: { id: string, title: string, titleHtml: string,
 *   html: string }[] }} title: the step's title as written (Markdown), titleHtml: rendered inline
 */
export function renderLessonProse(md, markdown, summary, lang) {
  const { intro, sections } = splitSections(markdown);
  return {
    summaryHtml: md.renderInline(summary, lang),
    introHtml: md.renderMarkdown(introWithoutTitle(intro), lang),
    sections: sections.map(({ id, title, body }) => ({
      id,
      title,
      titleHtml: md.renderInline(title, lang),
      html: md.renderMarkdown(body, lang),
    })),
  };
}

/**
 * KaTeX's MathML copy of a formula (what screen readers read) ends with the formula's TeX source as an
 * `<annotation>`, which nothing in the page reads: dropped from what a page receives (3.6 KB of lesson 1's 36 KB
 * gzipped). The MathML itself stays.
 * @param {string} html
 * @returns {string}
 */
export const withoutTexAnnotations = (html) =>
  html.replace(/<annotation encoding="application\/x-tex">[^<]*<\/annotation>/g, '');

/** @param {ReturnType<typeof renderLessonProse>} prose @returns {ReturnType<typeof renderLessonProse>} */
const forThePage = (prose) => ({
  summaryHtml: withoutTexAnnotations(prose.summaryHtml),
  introHtml: withoutTexAnnotations(prose.introHtml),
  sections: prose.sections.map((s) => ({
    ...s,
    titleHtml: withoutTexAnnotations(s.titleHtml),
    html: withoutTexAnnotations(s.html),
  })),
});

/**
 * @param {Renderer} md
 * @param {string} markdown
 * @param {string} summary
 * @param {'fr'|'en'} lang
 * @returns {{ summaryHtml: string, stepTitles: Record<string, string> }} step id → title as written
 */
export function renderLessonCard(md, markdown, summary, lang) {
  const { sections } = splitSections(markdown);
  return {
    summaryHtml: md.renderInline(summary, lang),
    stepTitles: Object.fromEntries(sections.map(({ id, title }) => [id, title])),
  };
}

const LESSONS_DIR = fileURLToPath(new URL('../../lessons/', import.meta.url));
const VIEW = /[\\/]lessons[\\/][^\\/]+[\\/](fr|en)\.md\?(prose|card)$/;
const OUTLINE = /[\\/]lessons[\\/][^\\/]+[\\/]lesson\.json\?outline$/;

/**
 * A lesson.json as the lesson and home pages first need it: everything but the exercises' contents (statements,
 * answers, hints and feedback in two languages: 5 of lesson 1's 6 KB gzipped), each exercise reduced to its id and
 * step. The exercise panels load the whole file when they open (web/exercises/lesson-exercises.js).
 * @param {object} lesson
 * @returns {object}
 */
export function lessonOutline(lesson) {
  return {
    ...lesson,
    ...(lesson.exercises ? { exercises: lesson.exercises.map(({ id, step }) => ({ id, step })) } : {}),
  };
}
const VIEWS = {
  prose: (...args) => forThePage(renderLessonProse(...args)),
  card: (...args) => {
    const card = renderLessonCard(...args);
    return { ...card, summaryHtml: withoutTexAnnotations(card.summaryHtml) };
  },
};

/** @returns {string} the summary a lesson.json gives in `lang`, '' if none */
function summaryOf(lessonJsonPath, lang) {
  const lesson = JSON.parse(readFileSync(lessonJsonPath, 'utf8'));
  const summary = lesson.summary?.[lang];
  return typeof summary === 'string' ? summary : '';
}

/**
 * The vite plugin that serves those two views (a JS module whose default export is the object above). markdown.js
 * is loaded through vite's module runner, not node's import: it reaches the interface strings, which vite gathers
 * with import.meta.glob. Loaded once per build (or dev server: restart it after editing markdown.js).
 * @param {{ alias?: Record<string, string> }} [options] the site's resolve aliases
 * @returns {import('vite').Plugin}
 */
export function lessonProsePlugin({ alias = {} } = {}) {
  let renderer = null;
  const loadRenderer = () =>
    (renderer ??= runnerImport(fileURLToPath(new URL('./markdown.js', import.meta.url)), {
      configFile: false,
      logLevel: 'error',
      resolve: { alias },
    }).then((result) => result.module));
  return {
    name: 'lesson-prose',
    enforce: 'pre',
    // KaTeX's fonts cut to the characters of every lesson's formulas, before any CSS is processed.
    async buildStart() {
      const md = await loadRenderer();
      const htmls = [];
      for (const folder of readdirSync(LESSONS_DIR)) {
        for (const lang of ['fr', 'en']) {
          const file = join(LESSONS_DIR, folder, `${lang}.md`);
          const lessonJson = join(LESSONS_DIR, folder, 'lesson.json');
          if (!existsSync(file) || !existsSync(lessonJson)) continue;
          this.addWatchFile(file);
          const prose = renderLessonProse(md, readFileSync(file, 'utf8'), summaryOf(lessonJson, lang), lang);
          htmls.push(
            prose.summaryHtml,
            prose.introHtml,
            ...prose.sections.flatMap((s) => [s.titleHtml, s.html]),
          );
        }
      }
      await writeKatexSubsets(htmls);
    },
    async load(id) {
      if (OUTLINE.test(id)) {
        const file = id.slice(0, id.lastIndexOf('?'));
        this.addWatchFile(file);
        const outline = lessonOutline(JSON.parse(readFileSync(file, 'utf8')));
        return { code: `export default ${JSON.stringify(outline)};`, map: null };
      }
      const match = id.match(VIEW);
      if (!match) return null;
      const [, lang, view] = match;
      const file = id.slice(0, id.lastIndexOf('?'));
      const lessonJson = join(dirname(file), 'lesson.json');
      this.addWatchFile(file);
      this.addWatchFile(lessonJson);
      const md = await loadRenderer();
      const data = VIEWS[view](md, readFileSync(file, 'utf8'), summaryOf(lessonJson, lang), lang);
      return { code: `export default ${JSON.stringify(data)};`, map: null };
    },
  };
}
