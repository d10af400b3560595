// The exercise part of the saved state (schema 2): the student's identity and each exercise's record, the
// migration from schema 1, validation, reload, and export / import with answers in it.
import { describe, expect, it } from 'vitest';
import {
  MIGRATIONS,
  STATE_FORMAT,
  STATE_SCHEMA_VERSION,
  emptyState,
  migrateState,
  recordProblems,
  stateProblems,
} from '../../web/state/schema.js';
import { Store } from '../../web/state/store.js';
import { cleanStudentId, currentStudent } from '../../web/exercises/identity.js';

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
}

const record = () => ({
  studentId: '21901234',
  draft: { fields: ['√3/2', '-1/2', '0', '1/2', '√3/2', '0', '0', '0', '1'] },
  attempts: [
    {
      at: 1_700_000_000_000,
      fields: ['√3/2', '1/2', '0', '-1/2', '√3/2', '0', '0', '0', '1'],
      correct: false,
      score: 0,
      misconception: 'transposed',
    },
    {
      at: 1_700_000_060_000,
      fields: ['√3/2', '-1/2', '0', '1/2', '√3/2', '0', '0', '0', '1'],
      correct: true,
      score: 1,
      misconception: null,
    },
  ],
  hintsShown: 1,
  solutionShown: false,
});

/** A state as schema 1 saved it: no student, answers an empty placeholder. */
const version1 = () => ({
  format: STATE_FORMAT,
  schema: 1,
  settings: { lang: 'fr' },
  lastLesson: 'frames-cosine',
  lessons: {
    'frames-cosine': {
      lastStep: 'two-frames',
      understood: ['points-frames'],
      widgets: {},
      answers: {},
      updatedAt: 5,
    },
  },
});

describe('schema 2', () => {
  it('is the current version and starts with no student', () => {
    expect(STATE_SCHEMA_VERSION).toBe(2);
    expect(emptyState().student).toEqual({ id: null, name: null, localId: null });
    expect(stateProblems(emptyState())).toEqual([]);
  });

  it('migrates a schema 1 state: the student appears, nothing else is lost', () => {
    const { state, problems } = migrateState(version1());
    expect(problems).toEqual([]);
    expect(state.schema).toBe(2);
    expect(state.student).toEqual({ id: null, name: null, localId: null });
    expect(state.lessons['frames-cosine']).toEqual(version1().lessons['frames-cosine']);
    expect(state.settings.lang).toBe('fr');
  });

  it('drops schema 1 answers that do not have the record shape rather than guess', () => {
    const old = version1();
    old.lessons['frames-cosine'].answers = { 'frame-matrix': 'something', 'cosine-entry': record() };
    const upgraded = MIGRATIONS[1](old);
    expect(Object.keys(upgraded.lessons['frames-cosine'].answers)).toEqual(['cosine-entry']);
  });

  it('accepts a valid exercise record and names what is wrong with a bad one', () => {
    expect(recordProblems(record())).toEqual([]);
    const bad = record();
    bad.attempts[0].score = 2;
    bad.attempts[1].at = 'yesterday';
    bad.draft.fields = [1, 2];
    bad.hintsShown = -1;
    expect(recordProblems(bad)).toEqual([
      'draft.fields is not a list of texts',
      'attempts[0].score is not in [0, 1]',
      'attempts[1].at is not a time',
      'hintsShown is not a count',
    ]);
    const state = emptyState();
    state.lessons['frames-cosine'] = {
      ...version1().lessons['frames-cosine'],
      answers: { 'frame-matrix': bad },
    };
    expect(stateProblems(state)[0]).toMatch(/^lessons\.frames-cosine\.answers\.frame-matrix draft\.fields/);
  });

  it('refuses a student that is not text', () => {
    const state = emptyState();
    state.student = { id: 42, name: null, localId: null };
    expect(stateProblems(state)).toEqual(['student.id, name and localId are not texts or null']);
  });
});

describe('the store with exercises', () => {
  it('keeps the student and the records across a reload', () => {
    const storage = new MemoryStorage();
    const before = new Store(storage);
    before.setStudent({ id: '21901234', name: 'Ada' });
    before.setExerciseRecord('frames-cosine', 'frame-matrix', record());
    before.flush(); // what the page does when it is left
    const after = new Store(storage);
    expect(after.student()).toEqual({ id: '21901234', name: 'Ada', localId: null });
    expect(after.exerciseRecord('frames-cosine', 'frame-matrix')).toEqual(record());
    expect(after.exerciseRecord('frames-cosine', 'cosine-entry')).toBeUndefined();
  });

  it('reads a schema 1 copy left in the browser and upgrades it', () => {
    const storage = new MemoryStorage();
    storage.setItem('mouvements-3d/state', JSON.stringify(version1()));
    const store = new Store(storage);
    expect(store.loadProblems).toEqual([]);
    expect(store.state.schema).toBe(2);
    expect(store.lesson('frames-cosine').understood).toEqual(['points-frames']);
  });

  it('exports answers and attempts and imports them back, also from a schema 1 file', () => {
    const source = new Store(new MemoryStorage());
    source.setStudent({ id: 'e-42', name: null });
    source.setExerciseRecord('euler-angles', 'gimbal-lock', { ...record(), studentId: 'e-42' });
    const target = new Store(new MemoryStorage());
    expect(target.importText(source.exportText())).toEqual([]);
    expect(target.state).toEqual(source.state);
    expect(target.importText(JSON.stringify(version1()))).toEqual([]);
    expect(target.state.student.id).toBeNull();
  });

  it('refuses an import whose records are broken, changing nothing', () => {
    const store = new Store(new MemoryStorage());
    store.setExerciseRecord('frames-cosine', 'frame-matrix', record());
    const before = structuredClone(store.state);
    const broken = structuredClone(store.state);
    broken.lessons['frames-cosine'].answers['frame-matrix'].attempts = 'many';
    expect(store.importText(JSON.stringify(broken))).toEqual([
      'lessons.frames-cosine.answers.frame-matrix attempts is not a list',
    ]);
    expect(store.state).toEqual(before);
  });
});

describe('the student identity', () => {
  it('cleans what the student types', () => {
    expect(cleanStudentId('  21901234 ')).toBe('21901234');
    expect(cleanStudentId('')).toBeNull();
    expect(cleanStudentId('   ')).toBeNull();
    expect(cleanStudentId('a\nb')).toBeNull();
    expect(cleanStudentId('x'.repeat(65))).toBeNull();
  });

  it('is an anonymous id of this browser until the student gives one, and stays the same', () => {
    const storage = new MemoryStorage();
    const store = new Store(storage);
    const first = currentStudent(store);
    expect(first.anonymous).toBe(true);
    expect(first.id).toMatch(/^anonymous-[0-9a-f]{12}$/);
    const otherTab = new Store(storage); // opened before the first tab wrote its id
    const proposed = currentStudent(otherTab).id;
    expect(proposed).not.toBe(first.id);
    store.flush();
    otherTab.flush();
    // the first id written stays: both tabs' work is under one id from then on
    expect(otherTab.student().localId).toBe(first.id);
    expect(currentStudent(new Store(storage)).id).toBe(first.id);
    expect(currentStudent(new Store(new MemoryStorage())).id).not.toBe(first.id);
    store.setStudent({ id: '21901234', name: 'Ada' });
    expect(currentStudent(store)).toEqual({ id: '21901234', name: 'Ada', anonymous: false });
  });
});
