import { describe, expect, it } from 'vitest';
import {
  lessonProsePlugin,
  renderLessonCard,
  renderLessonProse,
  withoutTexAnnotations,
} from '../../web/content/prose-build.js';
import * as md from '../../web/content/markdown.js';
import { lessonsDir, readLesson, readLessonFile, readyIds } from './course-files.js';
import { courseConfigPath } from '../../vite.config.js';

const LESSON =
  '# Leçon\n\nIntro $x$.\n\n## Deux repères {#two-frames}\n\nTexte $R^T R = I$.\n\n' +
  '::: erratum\nLa planche dit $w$.\n:::\n\n## Forme $\\cos$ {#cosine-form}\n\n**B**\n';

describe('the lessons prose rendered at build time', () => {
  it('gives the summary, the introduction without its title, and each step with its title as written and as HTML', () => {
    const prose = renderLessonProse(md, LESSON, 'Des $3$ repères', 'fr');
    expect(prose.summaryHtml).toContain('class="katex"');
    expect(prose.summaryHtml).not.toContain('<p>'); // inline: it sits inside the page's own <p class="summary">
    expect(prose.introHtml).toMatch(/^<p>Intro <eq><span class="katex">/);
    expect(prose.introHtml).not.toContain('Leçon');
    expect(prose.sections.map((s) => [s.id, s.title])).toEqual([
      ['two-frames', 'Deux repères'],
      ['cosine-form', 'Forme $\\cos$'],
    ]);
    expect(prose.sections[1].titleHtml).toContain('class="katex"');
    expect(prose.sections[0].html).toContain(
      '<aside class="erratum" role="note"><p class="erratum-label">Erratum</p>',
    );
    expect(prose.sections[0].html).toContain('class="katex"');
    expect(prose.sections[1].html).toBe('<p><strong>B</strong></p>\n');
  });

  it('gives the home page only the summary and the step titles', () => {
    expect(renderLessonCard(md, LESSON, 'Des $3$ repères', 'fr')).toEqual({
      summaryHtml: md.renderInline('Des $3$ repères', 'fr'),
      stepTitles: { 'two-frames': 'Deux repères', 'cosine-form': 'Forme $\\cos$' },
    });
  });

  // One test per lesson: each renders two languages' worth of KaTeX, about half a second apiece on a loaded machine.
  it.each(readyIds())(
    'renders every step of the ready lesson %s, in both languages, without a TeX error',
    (id) => {
      const lesson = readLesson(id);
      for (const lang of ['fr', 'en']) {
        const prose = renderLessonProse(md, readLessonFile(id, `${lang}.md`), lesson.summary[lang], lang);
        expect(prose.sections.map((s) => s.id)).toEqual(lesson.steps.map((s) => s.id));
        const all = [
          prose.summaryHtml,
          prose.introHtml,
          ...prose.sections.flatMap((s) => [s.titleHtml, s.html]),
        ];
        for (const html of all) expect(html, `${id} ${lang}`).not.toMatch(/katex-error|\$\$/);
        expect(all.join('').match(/class="katex"/g)?.length ?? 0, `${id} ${lang}`).toBeGreaterThan(10);
      }
    },
  );
});

describe('the vite plugin', () => {
  const plugin = lessonProsePlugin({ alias: { '@course-config': courseConfigPath } });
  const load = (id) => {
    const watched = [];
    return plugin.load
      .call({ addWatchFile: (f) => watched.push(f) }, id)
      .then((result) => ({ result, watched }));
  };
  const moduleValue = (code) => JSON.parse(code.replace(/^export default /, '').replace(/;$/, ''));

  it('serves ?prose and ?card as modules of the rendered lesson, and watches the files they come from', async () => {
    const id = readyIds()[0];
    const lesson = readLesson(id);
    const { result, watched } = await load(`${lessonsDir}${id}/en.md?prose`);
    const full = renderLessonProse(md, readLessonFile(id, 'en.md'), lesson.summary.en, 'en');
    const served = moduleValue(result.code);
    // the same prose, less the TeX source KaTeX copies into its MathML (nothing in the page reads it)
    expect(served.sections.map((s) => s.id)).toEqual(full.sections.map((s) => s.id));
    full.sections.forEach((s, i) => expect(served.sections[i].html).toBe(withoutTexAnnotations(s.html)));
    expect(served.introHtml).toBe(withoutTexAnnotations(full.introHtml));
    expect(full.sections.some((s) => s.html.includes('<annotation encoding="application/x-tex">'))).toBe(
      true,
    );
    expect(result.code).not.toContain('application/x-tex');
    expect(result.code).toContain('<math');
    expect(watched).toEqual([`${lessonsDir}${id}/en.md`, `${lessonsDir}${id}/lesson.json`]);
    const card = moduleValue((await load(`${lessonsDir}${id}/fr.md?card`)).result.code);
    expect(Object.keys(card.stepTitles)).toEqual(lesson.steps.map((s) => s.id));
  }, 20_000);

  it('drops a formula’s TeX annotation and nothing else', () => {
    const html = md.renderMarkdown('Texte $x^2 < y$ et $\\theta$.', 'fr');
    const cut = withoutTexAnnotations(html);
    expect(cut).not.toContain('annotation');
    expect(cut.replace(/<semantics>|<\/semantics>/g, '')).toBe(
      html
        .replace(/<annotation encoding="application\/x-tex">[^<]*<\/annotation>/g, '')
        .replace(/<semantics>|<\/semantics>/g, ''),
    );
    expect(cut).toContain('<mi>θ</mi>');
    expect(cut).toContain('class="katex-html"');
  });

  it('leaves every other file to vite', async () => {
    for (const id of [`${lessonsDir}x/en.md`, `${lessonsDir}x/en.md?raw`, `${lessonsDir}x/lesson.json`]) {
      expect((await load(id)).result).toBeNull();
    }
  });
});
