import { emptyLessonState, emptyState, migrateState } from './schema.js';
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
    /** problems met while reading what was saved (the state then starts empty; the bad copy is kept aside) */
    this.loadProblems = [];
    /** @type {((state: object) => void)[]} changes made here and not yet written */
    this.pending = [];
    this.timer = null;
    /** false after a write failed (storage full or disabled): the changes stay queued and are retried */
    this.lastWriteOk = true;
    this.state = this.read() ?? emptyState();
  }

  /**
   * What is stored now, migrated; null when nothing usable is there (nothing saved yet, storage disabled, or an
   * unreadable copy, which is then kept aside under `<key>/unreadable` rather than destroyed).
   * @param {boolean} [initial] whether this is the page's first read (only then are problems reported)
   * @returns {object|null}
   */
  read(initial = true) {
    let text;
    try {
      text = this.storage.getItem(STORAGE_KEY);
    } catch {
      return null; // storage disabled (private mode): work in memory
    }
    return text === null ? null : this.parse(text, initial);
  }

  /** @param {string} text @param {boolean} report @returns {object|null} */
  parse(text, report) {
    let raw;
    try {
      raw = JSON.parse(text);
    } catch {
      raw = null;
    }
    const { state, problems } = migrateState(raw);
    if (!problems.length) return state;
    if (report) {
      this.loadProblems = problems;
      this.trySet(`${STORAGE_KEY}/unreadable`, text);
    }
    return null;
  }

  /** @returns {boolean} whether the write went through */
  trySet(key, text) {
    try {
      this.storage.setItem(key, text);
      return true;
    } catch {
      return false; // full or disabled storage: the page keeps working from memory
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
    this.lastWriteOk = this.trySet(STORAGE_KEY, JSON.stringify(base));
    if (this.lastWriteOk) this.pending = [];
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
   * Saves this tab's view of an exercise record. Attempts another tab made meanwhile are kept: the stored record and
   * this one are merged (mergeExerciseRecords), never replaced.
   * @param {string} lessonId @param {string} exerciseId @param {object} record a whole ExerciseRecord
   */
  setExerciseRecord(lessonId, exerciseId, record) {
    const ours = structuredClone(record);
    this.updateLesson(lessonId, (lesson) => {
      lesson.answers[exerciseId] = mergeExerciseRecords(lesson.answers[exerciseId], ours);
    });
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
    this.replaceAll(state);
    return [];
  }

  reset() {
    this.replaceAll(emptyState());
  }

  /** A whole-state replacement (import, erase): it drops the queue before it and is written at once. */
  replaceAll(next) {
    this.pending = [];
    this.change((state) => {
      for (const key of Object.keys(state)) delete state[key];
      Object.assign(state, structuredClone(next));
    });
    this.flush();
  }
}

let pageStore = null;
/** @returns {Store} the page's store on window.localStorage, written when the page is hidden or closed */
export function getStore() {
  if (!pageStore) {
    pageStore = new Store(window.localStorage);
    pageStore.attach(window);
  }
  return pageStore;
}
