import { describe, expect, it } from 'vitest';
import { STATE_SCHEMA_VERSION, emptyState, stateProblems } from '../../web/state/schema.js';
import { salvageState } from '../../web/state/salvage.js';
import { STORAGE_KEY, Store } from '../../web/state/store.js';
import { storageMessage } from '../../web/state/storage-notice.js';

/** localStorage over a Map; `full` makes every write throw as a browser's full quota does. */
class MemoryStorage {
  constructor(entries = {}) {
    this.map = new Map(Object.entries(entries));
    this.full = false;
  }
  getItem(key) {
    return this.map.has(key) ? this.map.get(key) : null;
  }
  setItem(key, value) {
    if (this.full) throw new DOMException('full', 'QuotaExceededError');
    this.map.set(key, String(value));
  }
  removeItem(key) {
    this.map.delete(key);
  }
}

const goodRecord = () => ({
  studentId: 's1',
  draft: { fields: ['0.5'] },
  attempts: [{ at: 5, fields: ['0.5'], correct: true, score: 1, misconception: null }],
  hintsShown: 0,
  solutionShown: false,
});

/** Two lessons of real work, each with an answer. */
function progress() {
  const state = emptyState();
  state.settings.lang = 'en';
  state.student = { id: 'e123', name: 'Ada', localId: 'anon-1' };
  state.lastLesson = 'rodrigues';
  state.lessons['frames-cosine'] = {
    lastStep: 'two-frames',
    understood: ['points-frames', 'two-frames'],
    widgets: { 'two-frames/0': { angles: [30, 20, 10] } },
    answers: { 'cosine-entry': goodRecord() },
    updatedAt: 10,
  };
  state.lessons.rodrigues = {
    lastStep: 'decomposition',
    understood: [],
    widgets: {},
    answers: { 'cross-matrix': goodRecord() },
    updatedAt: 20,
  };
  state.ledger = { s1: { attempts: [5], resets: [] } };
  return state;
}

describe('salvaging a saved state', () => {
  it('reads a sound state as it is', () => {
    const { status, state, kept } = salvageState(JSON.stringify(progress()));
    expect(status).toBe('ok');
    expect(state).toEqual(progress());
    expect(kept).toEqual({ lessons: 2, answers: 2 });
    expect(salvageState(null).status).toBe('empty');
  });

  it('keeps every sound part of a damaged state and drops only the damaged ones, saying which', () => {
    const damaged = progress();
    damaged.settings.lang = 'klingon';
    damaged.student.name = 42;
    damaged.lessons['frames-cosine'].understood = ['points-frames', 7, 'Not An Id'];
    damaged.lessons['frames-cosine'].widgets['two-frames/1'] = 'not an object';
    damaged.lessons['frames-cosine'].answers['bad-record'] = { studentId: '', attempts: 'many' };
    damaged.lessons.rodrigues.updatedAt = 'yesterday';
    damaged.lessons['Bad Id'] = { anything: true };
    damaged.ledger.s1.attempts = [5, 'x'];
    const { status, state, dropped, kept } = salvageState(JSON.stringify(damaged));
    expect(status).toBe('repaired');
    expect(stateProblems(state)).toEqual([]);
    expect(dropped.length).toBeGreaterThanOrEqual(6);
    expect(dropped).toContain('settings.lang is not fr, en or null');
    expect(kept).toEqual({ lessons: 2, answers: 2 });
    expect(state.settings.lang).toBeNull();
    expect(state.student).toEqual({ id: 'e123', name: null, localId: 'anon-1' });
    expect(state.lastLesson).toBe('rodrigues');
    expect(state.lessons['frames-cosine']).toEqual({
      ...progress().lessons['frames-cosine'],
      understood: ['points-frames'],
    });
    expect(state.lessons.rodrigues).toEqual({ ...progress().lessons.rodrigues, updatedAt: 0 });
    expect(state.lessons['Bad Id']).toBeUndefined();
    expect(state.ledger).toEqual({ s1: { attempts: [5], resets: [] } });
  });

  it('reports as unreadable what is not a state of this course, and keeps nothing of it', () => {
    for (const text of [
      '{not json',
      '"a string"',
      '[1, 2]',
      'null',
      '{"format":"other"}',
      '{"format":"mouvements-3d-state"}',
    ]) {
      const salvage = salvageState(text);
      expect(salvage.status, text).toBe('unreadable');
      expect(salvage.state).toEqual(emptyState());
      expect(salvage.dropped.length, text).toBeGreaterThan(0);
    }
    // a truncated copy (a write cut off half-way) is not JSON
    const whole = JSON.stringify(progress());
    expect(salvageState(whole.slice(0, whole.length / 2)).status).toBe('unreadable');
  });

  it('upgrades an older schema and repairs it', () => {
    const old = { ...progress(), schema: 1 };
    delete old.student;
    old.lessons.rodrigues.understood = 'all';
    const { status, state } = salvageState(JSON.stringify(old));
    expect(status).toBe('repaired');
    expect(state.schema).toBe(STATE_SCHEMA_VERSION);
    expect(state.student).toEqual({ id: null, name: null, localId: null });
    expect(state.lessons['frames-cosine'].understood).toEqual(['points-frames', 'two-frames']);
    expect(state.lessons.rodrigues.understood).toEqual([]);
  });

  it('recognises a newer version’s state without reading it', () => {
    const salvage = salvageState(
      JSON.stringify({ ...progress(), schema: STATE_SCHEMA_VERSION + 1, newThing: 1 }),
    );
    expect(salvage.status).toBe('newer');
    expect(salvage.state).toEqual(emptyState());
  });
});

