import { pick, t } from '../i18n/i18n.js';
import { renderInline, renderMarkdown } from '../content/markdown.js';
import { attachFeedback } from './feedback.js';
import { buildInputs } from './inputs.js';
import { answerMarkdown, fillTemplate } from './values.js';

/**
 * One exercise of a lesson: its statement with the student's variant, inputs for its answer type, Check, hints, the
 * worked solution, and a practice mode. Every variant and every grade comes from the exercise engine (web/core/exercise-engine.js); this
 * file only shows them and keeps the record.
 *
 * The graded variant is attempt 0 of deriveSeed(course id, student id, "<lesson>/<exercise>", attempt), the seed the
 * instructor's grader regrades with (docs/submissions.md). Its record (raw answers, each
 * graded attempt with its time and result, hints and solution seen) is saved in the student's state; invalid input
 * is reported and never counted. Practice variants are attempts 1, 2, … and live in memory only, so practising never
 * changes the graded record.
 */

const VERDICT_KEYS = {
  correct: 'exercises.correct',
  partial: 'exercises.partial',
  wrong: 'exercises.wrong',
  invalid: 'exercises.invalid',
};

const emptyRecord = (studentId) => ({
  studentId,
  draft: { fields: [] },
  attempts: [],
  hintsShown: 0,
  solutionShown: false,
});

/** A score × points for a sentence: at most two decimals, a comma in French. */
function pointsText(x, lang) {
  const text = String(Math.round(x * 100) / 100);
  return lang === 'fr' ? text.replace('.', ',') : text;
}

/**
 * @param {HTMLElement} host
 * @param {{
 *   exercise: object, number: number, engine: import('../core/exercise-engine').ExerciseEngine, table: object, lang: 'fr'|'en',
 *   courseId: string, student: { id: string }, lessonId: string,
 *   settings: { counts: boolean, points: number, attempts: number, showSolutions: boolean },
 *   store: import('../state/store.js').Store
 * }} options exercise: one entry of lesson.json's "exercises"; number: its place in the lesson (1, 2, …);
 *   settings: from the course configuration (web/app/course-config.js)
 * @returns {{ setLanguage(lang: 'fr'|'en'): void, destroy(): void }}
 */
