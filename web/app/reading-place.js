/**
 * Where the reader is, kept across a change that rewrites the page's text (a language switch): the block of the
 * lesson nearest the top of the window (a paragraph, a formula, a heading, a scene, an exercise) is noted with its
 * distance from the top, and after the change the page is scrolled so that the same block is at the same place.
 * The same element if it is still in the page (something was added around it: the exercises opening), else the
 * block at the same place in the lesson's list of blocks, which both languages share: the lessons' fr.md and
 * en.md are written paragraph for paragraph (docs/adding-a-lesson.md).
 */

const SCENES = '.step-aside > .widget';

/** The blocks a reader's place is told by, in document order. */
const BLOCKS = [
  '.lesson-head > *',
  '.lesson-intro > *',
  '.step-text h2',
  '.step-text .prose > *',
  '.step-aside > .widget',
  '.step-exercises > *',
  '.step-foot',
  '.lesson-nav',
].join(', ');

/**
 * @param {ParentNode} root the lesson (main)
 * @param {number} top the window's first visible line, below the sticky header (px from the viewport's top)
 * @returns {{ block: Element, index: number, offset: number } | null} which block reaches the top line first, and
 *   where its top is
 */
export function notePlace(root, top) {
  const blocks = [...root.querySelectorAll(BLOCKS)];
  let best = null;
  blocks.forEach((block, index) => {
    const rect = block.getBoundingClientRect();
    if (rect.height === 0 || rect.bottom <= top) return;
    // The highest block still (partly) on screen (on a phone the order on screen is not the document's), text
    // before scenes: a scene beside the text starts with its step, above the paragraph being read.
    const text = !block.matches(SCENES);
    if (!best || (text && !best.text) || (text === best.text && rect.top < best.offset))
      best = { block, index, offset: rect.top, text };
  });
  return best;
}

/**
 * Scrolls so that the block noted by notePlace is where it was.
 * @param {ParentNode} root
 * @param {{ block: Element, index: number, offset: number } | null} place
 * @param {{ hold?: boolean }} [options] hold: keep correcting for a few frames (what the change re-renders later)
 */
export function restorePlace(root, place, { hold = true } = {}) {
  if (!place) return;
  const block = place.block.isConnected ? place.block : root.querySelectorAll(BLOCKS)[place.index];
  if (!block) return;
  const correct = () => {
    const shift = block.getBoundingClientRect().top - place.offset;
    if (Math.abs(shift) >= 1) window.scrollBy({ top: shift, behavior: 'instant' });
  };
  correct();
  if (!hold) return;
  // What the change re-renders in the next frames (widgets' captions, fonts) moves the text again, and the
  // browser's own scroll anchoring may then follow another element: hold the block for a few frames, unless a
  // newer change holds another one (two holds would pull the page both ways).
  // Whoever scrolls meanwhile (the reader, a link) ends the hold: the page never pulls against them.
  const token = (holding = {});
  let frames = HOLD_FRAMES;
  let scrolled = window.scrollY;
  const holdOn = () => {
    if (holding !== token || window.scrollY !== scrolled) return;
    correct();
    scrolled = window.scrollY;
    if (--frames > 0) requestAnimationFrame(holdOn);
  };
  requestAnimationFrame(holdOn);
}

/** The hold in progress (restorePlace): a newer one replaces it. */
let holding = null;

/** How many frames restorePlace keeps the block in place after the change. */
const HOLD_FRAMES = 12;

/** @returns {number} the first line of the window that the sticky site header does not cover */
export function visibleTop() {
  return Math.max(0, document.querySelector('.site-header')?.getBoundingClientRect().bottom ?? 0);
}
