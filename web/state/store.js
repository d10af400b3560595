import { emptyLessonState, emptyState, migrateState } from './schema.js';
import { salvageState } from './salvage.js';
import { watchStorage } from './storage-notice.js';
import { mergeExerciseRecords } from './merge.js';

/** The one localStorage key of the course. */
export const STORAGE_KEY = 'mouvements-3d/state';

/** How long changes gather in memory before one write (a drag sends dozens of changes a second). */
export const FLUSH_DELAY_MS = 400;

/**
 * The student's saved state, kept in localStorage. One instance per page (see `getStore`).
 *
 * Two things make it safe and cheap:
 * - Writes are coalesced. A change updates the state in memory at once (the page reads it back immediately) and is
 *   queued; the queue is written at most once per FLUSH_DELAY_MS, and at once when the page is hidden or closed.
 * - Another tab's work is never overwritten. Each queued change is a small idempotent operation ("step s is
 *   understood", "widget k holds v", "this attempt happened"), not a copy of the whole state. A write re-reads what
 *   is stored, replays the queue on top of it, then writes; and a `storage` event from another tab replaces the
 *   state in memory by that tab's, with this tab's queue replayed on top. Ticking "understood" in one tab and another
 *   step in a second tab keeps both; attempts made in two tabs are all kept (mergeExerciseRecords).
 */
export class Store {
  /**
   * @param {Storage} storage usually window.localStorage
   * @param {{ delayMs?: number, schedule?: (fn: () => void, ms: number) => unknown,
   *   cancel?: (handle: unknown) => void }} [options] timers (tests pass their own)
   */
  constructor(storage, { delayMs = FLUSH_DELAY_MS, schedule, cancel } = {}) {
    this.storage = storage;
    this.delayMs = delayMs;
    // Wrapped: a browser's setTimeout called as a method of another object throws "Illegal invocation".
    this.schedule = schedule ?? ((fn, ms) => setTimeout(fn, ms));
    this.cancel = cancel ?? ((handle) => clearTimeout(handle));
    this.listeners = new Set();
    /** problems met while reading what was saved (those parts are dropped; the original text is kept aside) */
    this.loadProblems = [];
    /**
     * What the page's first read found, for the page to say (storage-notice.js): status 'empty' | 'ok' | 'repaired'
     * | 'unreadable' | 'newer' (salvage.js) or 'unavailable' (storage disabled), what was dropped, what was kept.
     * @type {{ status: string, dropped: string[], kept: { lessons: number, answers: number } }}
     */
    this.loadReport = { status: 'empty', dropped: [], kept: { lessons: 0, answers: 0 } };
    /** true when storage holds a newer version's state: this page never overwrites it and works from memory */
    this.readOnly = false;
    /** true once the student chose to import or erase over a newer version's state (kept aside first) */
    this.newerReplaced = false;
    /** @type {((state: object) => void)[]} changes made here and not yet written */
    this.pending = [];
    this.timer = null;
    /** false after a write failed (storage full or disabled): the changes stay queued and are retried */
    this.lastWriteOk = true;
    /** the name of the last write's error ('QuotaExceededError', 'SecurityError'…), null after a good write */
    this.writeError = null;
    this.state = this.read() ?? emptyState();
  }

  /**
   * What is stored now, migrated, damaged parts dropped (salvage.js); null when nothing usable is there (nothing saved
   * yet, storage disabled, an unreadable copy or a newer version's). A damaged or unreadable copy is kept aside under
   * `<key>/unreadable` rather than destroyed; a newer version's is left in place and never overwritten.
   * @param {boolean} [initial] whether this is the page's first read (only then are problems reported)
   * @returns {object|null}
   */
  read(initial = true) {
    let text;
    try {
      text = this.storage.getItem(STORAGE_KEY);
    } catch {
      if (initial) this.loadReport = { ...this.loadReport, status: 'unavailable' };
      return null; // storage disabled (private mode): work in memory
    }
    return text === null ? null : this.parse(text, initial);
  }

  /** @param {string} text @param {boolean} report @returns {object|null} */
  parse(text, report) {
    const { status, state, dropped, kept } = salvageState(text);
    // A newer version's state (another tab may have just written it) is never overwritten by this older page.
    if (status === 'newer' && !this.newerReplaced) this.readOnly = true;
    if (report) {
      this.loadReport = { status, dropped, kept };
      this.loadProblems = dropped;
      const aside =
        (status === 'repaired' || status === 'unreadable') && this.trySet(`${STORAGE_KEY}/unreadable`, text);
      // The repaired state replaces the damaged one only once the original is safe aside (else it stays in place
      // until the next write, when the page's memory is all there is).
      if (status === 'repaired' && aside) this.trySet(STORAGE_KEY, JSON.stringify(state));
    }
    return status === 'ok' || status === 'repaired' ? state : null;
  }

