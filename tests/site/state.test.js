import { describe, expect, it } from 'vitest';
import {
  STATE_FORMAT,
  STATE_SCHEMA_VERSION,
  emptyState,
  migrateState,
  stateProblems,
} from '../../web/state/schema.js';
import { STORAGE_KEY, Store } from '../../web/state/store.js';

/** localStorage's interface over a Map (what a browser keeps between reloads) */
class MemoryStorage {
  constructor() {
    this.map = new Map();
  }
  getItem(key) {
    return this.map.has(key) ? this.map.get(key) : null;
  }
  setItem(key, value) {
    this.map.set(key, String(value));
  }
  removeItem(key) {
    this.map.delete(key);
  }
}

/** Storage that counts writes, and can be made full (QuotaExceededError) or disabled. */
class CountingStorage extends MemoryStorage {
  constructor() {
    super();
    this.writes = 0;
    this.full = false;
  }
  setItem(key, value) {
    if (this.full) throw new DOMException('full', 'QuotaExceededError');
    this.writes += 1;
    super.setItem(key, value);
  }
}

/** Timers the test fires by hand: `tick()` runs what is due. */
function manualTimers() {
  const due = new Map();
  let next = 1;
  return {
    schedule: (fn) => (due.set(next, fn), next++),
    cancel: (handle) => due.delete(handle),
    tick: () => {
      const fns = [...due.values()];
      due.clear();
      fns.forEach((fn) => fn());
    },
    get waiting() {
      return due.size;
    },
  };
}

/** A tab: a store on the shared storage, with hand-fired timers. */
function openTab(storage) {
  const timers = manualTimers();
  const store = new Store(storage, timers);
  return { store, timers };
}

function attempt(at, text, correct = false) {
  return { at, fields: [text], correct, score: correct ? 1 : 0, misconception: null };
}
function record(attempts, extra = {}) {
  return {
    studentId: 's1',
    draft: { fields: [''] },
    attempts,
    hintsShown: 0,
    solutionShown: false,
    ...extra,
  };
}

function someProgress() {
  const state = emptyState();
  state.settings.lang = 'fr';
  state.lastLesson = 'frames-cosine';
  state.lessons['frames-cosine'] = {
    lastStep: 'two-frames',
    understood: ['points-frames'],
    widgets: { 'two-frames/0': { angles: [30, 20, 10] } },
    answers: {},
    updatedAt: 1,
  };
  return state;
}

describe('the saved state schema', () => {
  it('accepts the current version as is', () => {
    expect(stateProblems(emptyState())).toEqual([]);
    const { state, problems } = migrateState(someProgress());
    expect(problems).toEqual([]);
    expect(state).toEqual(someProgress());
  });

  it('refuses what is not a course state, or is broken', () => {
    expect(migrateState(null).problems).not.toEqual([]);
    expect(migrateState({ schema: 1 }).problems[0]).toMatch(/format/);
    expect(migrateState({ format: STATE_FORMAT }).problems[0]).toMatch(/schema version/);
    const broken = someProgress();
    broken.lessons['frames-cosine'].understood = 'all of it';
    broken.settings.lang = 'de';
    expect(migrateState(broken).problems).toEqual([
      'settings.lang is not fr, en or null',
      'lessons.frames-cosine.understood is not a list of step ids',
    ]);
  });

  it('refuses a state saved by a newer version rather than lose what it holds', () => {
    const future = { ...someProgress(), schema: STATE_SCHEMA_VERSION + 1 };
    expect(migrateState(future).problems[0]).toMatch(/newer version/);
  });

  it('runs the upgrades in order, one version at a time', () => {
    const migrations = {
      1: (s) => ({ ...s, lessons: {}, settings: { ...s.settings, theme: 'light' } }),
      2: (s) => ({ ...s, upgradedTwice: true }),
    };
    const { state, problems } = migrateState({ ...someProgress(), schema: 1 }, migrations, 3);
    expect(problems).toEqual([]);
    expect(state).toMatchObject({ schema: 3, upgradedTwice: true, settings: { theme: 'light' } });
    expect(migrateState({ ...someProgress(), schema: 1 }, { 1: (s) => s }, 3).problems).toEqual([
      'no migration from schema 2',
    ]);
  });
});

