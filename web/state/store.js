import { emptyLessonState, emptyState, migrateState } from './schema.js';

/** The one localStorage key of the course. */
export const STORAGE_KEY = 'mouvements-3d/state';

/**
 * The student's saved state, kept in localStorage and written through on every change, so nothing is lost on
 * reload. One instance per page (see `getStore`).
 */
export class Store {
  /** @param {Storage} storage usually window.localStorage */
  constructor(storage) {
    this.storage = storage;
    this.listeners = new Set();
    /** problems met while reading what was saved (the state then starts empty; the bad copy is kept aside) */
    this.loadProblems = [];
    this.state = this.read();
  }

  /** @returns {object} the migrated saved state, or an empty one */
  read() {
    let text;
    try {
      text = this.storage.getItem(STORAGE_KEY);
    } catch {
      return emptyState(); // storage disabled (private mode): work in memory
    }
    if (text === null) return emptyState();
    let raw;
    try {
      raw = JSON.parse(text);
    } catch {
      raw = null;
    }
    const { state, problems } = migrateState(raw);
    if (problems.length) {
      this.loadProblems = problems;
      // Keep the unreadable copy rather than destroy a student's work silently.
      this.trySet(`${STORAGE_KEY}/unreadable`, text);
    }
    return state;
  }

  trySet(key, text) {
    try {
      this.storage.setItem(key, text);
    } catch {
      /* full or disabled storage: the page keeps working from memory */
    }
  }

  save() {
    this.trySet(STORAGE_KEY, JSON.stringify(this.state));
    for (const listener of this.listeners) listener(this.state);
  }

  /** @param {(state: object) => void} listener called after every change */
  subscribe(listener) {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  /** @param {string} lessonId @returns {object} that lesson's record (read only: change it through the setters) */
  lesson(lessonId) {
    return this.state.lessons[lessonId] ?? emptyLessonState();
  }

  /** @param {string} lessonId @param {(lesson: object) => void} change */
  updateLesson(lessonId, change) {
    const lesson = structuredClone(this.lesson(lessonId));
    change(lesson);
    lesson.updatedAt = Date.now();
    this.state.lessons[lessonId] = lesson;
    this.save();
  }

  /** @param {'fr'|'en'} lang */
  setLanguage(lang) {
    this.state.settings.lang = lang;
    this.save();
  }

  /** @param {string} lessonId @param {string} stepId */
  setLastStep(lessonId, stepId) {
    if (this.lesson(lessonId).lastStep === stepId && this.state.lastLesson === lessonId) return;
    this.state.lastLesson = lessonId;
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
    this.updateLesson(lessonId, (lesson) => (lesson.widgets[key] = value));
  }

  /** @returns {{ id: string|null, name: string|null, localId: string|null }} who the exercises are for */
  student() {
    return this.state.student;
  }

  /**
   * @param {{ id?: string|null, name?: string|null, localId?: string|null }} change the parts to set
   */
  setStudent(change) {
    this.state.student = { ...this.state.student, ...change };
    this.save();
  }

  /**
   * @param {string} lessonId @param {string} exerciseId
   * @returns {object|undefined} the exercise's record (schema.js, ExerciseRecord), read only
   */
  exerciseRecord(lessonId, exerciseId) {
    return this.lesson(lessonId).answers[exerciseId];
  }

  /** @param {string} lessonId @param {string} exerciseId @param {object} record a whole ExerciseRecord */
  setExerciseRecord(lessonId, exerciseId, record) {
    this.updateLesson(lessonId, (lesson) => (lesson.answers[exerciseId] = record));
  }

  /** @returns {string} the whole state as the text of an export file */
  exportText() {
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
    this.state = state;
    this.save();
    return [];
  }

  reset() {
    this.state = emptyState();
    this.save();
  }
}

let pageStore = null;
/** @returns {Store} the page's store on window.localStorage */
export function getStore() {
  pageStore ??= new Store(window.localStorage);
  return pageStore;
}