  /** @returns {boolean} whether the write went through */
  trySet(key, text) {
    try {
      this.storage.setItem(key, text);
      return true;
    } catch (error) {
      // Full or disabled storage: setItem wrote nothing, so what was stored before is intact; the page keeps
      // working from memory and says so.
      this.writeError = error?.name ?? 'Error';
      return false;
    }
  }

  /**
   * Applies a change now, in memory, and queues it for the next write.
   * @param {(state: object) => void} operation idempotent: applying it twice, or to another tab's newer state, is
   *   the same as applying it once
   */
  change(operation) {
    operation(this.state);
    this.pending.push(operation);
    this.notify();
    if (this.timer === null) this.timer = this.schedule(() => this.flush(), this.delayMs);
  }

  /** Writes the queued changes now, on top of what another tab may have written since. */
  flush() {
    if (this.timer !== null) this.cancel(this.timer);
    this.timer = null;
    if (!this.pending.length) return;
    // When storage cannot be read, this tab's memory is the only copy; the operations are idempotent, so replaying
    // them on it changes nothing.
    const base = this.read(false) ?? this.state;
    for (const operation of this.pending) operation(base);
    this.state = base;
    this.lastWriteOk = !this.readOnly && this.trySet(STORAGE_KEY, JSON.stringify(base));
    if (this.lastWriteOk) {
      this.pending = [];
      this.writeError = null;
    }
    this.notify();
  }

  /**
   * Another tab wrote: take its state, with this tab's unwritten changes on top.
   * @param {string|null} text the stored text now (null: the other tab's storage was cleared)
   */
  adopt(text) {
    const theirs = text === null ? emptyState() : this.parse(text, false);
    if (!theirs) return;
    for (const operation of this.pending) operation(theirs);
    this.state = theirs;
    this.notify();
  }

  /**
   * Writes pending changes when the page is hidden or closed, and follows other tabs' writes.
   * @param {Window} target the page's window
   */
  attach(target) {
    target.addEventListener('pagehide', () => this.flush());
    target.addEventListener('visibilitychange', () => {
      if (target.document.visibilityState === 'hidden') this.flush();
    });
    target.addEventListener('storage', (event) => {
      if (event.key === STORAGE_KEY) this.adopt(event.newValue);
      else if (event.key === null) this.adopt(null); // localStorage.clear() in another tab
    });
  }

  notify() {
    for (const listener of this.listeners) listener(this.state);
  }

