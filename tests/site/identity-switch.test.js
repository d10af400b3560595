// Switching between two real student ids in one browser loses nothing (issue 12 left over, issue 21): the first id's
// records stay under their id while the second works, come back when the first id is entered again, and each id's
// submission exports its own; the identity panel asks for the identifier the course matches on.
import { describe, expect, it } from 'vitest';
import { Store } from '../../web/state/store.js';
import { stateProblems } from '../../web/state/schema.js';
import { submittedExercises } from '../../web/exercises/submission-data.js';
import { cleanStudentId } from '../../web/exercises/identity.js';

function memoryStore() {
  const map = new Map();
  return new Store({ getItem: (k) => map.get(k) ?? null, setItem: (k, v) => map.set(k, String(v)) });
}
const record = (studentId, times) => ({
  studentId,
  draft: { fields: ['1'] },
  attempts: times.map((at) => ({ at, fields: ['1'], correct: false, score: 0, misconception: null })),
  hintsShown: 0,
  solutionShown: false,
});

describe('two student ids in one browser', () => {
  it('keeps the first id’s record while the second works, and gives it back', () => {
    const store = memoryStore();
    store.setExerciseRecord('frames-cosine', 'frame-matrix', record('e001', [1000, 2000]));
    store.setExerciseRecord('frames-cosine', 'frame-matrix', record('e002', [3000]));
    expect(store.exerciseRecord('frames-cosine', 'frame-matrix').studentId).toBe('e002');
    expect(store.exerciseRecordFor('frames-cosine', 'frame-matrix', 'e001').attempts).toHaveLength(2);
    expect(store.exerciseRecordFor('frames-cosine', 'frame-matrix', 'e002').attempts).toHaveLength(1);
    // e001 again: a new attempt merges with the kept record, and e002's is kept in turn
    store.setExerciseRecord('frames-cosine', 'frame-matrix', record('e001', [4000]));
    expect(store.exerciseRecord('frames-cosine', 'frame-matrix').attempts.map((a) => a.at)).toEqual([
      1000, 2000, 4000,
    ]);
    expect(store.lesson('frames-cosine').others['frame-matrix'].map((r) => r.studentId)).toEqual(['e002']);
    expect(stateProblems(store.state)).toEqual([]);
  });

  it('each id exports its own attempts, whichever id is current', () => {
    const store = memoryStore();
    store.setExerciseRecord('frames-cosine', 'frame-matrix', record('e001', [1000]));
    store.setExerciseRecord('frames-cosine', 'frame-matrix', record('e002', [3000, 4000]));
    expect(submittedExercises(store.state, 'e001')[0].attempts).toHaveLength(1);
    expect(submittedExercises(store.state, 'e002')[0].attempts).toHaveLength(2);
  });

  it('a saved state with kept records survives a reload; a damaged one is refused', () => {
    const store = memoryStore();
    store.setExerciseRecord('frames-cosine', 'frame-matrix', record('e001', [1000]));
    store.setExerciseRecord('frames-cosine', 'frame-matrix', record('e002', [3000]));
    const copy = structuredClone(store.state);
    expect(stateProblems(copy)).toEqual([]);
    copy.lessons['frames-cosine'].others['frame-matrix'] = 'nope';
    expect(stateProblems(copy)).toEqual(['lessons.frames-cosine.others.frame-matrix is not a list']);
  });
});

describe('the identifier the course matches on', () => {
  it('an email is checked and lower-cased, a username has no spaces, a student number is kept as typed', () => {
    expect(cleanStudentId(' Alice.Martin@Univ.FR ', 'email')).toBe('alice.martin@univ.fr');
    expect(cleanStudentId('alice', 'email')).toBeNull();
    expect(cleanStudentId('AMartin', 'username')).toBe('amartin');
    expect(cleanStudentId('a martin', 'username')).toBeNull();
    expect(cleanStudentId(' E001 ')).toBe('E001');
  });
});

describe('the identity panel’s words', () => {
  it.each(['idnumber', 'email', 'username'])(
    'for %s: a label, an introduction and a refusal, in both languages',
    async (id) => {
      const { STRINGS } = await import('../../web/i18n/strings.js');
      const { identityWords } = await import('../../web/exercises/identity.js');
      for (const key of Object.values(identityWords(id))) {
        expect(STRINGS[key]?.fr, key).toBeTruthy();
        expect(STRINGS[key]?.en, key).toBeTruthy();
      }
      if (id !== 'idnumber')
        expect(STRINGS[identityWords(id).label].en).toMatch(id === 'email' ? /Email/ : /Username/);
    },
  );
});
