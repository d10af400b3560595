/**
 * The part of a step's prose that tells the reader what to do in its scenes: a step opens with a paragraph led by
 * a bold phrase ("**À faire.**", "**Try it.**") and the task runs until the next paragraph led by one ("**Le cadre
 * mathématique.**"). Its blocks get the class `task`; on a phone the stylesheet puts the step's scenes right after
 * them, next to the text that uses them, instead of after the whole step (web/styles/lesson.css).
 * A prose that does not open with a lead-in has its first block as its task.
 */

/** @param {Element} el @returns {boolean} a paragraph that opens with bold words */
const opensWithLeadIn = (el) =>
  el.tagName === 'P' && el.firstChild?.nodeType === Node.ELEMENT_NODE && el.firstChild.tagName === 'STRONG';

/**
 * Marks the task blocks of a step's rendered prose.
 * @param {HTMLElement} prose the step's `.prose` element, its HTML already in place
 * @returns {HTMLElement[]} the blocks marked
 */
export function markStepTask(prose) {
  const blocks = [...prose.children];
  for (const block of blocks) block.classList.remove('task');
  if (blocks.length === 0) return [];
  let end = 1;
  if (opensWithLeadIn(blocks[0])) while (end < blocks.length && !opensWithLeadIn(blocks[end])) end++;
  const task = blocks.slice(0, end);
  for (const block of task) block.classList.add('task');
  return task;
}
