// The French typography rules (web/content/french-typography.js): what they change, what they must leave alone
// (maths, code, placeholders, addresses), that a second pass changes nothing, and that every place French text is
// rendered applies them: the lessons' prose (built by web/content/prose-build.js), the Markdown of exercises, the
// interface strings.
import { describe, expect, it } from 'vitest';
import { NNBSP, frenchTypography, typeset } from '../../web/content/french-typography.js';
import { renderInline, renderMarkdown } from '../../web/content/markdown.js';
import { renderLessonProse } from '../../web/content/prose-build.js';
import * as md from '../../web/content/markdown.js';
import { STRINGS } from '../../web/i18n/strings.js';
import { t } from '../../web/i18n/i18n.js';

const N = NNBSP;

/** Typographic faults in rendered French text, found independently of the rules (placeholders set aside). */
const faults = (text) =>
  [
    ...text
      .replace(/\{\w+\}/g, 'X')
      .matchAll(/\p{L}'\p{L}|[ \u00a0][;:!?]|\p{L}[;!?](?=\s|$)|«(?!\u202f)|(?<!\u202f)»/gu),
  ].map((m) => m[0]);

describe('frenchTypography', () => {
  it.each([
    ['Attention: voici', `Attention${N}: voici`],
    ['Attention : voici', `Attention${N}: voici`],
    ['Attention\u00a0: voici', `Attention${N}: voici`],
    ['un ; deux', `un${N}; deux`],
    ['Vraiment?', `Vraiment${N}?`],
    ['Bravo !', `Bravo${N}!`],
    ['Quoi?!', `Quoi${N}?!`],
    ['(a, b) : c', `(a, b)${N}: c`],
    ['vaut 30° ; puis', `vaut 30°${N}; puis`],
    ['« bonjour »', `«${N}bonjour${N}»`],
    ['«bonjour»', `«${N}bonjour${N}»`],
    ['«\u00a0bonjour\u00a0»', `«${N}bonjour${N}»`],
    ["l'axe d'un repère, aujourd'hui", 'l’axe d’un repère, aujourd’hui'],
    [
      'L’angle doit être compris entre {min}° et {max}°.',
      'L’angle doit être compris entre {min}° et {max}°.',
    ],
  ])('%j → %j', (input, expected) => {
    expect(frenchTypography(input)).toBe(expected);
  });

  it.each([
    ["la dérivée $y'$ et $$f'(x) : g$$", "la dérivée $y'$ et $$f'(x) : g$$"],
    ['le code `a ? b : c` et `std::vector`', 'le code `a ? b : c` et `std::vector`'],
    ["une formule \\(a'\\)", "une formule \\(a'\\)"],
    ['voir https://example.org/a?b=1&c=d:e', 'voir https://example.org/a?b=1&c=d:e'],
    ['voir www.example.org/x?y', 'voir www.example.org/x?y'],
    ['écrire à prof@example.org', 'écrire à prof@example.org'],
    ['« {text} » est lu', `«${N}{text}${N}» est lu`],
    ['à 10:30, a::b', 'à 10:30, a::b'],
  ])('leaves maths, code, placeholders and addresses alone: %j', (input, expected) => {
    expect(frenchTypography(input)).toBe(expected);
  });

  it('is idempotent: a second pass changes nothing', () => {
    const samples = [
      "Attention: l'axe « x » ; vraiment?! $y'$ `a ? b` https://a.b/c?d",
      'Bravo ! « {text} » : fin',
      "Quoi ?!  l'un ; l'autre : « a »",
    ];
    for (const s of samples) {
      const once = frenchTypography(s);
      expect(frenchTypography(once)).toBe(once);
    }
  });

  it('leaves what is not text as it is, and English untouched', () => {
    expect(frenchTypography('')).toBe('');
    expect(frenchTypography(undefined)).toBe(undefined);
    expect(typeset('Note: it is « here » ?', 'en')).toBe('Note: it is « here » ?');
    expect(typeset('Note: ici', 'fr')).toBe(`Note${N}: ici`);
  });
});

describe('where French text is rendered', () => {
  it('Markdown in French gets the rules outside maths, code and links; English does not', () => {
    const source = "Note : l'axe $y'$ et `a ? b : c` ; voir https://example.org/?q=1 !";
    const fr = renderMarkdown(source, 'fr');
    expect(fr).toContain(`Note${N}: l’axe`);
    expect(fr).toContain(`${N}; voir`);
    expect(fr).toContain(`${N}!`);
    expect(fr).toContain('<code>a ? b : c</code>');
    expect(fr).toContain('href="https://example.org/?q=1"');
    expect(fr).toContain('>https://example.org/?q=1</a>');
    // the prime is still a prime inside KaTeX's output (its TeX annotation keeps the source)
    expect(fr).toContain('y&#x27;</annotation>');
    const en = renderMarkdown(source, 'en');
    expect(en).toContain("Note : l'axe");
    expect(renderInline("Bravo l'ami!", 'fr')).toBe(`Bravo l’ami${N}!`);
  });

  it('a short formula keeps the sign after it on its line (one unbreakable span); a long one may break', () => {
    const html = renderInline('le repère $0$ : la matrice', 'fr');
    expect(html).toMatch(new RegExp(`^le repère <span class="nobr"><eq>.*</eq>${N}:</span> la matrice$`));
    expect(renderInline('le repère $0$ et la matrice', 'fr')).not.toContain('nobr');
    expect(renderInline('soit $a + b + c + d + e + f + g + h$ : la somme', 'fr')).not.toContain('nobr');
  });

  it('a lesson step built for the page holds French typography, and a fenced code block does not', () => {
    const markdown = [
      '# Titre',
      '',
      "Intro : l'idée.",
      '',
      "## L'étape {#step-one}",
      '',
      'Voici « ceci » : $a : b$ ?',
      '',
      '```cpp',
      "auto x = a ? b : c; // l'axe",
      '```',
    ].join('\n');
    const prose = renderLessonProse(md, markdown, "Résumé : l'essentiel", 'fr');
    expect(prose.summaryHtml).toBe(`Résumé${N}: l’essentiel`);
    expect(prose.introHtml).toContain(`Intro${N}: l’idée.`);
    expect(prose.sections[0].titleHtml).toBe('L’étape');
    expect(prose.sections[0].html).toContain(`«${N}ceci${N}»${N}:`);
    expect(prose.sections[0].html).toContain("auto x = a ? b : c; // l'axe");
  });

  it('every French interface string is looked up with French typography', () => {
    const found = Object.keys(STRINGS).flatMap((key) => faults(t(key, 'fr')).map((f) => `${key}: ${f}`));
    expect(found).toEqual([]);
    expect(faults("l'axe : « a »")).toHaveLength(4); // the check itself finds faults
    // a parameter is the reader's text: it is inserted as typed, after the rules ran on the template
    expect(t('exercises.invalidField', 'fr', { box: "a'b : c" })).toContain(`«${N}a'b : c${N}»`);
  });
});