describe('the store', () => {
  it('loses nothing on reload: a new store on the same storage reads what the last one wrote', () => {
    const storage = new MemoryStorage();
    const before = new Store(storage);
    before.setLanguage('en');
    before.setLastStep('frames-cosine', 'two-frames');
    before.setUnderstood('frames-cosine', 'points-frames', true);
    before.setWidgetState('frames-cosine', 'two-frames/0', { angles: [1, 2, 3] });
    before.flush(); // what the page does when it is hidden or closed
    const after = new Store(storage);
    expect(after.state.settings.lang).toBe('en');
    expect(after.state.lastLesson).toBe('frames-cosine');
    expect(after.lesson('frames-cosine')).toMatchObject({
      lastStep: 'two-frames',
      understood: ['points-frames'],
    });
    expect(after.widgetState('frames-cosine', 'two-frames/0')).toEqual({ angles: [1, 2, 3] });
    after.setUnderstood('frames-cosine', 'points-frames', false);
    after.flush();
    expect(new Store(storage).lesson('frames-cosine').understood).toEqual([]);
  });

  it('writes a drag of a hundred moves once, after the delay, and the page reads every move at once', () => {
    const storage = new CountingStorage();
    const { store, timers } = openTab(storage);
    for (let i = 0; i < 100; i++) {
      store.setWidgetState('frames-cosine', 'two-frames/0', { angles: [i, 0, 0] });
      expect(store.widgetState('frames-cosine', 'two-frames/0').angles[0]).toBe(i);
    }
    expect(storage.writes).toBe(0);
    expect(timers.waiting).toBe(1);
    timers.tick();
    expect(storage.writes).toBe(1);
    expect(JSON.parse(storage.getItem(STORAGE_KEY)).lessons['frames-cosine'].widgets).toEqual({
      'two-frames/0': { angles: [99, 0, 0] },
    });
    store.flush(); // nothing queued: no write
    expect(storage.writes).toBe(1);
  });

  it('keeps a widget’s saved value even if the widget keeps mutating its own object', () => {
    const store = new Store(new MemoryStorage());
    const mine = { angles: [1, 2, 3] };
    store.setWidgetState('frames-cosine', 'two-frames/0', mine);
    mine.angles[0] = 42;
    store.flush();
    expect(store.widgetState('frames-cosine', 'two-frames/0')).toEqual({ angles: [1, 2, 3] });
  });

  it('two tabs opened together: each one’s “understood” survives the other’s writes', () => {
    const storage = new MemoryStorage();
    const a = openTab(storage);
    const b = openTab(storage); // loaded before a wrote anything
    a.store.setUnderstood('frames-cosine', 'points-frames', true);
    a.timers.tick();
    b.store.setUnderstood('frames-cosine', 'two-frames', true);
    b.store.setWidgetState('frames-cosine', 'two-frames/0', { angles: [5, 6, 7] });
    b.timers.tick();
    a.store.setUnderstood('euler-angles', 'gimbal-lock', true);
    a.timers.tick();
    const reloaded = new Store(storage);
    expect([...reloaded.lesson('frames-cosine').understood].sort()).toEqual(['points-frames', 'two-frames']);
    expect(reloaded.lesson('euler-angles').understood).toEqual(['gimbal-lock']);
    expect(reloaded.widgetState('frames-cosine', 'two-frames/0')).toEqual({ angles: [5, 6, 7] });
  });

  it('un-ticking in one tab is not undone by the other tab’s next write', () => {
    const storage = new MemoryStorage();
    const a = openTab(storage);
    a.store.setUnderstood('frames-cosine', 'points-frames', true);
    a.timers.tick();
    const b = openTab(storage);
    b.store.setUnderstood('frames-cosine', 'points-frames', false);
    b.timers.tick();
    a.store.setLanguage('fr');
    a.timers.tick();
    expect(new Store(storage).lesson('frames-cosine').understood).toEqual([]);
  });

  it('attempts made in two tabs on the same exercise are all kept, in time order', () => {
    const storage = new MemoryStorage();
    const a = openTab(storage);
    const b = openTab(storage);
    a.store.setExerciseRecord('frames-cosine', 'cosine-entry', record([attempt(100, '0,5')]));
    a.timers.tick();
    b.store.setExerciseRecord(
      'frames-cosine',
      'cosine-entry',
      record([attempt(200, '1/2', true)], { hintsShown: 1 }),
    );
    b.timers.tick();
    a.store.setExerciseRecord(
      'frames-cosine',
      'cosine-entry',
      record([attempt(100, '0,5'), attempt(300, '0.5', true)], { solutionShown: true }),
    );
    a.timers.tick();
    const saved = new Store(storage).exerciseRecord('frames-cosine', 'cosine-entry');
    expect(saved.attempts.map((x) => x.at)).toEqual([100, 200, 300]);
    expect(saved.hintsShown).toBe(1);
    expect(saved.solutionShown).toBe(true);
  });

  it('follows another tab’s write (storage event), with its own unwritten changes on top', () => {
    const storage = new MemoryStorage();
    const a = openTab(storage);
    const b = openTab(storage);
    const seen = [];
    b.store.subscribe((state) => seen.push(state.lessons['frames-cosine']?.understood.length ?? 0));
    b.store.setWidgetState('frames-cosine', 'two-frames/0', { angles: [9, 9, 9] }); // not written yet
    a.store.setUnderstood('frames-cosine', 'points-frames', true);
    a.timers.tick();
    b.store.adopt(storage.getItem(STORAGE_KEY)); // what b's `storage` listener does
    expect(b.store.lesson('frames-cosine').understood).toEqual(['points-frames']);
    expect(b.store.widgetState('frames-cosine', 'two-frames/0')).toEqual({ angles: [9, 9, 9] });
    expect(seen.at(-1)).toBe(1);
    b.store.adopt('{broken'); // a torn or foreign value is ignored, not adopted
    expect(b.store.lesson('frames-cosine').understood).toEqual(['points-frames']);
  });

  it('wires the page: writes when hidden or closed, adopts other tabs’ writes, ignores other keys', () => {
    const storage = new CountingStorage();
    const { store } = openTab(storage);
    const target = new EventTarget();
    target.document = { visibilityState: 'visible' };
    store.attach(target);
    store.setLanguage('fr');
    target.dispatchEvent(new Event('pagehide'));
    expect(storage.writes).toBe(1);
    store.setLanguage('en');
    target.document.visibilityState = 'hidden';
    target.dispatchEvent(new Event('visibilitychange'));
    expect(storage.writes).toBe(2);
    const other = someProgress();
    const storageEvent = (key, newValue) => Object.assign(new Event('storage'), { key, newValue });
    target.dispatchEvent(storageEvent('something-else', 'x'));
    expect(store.state.lastLesson).toBe(null);
    target.dispatchEvent(storageEvent(STORAGE_KEY, JSON.stringify(other)));
    expect(store.state).toEqual(other);
    target.dispatchEvent(storageEvent(null, null)); // the other tab cleared the storage
    expect(store.state).toEqual(emptyState());
  });

  it('when storage is full, keeps the changes queued and writes them once it can', () => {
    const storage = new CountingStorage();
    const { store, timers } = openTab(storage);
    storage.full = true;
    store.setUnderstood('frames-cosine', 'points-frames', true);
    timers.tick();
    expect(store.lastWriteOk).toBe(false);
    expect(store.lesson('frames-cosine').understood).toEqual(['points-frames']);
    storage.full = false;
    store.setLanguage('fr');
    timers.tick();
    expect(store.lastWriteOk).toBe(true);
    const reloaded = new Store(storage);
    expect(reloaded.lesson('frames-cosine').understood).toEqual(['points-frames']);
    expect(reloaded.state.settings.lang).toBe('fr');
  });

  it('works from memory when storage is disabled (private mode), without applying a change twice', () => {
    const disabled = {
      getItem: () => {
        throw new DOMException('denied', 'SecurityError');
      },
      setItem: () => {
        throw new DOMException('denied', 'SecurityError');
      },
    };
    const { store, timers } = openTab(disabled);
    store.setExerciseRecord('frames-cosine', 'cosine-entry', record([attempt(1, 'a')]));
    timers.tick();
    timers.tick();
    store.setExerciseRecord('frames-cosine', 'cosine-entry', record([attempt(1, 'a'), attempt(2, 'b')]));
    timers.tick();
    expect(store.exerciseRecord('frames-cosine', 'cosine-entry').attempts.map((x) => x.at)).toEqual([1, 2]);
  });

  it('keeps an unreadable saved copy aside instead of overwriting it silently', () => {
    const storage = new MemoryStorage();
    storage.setItem(STORAGE_KEY, '{not json');
    const store = new Store(storage);
    expect(store.state).toEqual(emptyState());
    expect(store.loadProblems.length).toBeGreaterThan(0);
    expect(storage.getItem(`${STORAGE_KEY}/unreadable`)).toBe('{not json');
  });

  it('exports the whole state, last changes included, and imports it back into an empty browser', () => {
    const storage = new MemoryStorage();
    storage.setItem(STORAGE_KEY, JSON.stringify(someProgress()));
    const { store: source } = openTab(storage);
    source.setUnderstood('frames-cosine', 'two-frames', true); // still queued
    const exported = JSON.parse(source.exportText());
    expect(exported.lessons['frames-cosine'].understood).toEqual(['points-frames', 'two-frames']);
    const target = new Store(new MemoryStorage());
    expect(target.importText(JSON.stringify(exported))).toEqual([]);
    expect(new Store(target.storage).state).toEqual(target.state); // written at once
    expect(target.lesson('frames-cosine').understood).toEqual(['points-frames', 'two-frames']);
    expect(target.state.exportedAt).toBeUndefined();
  });

  it('refuses a bad import and changes nothing', () => {
    const storage = new MemoryStorage();
    storage.setItem(STORAGE_KEY, JSON.stringify(someProgress()));
    const store = new Store(storage);
    expect(store.importText('not json at all')).toEqual(['not JSON']);
    expect(store.importText(JSON.stringify({ hello: 'world' }))[0]).toMatch(/format/);
    const wrong = { ...someProgress(), lessons: { 'frames-cosine': { lastStep: 3 } } };
    expect(store.importText(JSON.stringify(wrong)).length).toBeGreaterThan(0);
    expect(store.state).toEqual(someProgress());
    expect(JSON.parse(storage.getItem(STORAGE_KEY))).toEqual(someProgress());
  });

  it('erasing replaces the state at once, in memory and in storage, whatever was queued', () => {
    const storage = new MemoryStorage();
    const { store } = openTab(storage);
    store.setUnderstood('frames-cosine', 'points-frames', true);
    store.reset();
    expect(store.state).toEqual(emptyState());
    expect(JSON.parse(storage.getItem(STORAGE_KEY))).toEqual(emptyState());
  });
});
