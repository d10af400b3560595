/**
 * Splits a lesson's Markdown (fr.md / en.md) into its step sections. A section opens with a level-2 heading that
 * carries the step's id, `## Titre de l'étape {#step-id}` (docs/architecture.md); text before the first one is the
 * introduction. Headings inside fenced code blocks do not count.
 */

const STEP_HEADING = /^##\s+(.+?)\s*\{#([a-z0-9]+(?:-[a-z0-9]+)*)\}\s*$/;
const FENCE = /^\s*(`{3,}|~{3,})/;

/**
 * @param {string} markdown
 * @returns {{ intro: string, sections: { id: string, title: string, body: string }[] }}
 */
export function splitSections(markdown) {
  const intro = [];
  const sections = [];
  let fence = null;
  for (const line of markdown.replace(/\r\n?/g, '\n').split('\n')) {
    const fenceMatch = line.match(FENCE);
    if (fenceMatch) {
      if (!fence) fence = fenceMatch[1][0];
      else if (fenceMatch[1][0] === fence) fence = null;
    }
    const heading = !fence && line.match(STEP_HEADING);
    if (heading) {
      sections.push({ id: heading[2], title: heading[1], lines: [] });
    } else {
      (sections.length ? sections[sections.length - 1].lines : intro).push(line);
    }
  }
  return {
    intro: intro.join('\n').trim(),
    sections: sections.map(({ id, title, lines }) => ({ id, title, body: lines.join('\n').trim() })),
  };
}

/**
 * A lesson's introduction without its level-1 title (the page prints the title from lesson.json).
 * @param {string} intro
 */
export function introWithoutTitle(intro) {
  return intro.replace(/^#\s+.*(\n|$)/, '').trim();
}