export function mountExercise(host, options) {
  const { exercise, number, engine, table, courseId, student, lessonId, store, settings } = options;
  let lang = options.lang;
  const maxAttempts = settings.attempts;
  const points = settings.points;
  const seedKey = `${lessonId}/${exercise.id}`;

  const root = document.createElement('article');
  root.className = 'exercise';
  root.id = `exercise-${exercise.id}`;
  root.dataset.exercise = exercise.id;
  root.dataset.kind = exercise.kind;
  root.innerHTML = `
    <header class="ex-head">
      <h3 class="ex-title"></h3>
      <span class="ex-points"></span>
      <span class="ex-mode"></span>
    </header>
    <p class="ex-earlier" hidden></p>
    <div class="ex-statement prose"></div>
    <form class="ex-form" novalidate>
      <div class="ex-inputs-slot"></div>
      <div class="ex-actions">
        <button type="submit" class="ex-check"></button>
        <span class="ex-attempts"></span>
      </div>
    </form>
    <div class="ex-feedback" role="status" aria-live="polite" tabindex="-1"></div>
    <ol class="ex-hints"></ol>
    <div class="ex-help">
      <button type="button" class="ex-hint-button"></button>
      <button type="button" class="ex-solution-button"></button>
      <button type="button" class="ex-practice-new"></button>
      <button type="button" class="ex-practice-back"></button>
    </div>
    <section class="ex-solution" hidden>
      <h4 class="ex-solution-title"></h4>
      <div class="ex-solution-body prose"></div>
    </section>`;
  host.append(root);
  const $ = (selector) => root.querySelector(selector);

  // The variant on screen: attempt 0 (graded) or a practice attempt, with its record.
  let attempt = 0;
  let practiceCount = 0;
  let seed = '';
  let variant = null;
  let inputs = null;
  let record = null;
  let feedback = null; // the last result with its words, re-worded on a language switch
  let failure = null; // lesson data the engine refused (bad params): shown instead of the exercise

  const graded = () => attempt === 0;
  const finished = () =>
    record.solutionShown || record.attempts.length >= maxAttempts || record.attempts.some((a) => a.correct);
  const persist = () => {
    if (graded()) store.setExerciseRecord(lessonId, exercise.id, record);
  };

  function load(nextAttempt) {
    attempt = nextAttempt;
    feedback = null;
    failure = null;
    seed = engine.deriveSeed(courseId, student.id, seedKey, attempt);
    root.dataset.seed = seed;
    root.dataset.mode = graded() ? 'graded' : 'practice';
    try {
      variant = engine.generate(exercise.kind, exercise.params ?? {}, seed);
    } catch (error) {
      failure = error.message;
      variant = null;
    }
    // This student's record: the current one, or the one kept while another id worked here (store.js); a record of
    // another id is another variant, kept beside this one, never replaced.
    const saved = graded() ? store.exerciseRecordFor(lessonId, exercise.id, student.id) : undefined;
    record = saved ? structuredClone(saved) : emptyRecord(student.id);
    const slot = $('.ex-inputs-slot');
    slot.replaceChildren();
    inputs = null;
    if (variant) {
      inputs = buildInputs(variant.answer, {
        lang,
        optionWords: exercise.options,
        units: variant.units,
        readBox: (text, unit) => engine.readBox(text, unit),
        onInput: () => {
          record.draft = inputs.read();
          persist();
        },
      });
      slot.append(inputs.element);
      inputs.fill(record.draft);
      const last = record.attempts.at(-1);
      if (last && graded()) feedback = attachFeedback(table, { status: 'graded', ...last }, exercise);
    }
    render();
  }

  function check() {
    if (!variant || finished()) return;
    inputs.clearMarks();
    const submission = inputs.read();
    let result;
    try {
      result = engine.grade(
        exercise.kind,
        exercise.params ?? {},
        seed,
        submission,
        exercise.partialCredit ?? {},
      );
    } catch (error) {
      failure = error.message;
      return render();
    }
    feedback = attachFeedback(table, result, exercise, submission);
    record.draft = submission;
    if (result.status === 'invalid') {
      render();
      inputs.mark(result.field);
      return;
    }
    record.attempts.push({
      at: Date.now(),
      ...submission,
      correct: result.correct,
      score: result.score,
      misconception: result.misconception,
    });
    // Out of attempts: the worked solution comes by itself.
    if (!result.correct && record.attempts.length >= maxAttempts && settings.showSolutions) showSolution();
    persist();
    render();
    // A graded answer may disable the form (the button the student pressed with it): the reader's focus goes to
    // what the answer earned, not back to the top of the page (issue 12).
    $('.ex-feedback').focus();
  }

  /** The solution is shown from now on, and the record says when (the grader shows what came after it). */
  function showSolution() {
    record.solutionShown = true;
    record.solutionShownAt ??= Date.now();
  }

  function render() {
    $('.ex-title').textContent = t('exercises.title', lang, { n: number });
    $('.ex-points').textContent = t(
      settings.counts ? 'exercises.points' : 'exercises.pointsNotCounted',
      lang,
      {
        points: pointsText(points, lang),
      },
    );
    $('.ex-mode').textContent = graded() ? '' : t('exercises.practiceBadge', lang, { n: attempt });
    $('.ex-mode').hidden = graded();
    renderEarlierWork();
    if (failure || !variant) {
      $('.ex-statement').textContent = t('exercises.broken', lang, { reason: failure ?? '' });
      $('.ex-form').hidden = true;
      $('.ex-help').hidden = true;
      return;
    }
    $('.ex-form').hidden = false;
    $('.ex-help').hidden = false;
    $('.ex-statement').innerHTML = renderMarkdown(
      fillTemplate(pick(exercise.statement, lang), variant.values, lang),
      lang,
    );
    inputs.setLanguage(lang);

    const done = finished();
    inputs.setDisabled(done);
    const check = $('.ex-check');
    check.textContent = t('exercises.check', lang);
    check.disabled = done;
    $('.ex-attempts').textContent = t('exercises.attempts', lang, {
      used: record.attempts.length,
      max: maxAttempts,
    });

    renderFeedback();

    const hints = exercise.hints ?? [];
    $('.ex-hints').replaceChildren(
      ...hints.slice(0, record.hintsShown).map((hint, i) => {
        const li = document.createElement('li');
        li.className = 'ex-hint prose';
        li.innerHTML = renderMarkdown(
          `**${t('exercises.hintLabel', lang, { n: i + 1 })}** ${fillTemplate(pick(hint, lang), variant.values, lang)}`,
          lang,
        );
        return li;
      }),
    );
    const hintButton = $('.ex-hint-button');
    hintButton.hidden = record.hintsShown >= hints.length;
    hintButton.textContent = t('exercises.showHint', lang, { n: record.hintsShown + 1, total: hints.length });

    const solutionButton = $('.ex-solution-button');
    solutionButton.hidden =
      !settings.showSolutions || record.solutionShown || record.attempts.some((a) => a.correct);
    solutionButton.disabled = record.attempts.length === 0;
    solutionButton.textContent = t(
      graded() ? 'exercises.showSolution' : 'exercises.showSolutionPractice',
      lang,
    );
    solutionButton.title = record.attempts.length === 0 ? t('exercises.solutionAfterAttempt', lang) : '';

    const solved = record.attempts.some((a) => a.correct);
    const solution = $('.ex-solution');
    solution.hidden = !settings.showSolutions || !(record.solutionShown || solved);
    if (!solution.hidden) {
      $('.ex-solution-title').textContent = t('exercises.solution', lang);
      const text = pick(exercise.solution, lang);
      const answer = answerMarkdown(variant.answer, variant.expected, lang, exercise.options);
      const withAnswer = text.includes('{{answer}}')
        ? text.replaceAll('{{answer}}', answer)
        : `${text}\n\n${t('exercises.expected', lang)} ${answer}`;
      $('.ex-solution-body').innerHTML = renderMarkdown(fillTemplate(withAnswer, variant.values, lang), lang);
    }

    $('.ex-practice-new').textContent = t('exercises.practiceNew', lang);
    $('.ex-practice-back').textContent = t('exercises.practiceBack', lang);
    $('.ex-practice-back').hidden = graded();
  }

  /** Work done before the student gave their id: carried over (same variant) or kept as practice, and said so. */
  function renderEarlierWork() {
    const note = $('.ex-earlier');
    const kept = graded() ? (store.lesson(lessonId).practice?.[exercise.id] ?? []) : [];
    const attempts = kept.reduce((n, r) => n + r.attempts.length, 0);
    if (graded() && record.carriedFrom) note.textContent = t('exercises.earlierCarried', lang);
    else if (kept.length) note.textContent = t('exercises.earlierPractice', lang, { n: attempts });
    else note.textContent = '';
    note.hidden = note.textContent === '';
  }

  function renderFeedback() {
    const box = $('.ex-feedback');
    box.replaceChildren();
    box.dataset.verdict = feedback?.verdict ?? '';
    if (!feedback) return;
    const head = document.createElement('p');
    head.className = 'ex-verdict';
    const earned = feedback.verdict === 'invalid' ? 0 : feedback.score * points;
    head.textContent = t(VERDICT_KEYS[feedback.verdict], lang, {
      earned: pointsText(earned, lang),
      points: pointsText(points, lang),
    });
    box.append(head);
    if (feedback.explanation) {
      const why = document.createElement('p');
      why.className = 'ex-explanation';
      why.innerHTML = renderInline(feedback.explanation[lang], lang); // the words may hold $…$ formulas
      // With several boxes, say which one the core could not read (it is also outlined).
      const where = feedback.verdict === 'invalid' ? inputs.fieldLabel(feedback.field) : null;
      if (where) why.prepend(document.createTextNode(t('exercises.invalidField', lang, { box: where })));
      box.append(why);
    }
    if (feedback.verdict === 'wrong' || feedback.verdict === 'partial') {
      const left = maxAttempts - record.attempts.length;
      const next = document.createElement('p');
      next.className = 'ex-next';
      next.textContent =
        left > 0 && !record.solutionShown
          ? t('exercises.attemptsLeft', lang, { n: left })
          : t(
              settings.showSolutions ? 'exercises.noAttemptsLeft' : 'exercises.noAttemptsLeftNoSolution',
              lang,
            );
      box.append(next);
    }
  }

  root.querySelector('.ex-form').addEventListener('submit', (event) => {
    event.preventDefault();
    check();
  });
  $('.ex-hint-button').addEventListener('click', () => {
    record.hintsShown += 1;
    persist();
    render();
    root.querySelectorAll('.ex-hint')[record.hintsShown - 1]?.scrollIntoView({ block: 'nearest' });
  });
  $('.ex-solution-button').addEventListener('click', () => {
    if (record.attempts.length === 0 || !settings.showSolutions) return;
    showSolution(); // seeing the worked solution ends the graded attempts
    persist();
    render();
  });
  $('.ex-practice-new').addEventListener('click', () => {
    practiceCount += 1;
    load(practiceCount);
    root.scrollIntoView({ block: 'nearest' });
  });
  $('.ex-practice-back').addEventListener('click', () => load(0));

  load(0);

  return {
    setLanguage(next) {
      lang = next;
      render();
    },
    destroy() {
      root.remove();
    },
  };
}
