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
    const after = new Store(storage);
    expect(after.state.settings.lang).toBe('en');
    expect(after.state.lastLesson).toBe('frames-cosine');
    expect(after.lesson('frames-cosine')).toMatchObject({
      lastStep: 'two-frames',
      understood: ['points-frames'],
    });
    expect(after.widgetState('frames-cosine', 'two-frames/0')).toEqual({ angles: [1, 2, 3] });
    after.setUnderstood('frames-cosine', 'points-frames', false);
    expect(new Store(storage).lesson('frames-cosine').understood).toEqual([]);
  });

  it('keeps an unreadable saved copy aside instead of overwriting it silently', () => {
    const storage = new MemoryStorage();
    storage.setItem(STORAGE_KEY, '{not json');
    const store = new Store(storage);
    expect(store.state).toEqual(emptyState());
    expect(store.loadProblems.length).toBeGreaterThan(0);
    expect(storage.getItem(`${STORAGE_KEY}/unreadable`)).toBe('{not json');
  });

  it('exports the whole state and imports it back into an empty browser', () => {
    const source = new Store(new MemoryStorage());
    source.state = someProgress();
    source.save();
    const text = source.exportText();
    const target = new Store(new MemoryStorage());
    expect(target.importText(text)).toEqual([]);
    expect(target.state).toEqual(someProgress());
  });

  it('refuses a bad import and changes nothing', () => {
    const store = new Store(new MemoryStorage());
    store.state = someProgress();
    store.save();
    expect(store.importText('not json at all')).toEqual(['not JSON']);
    expect(store.importText(JSON.stringify({ hello: 'world' }))[0]).toMatch(/format/);
    const wrong = { ...someProgress(), lessons: { 'frames-cosine': { lastStep: 3 } } };
    expect(store.importText(JSON.stringify(wrong)).length).toBeGreaterThan(0);
    expect(store.state).toEqual(someProgress());
  });
});
