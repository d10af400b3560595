import { describe, expect, it } from 'vitest';
import { introWithoutTitle, splitSections } from '../../web/content/sections.js';
import { renderMarkdown } from '../../web/content/markdown.js';
import { highlightCpp } from '../../web/content/cpp-highlight.js';

describe('splitting a lesson into step sections', () => {
  it('opens a section at each "## Title {#id}" and keeps the text before as the introduction', () => {
    const md =
      '# Leçon\n\nIntro.\n\n## Deux repères {#two-frames}\n\nTexte $x$.\n\n## Forme $\\cos$ {#cosine-form}\nB\n';
    const { intro, sections } = splitSections(md);
    expect(introWithoutTitle(intro)).toBe('Intro.');
    expect(sections).toEqual([
      { id: 'two-frames', title: 'Deux repères', body: 'Texte $x$.' },
      { id: 'cosine-form', title: 'Forme $\\cos$', body: 'B' },
    ]);
  });

  it('ignores headings inside fenced code and level-2 headings without an id', () => {
    const md = '## A {#a}\n```md\n## Not a step {#b}\n```\n## Plain heading\n';
    const { sections } = splitSections(md);
    expect(sections.map((s) => s.id)).toEqual(['a']);
    expect(sections[0].body).toContain('## Not a step {#b}');
  });
});

describe('rendering Markdown', () => {
  it('typesets $…$ and $$…$$ with KaTeX', () => {
    const html = renderMarkdown('Inline $R^T R = I$.\n\n$$\\det R = +1$$\n', 'en');
    expect(html.match(/class="katex"/g)).toHaveLength(2);
    expect(html).toContain('katex-display');
    expect(html).not.toContain('$$');
  });

  it('renders ::: erratum blocks as a visible, labelled note in the page language', () => {
    const md = '::: erratum\nThe slide reads $w$; the correct form is **z**, because …\n:::\n';
    const fr = renderMarkdown(md, 'fr');
    expect(fr).toMatch(/^<aside class="erratum" role="note"><p class="erratum-label">Erratum<\/p>/);
    expect(fr).toContain('<strong>z</strong>');
    expect(fr).toContain('class="katex"');
    expect(renderMarkdown('::: erratum Slide “SLERP”\nx\n:::\n', 'en')).toContain('Erratum — Slide “SLERP”');
  });

  it('gives {#id} headings their id, and does not pass raw HTML through', () => {
    expect(renderMarkdown('### Sub {#sub-part}\n', 'en')).toBe('<h3 id="sub-part">Sub</h3>\n');
    expect(renderMarkdown('<script>alert(1)</script>', 'en')).not.toContain('<script>');
  });
});

describe('the C++ code view', () => {
  it('highlights without changing the text, and escapes it', () => {
    const source = '#include <glm/glm.hpp>\n// turn\nglm::mat3 R = glm::mat3(1.0); if (a < b) return "x";';
    const html = highlightCpp(source);
    expect(html).toContain('<span class="tok-preprocessor">#include &lt;glm/glm.hpp&gt;</span>');
    expect(html).toContain('<span class="tok-comment">// turn</span>');
    expect(html).toContain('<span class="tok-keyword">return</span>');
    const text = html
      .replace(/<[^>]+>/g, '')
      .replace(/&lt;/g, '<')
      .replace(/&gt;/g, '>')
      .replace(/&quot;/g, '"');
    expect(text.replace(/&amp;/g, '&').replace(/&#39;/g, "'")).toBe(source);
  });
});