  /** @param {(state: object) => void} listener called after every change, here or from another tab */
  subscribe(listener) {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  /** @param {string} lessonId @returns {object} that lesson's record (read only: change it through the setters) */
  lesson(lessonId) {
    return this.state.lessons[lessonId] ?? emptyLessonState();
  }

  /**
   * @param {string} lessonId
   * @param {(lesson: object) => void} change idempotent, as for `change`
   */
  updateLesson(lessonId, change) {
    const at = Date.now();
    this.change((state) => {
      state.lessons[lessonId] ??= emptyLessonState();
      const lesson = state.lessons[lessonId];
      change(lesson);
      lesson.updatedAt = Math.max(lesson.updatedAt, at);
    });
  }

  /** @param {'fr'|'en'} lang */
  setLanguage(lang) {
    this.change((state) => (state.settings.lang = lang));
  }

  /** @param {string} lessonId @param {string} stepId */
  setLastStep(lessonId, stepId) {
    if (this.lesson(lessonId).lastStep === stepId && this.state.lastLesson === lessonId) return;
    this.change((state) => (state.lastLesson = lessonId));
    this.updateLesson(lessonId, (lesson) => (lesson.lastStep = stepId));
  }

  /** @param {string} lessonId @param {string} stepId @param {boolean} understood */
  setUnderstood(lessonId, stepId, understood) {
    this.updateLesson(lessonId, (lesson) => {
      const others = lesson.understood.filter((id) => id !== stepId);
      lesson.understood = understood ? [...others, stepId] : others;
    });
  }

  /** @param {string} lessonId @param {string} key `<step-id>/<index>` @returns {object|undefined} */
  widgetState(lessonId, key) {
    return this.lesson(lessonId).widgets[key];
  }

  /** @param {string} lessonId @param {string} key @param {object} value plain JSON */
  setWidgetState(lessonId, key, value) {
    // One copy, taken now: the widget may keep mutating its own object; the store never mutates a saved value, so
    // the state in memory and a replay on another tab's state may share it.
    const copy = structuredClone(value);
    this.updateLesson(lessonId, (lesson) => (lesson.widgets[key] = copy));
  }

  /** @returns {{ id: string|null, name: string|null, localId: string|null }} who the exercises are for */
  student() {
    return this.state.student;
  }

  /**
   * @param {{ id?: string|null, name?: string|null, localId?: string|null }} change the parts to set
   */
  setStudent(change) {
    const parts = { ...change };
    this.change((state) => (state.student = { ...state.student, ...parts }));
  }

  /**
   * Gives this browser its anonymous id, unless it has one: two tabs opened together both propose one, and the first
   * written stays (the other tab adopts it), so the work of both is under one id.
   * @param {string} localId
   */
  proposeLocalId(localId) {
    this.change((state) => (state.student = { ...state.student, localId: state.student.localId ?? localId }));
  }

  /**
   * @param {string} lessonId @param {string} exerciseId
   * @returns {object|undefined} the exercise's record (schema.js, ExerciseRecord), read only
   */
  exerciseRecord(lessonId, exerciseId) {
    return this.lesson(lessonId).answers[exerciseId];
  }

  /**
   * The record of an exercise for one student id: the current one, or the one kept for that id while another id
   * worked in this browser (schema.js, `others`).
   * @param {string} lessonId @param {string} exerciseId @param {string} studentId
   * @returns {object|undefined} read only
   */
  exerciseRecordFor(lessonId, exerciseId, studentId) {
    const lesson = this.lesson(lessonId);
    const current = lesson.answers[exerciseId];
    if (current?.studentId === studentId) return current;
    return lesson.others?.[exerciseId]?.find((r) => r.studentId === studentId);
  }

  /**
   * Saves this tab's view of an exercise record. Attempts another tab made meanwhile are kept: the stored record and
   * this one are merged (mergeExerciseRecords), never replaced.
   * @param {string} lessonId @param {string} exerciseId @param {object} record a whole ExerciseRecord
   */
  setExerciseRecord(lessonId, exerciseId, record) {
    const ours = structuredClone(record);
    this.updateLesson(lessonId, (lesson) => {
      // Another student id's record is kept beside, never replaced (switching ids loses nothing); this id's own
      // kept record, if any, comes back and is merged.
      const stored = lesson.answers[exerciseId];
      const kept = lesson.others?.[exerciseId] ?? [];
      const mine =
        stored?.studentId === ours.studentId ? stored : kept.find((r) => r.studentId === ours.studentId);
      const rest = kept.filter((r) => r.studentId !== ours.studentId);
      if (stored && stored.studentId !== ours.studentId && stored.attempts.length) rest.push(stored);
      if (rest.length) (lesson.others ??= {})[exerciseId] = rest;
      else if (lesson.others) delete lesson.others[exerciseId];
      lesson.answers[exerciseId] = mergeExerciseRecords(mine, ours);
    });
    const times = ours.attempts.map((a) => a.at);
    if (times.length) this.change((state) => noteInLedger(state, ours.studentId, 'attempts', times));
  }

  /**
   * The ledger entry of a student id: every graded attempt ever made under it in this browser, and when the
   * progress was erased or replaced since (schema.js). Never shrinks: erase and import keep it.
   * @param {string} studentId
   * @returns {{ attempts: number[], resets: number[] }}
   */
  ledger(studentId) {
    return this.state.ledger?.[studentId] ?? { attempts: [], resets: [] };
  }

  /**
   * Settles a record made under the anonymous id once the student has given theirs (docs/site.md, "No lost work"):
   * 'carry' re-keys it to the student (its attempts regraded on their variant: the same variant, since only then is
   * it carried), 'practice' keeps it beside the student's record as practice, never graded.
   * @param {string} lessonId @param {string} exerciseId
   * @param {string} fromId the anonymous id @param {object} carried the record as the student's ('carry' only)
   * @param {'carry'|'practice'} outcome
   */
  settleAnonymousRecord(lessonId, exerciseId, fromId, outcome, carried) {
    const copy = carried ? structuredClone(carried) : null;
    this.updateLesson(lessonId, (lesson) => {
      const record = lesson.answers[exerciseId];
      if (!record || record.studentId !== fromId) return; // settled already (another tab, a replay)
      if (outcome === 'carry') {
        lesson.answers[exerciseId] = { ...copy, carriedFrom: fromId };
        return;
      }
      lesson.practice ??= {};
      const kept = (lesson.practice[exerciseId] ??= []);
      const key = (r) => JSON.stringify([r.studentId, r.attempts.map((a) => a.at), r.draft]);
      if (!kept.some((r) => key(r) === key(record))) kept.push(record);
      delete lesson.answers[exerciseId];
    });
    if (copy?.attempts.length)
      this.change((state) =>
        noteInLedger(
          state,
          copy.studentId,
          'attempts',
          copy.attempts.map((a) => a.at),
        ),
      );
  }

  /** @returns {string} the whole state as the text of an export file, this tab's last changes included */
  exportText() {
    this.flush();
    return JSON.stringify({ ...this.state, exportedAt: new Date().toISOString() }, null, 2);
  }

  /**
   * Replaces the whole state by an exported file's content, if it is valid; otherwise changes nothing.
   * @param {string} text
   * @returns {string[]} the problems (empty: imported)
   */
  importText(text) {
    let raw;
    try {
      raw = JSON.parse(text);
    } catch {
      return ['not JSON'];
    }
    if (raw && typeof raw === 'object') delete raw.exportedAt;
    const { state, problems } = migrateState(raw);
    if (problems.length) return problems;
    this.replaceAll(withLedger(state, this.ledgerAfterReset(state.ledger, state)));
    return [];
  }

  /**
   * Erases the progress of this browser: steps, widgets, answers, practice, identity. The ledger stays (with this
   * reset noted under every id that had graded attempts), so a submission exported afterwards still tells the
   * grader how many graded attempts were made under its id and when the record was erased (docs/submissions.md).
   */
  reset() {
    this.replaceAll(withLedger(emptyState(), this.ledgerAfterReset()));
  }

  /**
   * This browser's ledger merged with an imported file's, with a reset noted now under every id some of whose graded
   * attempts the next state no longer holds (all of them for an erase; an import of a file exported from here with
   * the same attempts loses none and notes nothing).
   * @param {object} [other] the imported file's ledger
   * @param {object} [next] the state that replaces this one (none: an erase)
   */
  ledgerAfterReset(other = {}, next = null) {
    this.flush();
    const ledger = structuredClone(this.state.ledger ?? {});
    for (const [id, entry] of Object.entries(other ?? {})) {
      noteInLedger({ ledger }, id, 'attempts', entry.attempts);
      noteInLedger({ ledger }, id, 'resets', entry.resets);
    }
    const kept = new Set();
    for (const lesson of Object.values(next?.lessons ?? {}))
      for (const record of [
        ...Object.values(lesson.answers ?? {}),
        ...Object.values(lesson.practice ?? {}).flat(),
      ])
        for (const attempt of record.attempts) kept.add(`${record.studentId} ${attempt.at}`);
    const now = Date.now();
    for (const [id, entry] of Object.entries(ledger))
      if (entry.attempts.some((at) => !kept.has(`${id} ${at}`)))
        noteInLedger({ ledger }, id, 'resets', [now]);
    return ledger;
  }

  /** A whole-state replacement (import, erase): it drops the queue before it and is written at once. */
  replaceAll(next) {
    if (this.readOnly) {
      // The student chose to replace a newer version's state: it is kept aside, as a damaged one is.
      let newer = null;
      try {
        newer = this.storage.getItem(STORAGE_KEY);
      } catch {
        // storage disabled since: nothing to keep aside
      }
      if (newer !== null) this.trySet(`${STORAGE_KEY}/unreadable`, newer);
      this.readOnly = false;
      this.newerReplaced = true;
    }
    this.pending = [];
    this.change((state) => {
      for (const key of Object.keys(state)) delete state[key];
      Object.assign(state, structuredClone(next));
    });
    this.flush();
  }
}

/** window.localStorage, or a storage that refuses everything where even reading the property throws (some
 * browsers with storage blocked): the store then works from memory and the page says so. */
function pageStorage() {
  try {
    return window.localStorage ?? refusingStorage();
  } catch {
    return refusingStorage();
  }
}
function refusingStorage() {
  const refuse = () => {
    throw new DOMException('storage is disabled', 'SecurityError');
  };
  return { getItem: refuse, setItem: refuse, removeItem: refuse };
}

let pageStore = null;
/** @returns {Store} the page's store on window.localStorage, written when the page is hidden or closed */
export function getStore() {
  if (!pageStore) {
    pageStore = new Store(pageStorage());
    pageStore.attach(window);
    watchStorage(pageStore, document);
  }
  return pageStore;
}

/**
 * Adds times to one list of a ledger entry (idempotent: a set of times, kept sorted).
 * @param {{ ledger?: object }} state @param {string} studentId @param {'attempts'|'resets'} list
 * @param {number[]} times
 */
function noteInLedger(state, studentId, list, times) {
  state.ledger ??= {};
  const entry = (state.ledger[studentId] ??= { attempts: [], resets: [] });
  entry[list] = [...new Set([...entry[list], ...times])].sort((a, b) => a - b);
}

/** A state with a ledger, unless the ledger is empty (a browser that never graded an attempt has none). */
function withLedger(state, ledger) {
  const rest = { ...state };
  delete rest.ledger;
  return Object.keys(ledger).length ? { ...rest, ledger } : rest;
}
