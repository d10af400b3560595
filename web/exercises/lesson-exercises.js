import './exercises.css';
import { courseId, exerciseSettings, showSolutions } from '../app/course-config.js';
import { t } from '../i18n/i18n.js';
import { getExerciseEngine } from './engine.js';
import { loadLesson } from '../app/course-data.js';
import { currentStudent, mountIdentityPanel } from './identity.js';
import { settleAnonymousRecord } from './carry-over.js';
import { notePlace, restorePlace, visibleTop } from '../app/reading-place.js';

/**
 * The exercises of a lesson page: each step's exercises ("step" in lesson.json) after that step's text, and one
 * identity panel before the first of them. Changing the student id remakes every panel with that student's variants.
 *
 * The exercise engine is its own WebAssembly module, fetched only when an exercise opens: when the reader comes
 * near a step's exercises (within about a screen), not before, so a page read for its text and widgets loads only
 * the rotation core. Each host says where it stands in `data-engine`: "waiting", "loading", "ready" or "failed".
 */

/** How far below (or above) the screen an exercise host opens the engine: about one screen ahead of the reader. */
const OPEN_MARGIN = '100% 0px';

/**
 * @param {{
 *   lesson: { id: string, exercises?: object[] },
 *   steps: { step: { id: string }, section: HTMLElement }[],
 *   store: import('../state/store.js').Store,
 *   lang: 'fr'|'en'
 * }} options
 * @returns {{ ready: Promise<void>, watch(): void, setLanguage(lang: 'fr'|'en'): void }} ready: the page can go on
 *   (the exercises' places are set; the engine comes when one opens); watch: call once the page is laid out, from
 *   then on the reader's coming near an exercise opens the engine
 */
export function mountLessonExercises({ lesson, steps, store, lang }) {
  // In the order the page shows them (step by step), which is also how they are numbered.
  let exercises = steps.flatMap(({ step }) => (lesson.exercises ?? []).filter((e) => e.step === step.id));
  const hosts = new Map(); // step id → its exercises' container
  for (const { step, section } of steps) {
    if (!exercises.some((e) => e.step === step.id)) continue;
    const host = document.createElement('div');
    host.className = 'step-exercises';
    // After the step's text and widgets, before its "understood" foot.
    section.insertBefore(host, section.querySelector('.step-foot'));
    hosts.set(step.id, host);
  }
  let mounted = [];
  let identity = null;
  let opening = null;
  const setState = (state) => hosts.forEach((host) => (host.dataset.engine = state));
  setState('waiting');

  async function open() {
    setState('loading');
    let engine;
    let mountExercise;
    let misconceptions;
    let contents;
    try {
      // The panels (and markdown-it, which words them), the feedback's words and the exercises themselves (the page
      // has the lesson's outline: web/app/course-data.js) come with the engine, not with the page (issue 11).
      [engine, { mountExercise }, { default: misconceptions }, contents] = await Promise.all([
        getExerciseEngine(),
        import('./panel.js'),
        import('../../lessons/misconceptions.json'),
        loadLesson(lesson.id),
      ]);
    } catch (error) {
      setState('failed');
      for (const host of hosts.values())
        host.textContent = t('exercises.broken', lang, { reason: error.message });
      return;
    }
    const whole = new Map((contents.exercises ?? []).map((e) => [e.id, e]));
    exercises = exercises.map((e) => whole.get(e.id) ?? e);
    const first = [...hosts.values()][0];
    const identityHost = document.createElement('div');
    first.prepend(identityHost);
    // Answers given under the anonymous id before the student gave theirs: carried over or kept as practice, never
    // dropped (carry-over.js). Run for this lesson's exercises whenever its panels are made.
    const settleAnonymousWork = () => {
      const { id, localId } = store.student();
      if (!id || !localId || id === localId) return;
      for (const exercise of exercises) {
        const record = store.exerciseRecord(lesson.id, exercise.id);
        if (!record || record.studentId !== localId) continue;
        let settled;
        try {
          settled = settleAnonymousRecord(engine, {
            courseId,
            lessonId: lesson.id,
            exercise,
            record,
            toId: id,
          });
        } catch {
          settled = { outcome: 'practice' }; // lesson data the engine refuses: keep the answers, grade nothing
        }
        store.settleAnonymousRecord(lesson.id, exercise.id, localId, settled.outcome, settled.record);
      }
    };
    const mountAll = () => {
      for (const panel of mounted) panel.destroy();
      settleAnonymousWork();
      const student = currentStudent(store);
      mounted = exercises.map((exercise, i) =>
        mountExercise(hosts.get(exercise.step), {
          exercise,
          number: i + 1,
          engine,
          table: misconceptions,
          lang,
          courseId,
          // points, attempts and whether it counts: the course configuration's, over the lesson's own
          settings: { ...exerciseSettings(lesson.id, exercise), showSolutions },
          student,
          lessonId: lesson.id,
          store,
        }),
      );
    };
    // The panels may appear above what the reader looks at (the engine opens a screen ahead): keep the paragraph
    // (or scene, or heading) at the top of the screen where it was (web/app/reading-place.js).
    const main = steps[0]?.section.closest('main') ?? document.body;
    const place = notePlace(main, visibleTop());
    identity = mountIdentityPanel(identityHost, { store, lang, onChange: mountAll });
    mountAll();
    restorePlace(main, place, { hold: false });
    holdPlaceUntilFonts(main, place);
    setState('ready');
  }
  const openOnce = () => (opening ??= open());

  // Watched once the page is laid out (before, every host sits near the top and would open at once).
  function watch() {
    if (hosts.size === 0 || opening) return;
    if (typeof IntersectionObserver === 'undefined') return void openOnce();
    const observer = new IntersectionObserver(
      (entries) => {
        if (!entries.some((e) => e.isIntersecting)) return;
        observer.disconnect();
        openOnce();
      },
      { rootMargin: OPEN_MARGIN },
    );
    hosts.forEach((host) => observer.observe(host));
  }

  return {
    ready: Promise.resolve(),
    watch,
    setLanguage(next) {
      lang = next;
      identity?.setLanguage(next);
      for (const panel of mounted) panel.setLanguage(next);
    },
  };
}

/**
 * The panels' formulas may need a KaTeX font the prose did not (the big delimiters' KaTeX_Size2): it arrives a
 * moment after the panels, which then grow above the reader again, and the browser's scroll anchoring does not
 * always follow. Once the fonts asked for have come, the reader's paragraph is put back where it was, unless the
 * reader has scrolled, typed or clicked meanwhile (the page never pulls against them).
 */
function holdPlaceUntilFonts(main, place) {
  if (!place || !document.fonts) return;
  const reader = new AbortController();
  let moved = false;
  for (const type of ['wheel', 'touchstart', 'keydown', 'pointerdown'])
    window.addEventListener(type, () => (moved = true), { signal: reader.signal, passive: true, once: true });
  document.fonts.ready.then(() => {
    reader.abort();
    if (!moved) restorePlace(main, place, { hold: false });
  });
}
