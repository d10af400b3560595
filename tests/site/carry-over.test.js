// No lost work (docs/site.md): an exercise record made under the anonymous id is carried over to the student when
// their own variant is the same one (its attempts regraded on their seed), and kept as practice otherwise. Real
// engine, the lessons' own exercises; the pair of ids with one variant is found by search, not assumed.
import { beforeAll, describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { engine as loadEngine } from '../core/load.js';
import { readLesson } from './course-files.js';
import { settleAnonymousRecord } from '../../web/exercises/carry-over.js';

const config = JSON.parse(readFileSync(new URL('../../course.json', import.meta.url), 'utf8'));
const STUDENT = 'e1234567';
const exerciseOf = (lessonId, id) => readLesson(lessonId).exercises.find((e) => e.id === id);

let engine;
beforeAll(async () => {
  engine = await loadEngine();
});

const variantFor = (lessonId, exercise, studentId) =>
  engine.generate(
    exercise.kind,
    exercise.params ?? {},
    engine.deriveSeed(config.id, studentId, `${lessonId}/${exercise.id}`, 0),
  );

/** A record of the expected answer of `studentId`'s variant, graded wrong on purpose (the regrade must fix it). */
function recordOf(lessonId, exercise, studentId) {
  const { expected } = variantFor(lessonId, exercise, studentId);
  return {
    studentId,
    draft: { fields: [] },
    attempts: [{ at: 1000, fields: [], ...expected, correct: false, score: 0, misconception: 'stale' }],
    hintsShown: 1,
    solutionShown: false,
  };
}

describe('an anonymous record once the student gives their id', () => {
  it('is kept as practice when the student’s variant is another one', () => {
    const exercise = exerciseOf('frames-cosine', 'frame-matrix');
    const record = recordOf('frames-cosine', exercise, 'anonymous-0');
    expect(JSON.stringify(variantFor('frames-cosine', exercise, STUDENT))).not.toBe(
      JSON.stringify(variantFor('frames-cosine', exercise, 'anonymous-0')),
    );
    expect(
      settleAnonymousRecord(engine, {
        courseId: config.id,
        lessonId: 'frames-cosine',
        exercise,
        record,
        toId: STUDENT,
      }),
    ).toEqual({ outcome: 'practice' });
  });

  it('is carried over, regraded on the student’s seed, when the variant is the same', () => {
    const exercise = exerciseOf('euler-angles', 'euler-product-order');
    const mine = JSON.stringify(variantFor('euler-angles', exercise, STUDENT));
    let twin = null;
    for (let i = 0; i < 1000 && !twin; i++)
      if (JSON.stringify(variantFor('euler-angles', exercise, `anonymous-${i}`)) === mine)
        twin = `anonymous-${i}`;
    expect(twin, 'no anonymous id with the same variant in 1000').not.toBeNull();
    const record = recordOf('euler-angles', exercise, twin);
    const settled = settleAnonymousRecord(engine, {
      courseId: config.id,
      lessonId: 'euler-angles',
      exercise,
      record,
      toId: STUDENT,
    });
    expect(settled.outcome).toBe('carry');
    expect(settled.record.studentId).toBe(STUDENT);
    expect(settled.record.hintsShown).toBe(1);
    // the engine's grade on the student's seed, not the stale one saved
    expect(settled.record.attempts).toEqual([
      { ...record.attempts[0], correct: true, score: 1, misconception: null },
    ]);
    expect(record.studentId).toBe(twin); // the input is not changed
  });
});