describe('the store on damaged, newer, full or disabled storage', () => {
  it('opens on the repaired state, writes it back once the original is kept aside, and says what it kept', () => {
    const damaged = progress();
    damaged.lessons.rodrigues.understood = 'all';
    const text = JSON.stringify(damaged);
    const storage = new MemoryStorage({ [STORAGE_KEY]: text });
    const store = new Store(storage);
    expect(store.loadReport.status).toBe('repaired');
    expect(store.lesson('frames-cosine').answers['cosine-entry']).toEqual(goodRecord());
    expect(storage.getItem(`${STORAGE_KEY}/unreadable`)).toBe(text);
    expect(salvageState(storage.getItem(STORAGE_KEY)).status).toBe('ok');
    expect(storageMessage(store)).toEqual({
      key: 'storage.repaired',
      params: { lessons: 2, answers: 2, dropped: 1 },
    });
    expect(storageMessage(new Store(storage))).toBeNull(); // the next page finds it sound
  });

  it('leaves the damaged original in place when it cannot be kept aside (full storage)', () => {
    const damaged = progress();
    damaged.lessons.rodrigues.understood = 'all';
    const text = JSON.stringify(damaged);
    const storage = new MemoryStorage({ [STORAGE_KEY]: text });
    storage.full = true;
    const store = new Store(storage);
    expect(store.loadReport.status).toBe('repaired');
    expect(storage.getItem(STORAGE_KEY)).toBe(text);
  });

  it('never overwrites a newer version’s state, and says so; an explicit erase keeps it aside first', () => {
    const newer = JSON.stringify({ ...progress(), schema: STATE_SCHEMA_VERSION + 1 });
    const storage = new MemoryStorage({ [STORAGE_KEY]: newer });
    const store = new Store(storage, { schedule: () => 1, cancel: () => {} });
    expect(store.readOnly).toBe(true);
    store.setUnderstood('frames-cosine', 'points-frames', true);
    store.flush();
    expect(storage.getItem(STORAGE_KEY)).toBe(newer);
    expect(store.lesson('frames-cosine').understood).toEqual(['points-frames']); // the page still works
    expect(storageMessage(store).key).toBe('storage.newer');
    store.reset();
    expect(storage.getItem(`${STORAGE_KEY}/unreadable`)).toBe(newer);
    expect(JSON.parse(storage.getItem(STORAGE_KEY)).lessons).toEqual({});
    expect(storageMessage(store)).toBeNull();
  });

  it('on a full quota keeps the last good state stored, says so, and writes everything once there is room', () => {
    const storage = new MemoryStorage({ [STORAGE_KEY]: JSON.stringify(progress()) });
    const store = new Store(storage, { schedule: () => 1, cancel: () => {} });
    const before = storage.getItem(STORAGE_KEY);
    storage.full = true;
    store.setUnderstood('rodrigues', 'decomposition', true);
    store.flush();
    expect(storage.getItem(STORAGE_KEY)).toBe(before);
    expect(store.writeError).toBe('QuotaExceededError');
    expect(storageMessage(store).key).toBe('storage.full');
    storage.full = false;
    store.setLanguage('fr');
    store.flush();
    expect(storageMessage(store)).toBeNull();
    const saved = JSON.parse(storage.getItem(STORAGE_KEY));
    expect(saved.lessons.rodrigues.understood).toEqual(['decomposition']);
    expect(saved.settings.lang).toBe('fr');
  });

  it('says when storage is disabled and works from memory', () => {
    const refuse = () => {
      throw new DOMException('denied', 'SecurityError');
    };
    const store = new Store({ getItem: refuse, setItem: refuse, removeItem: refuse });
    expect(store.loadReport.status).toBe('unavailable');
    expect(storageMessage(store).key).toBe('storage.unavailable');
  });
});
