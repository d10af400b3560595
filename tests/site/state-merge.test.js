import { describe, expect, it } from 'vitest';
import { mergeExerciseRecords } from '../../web/state/merge.js';

const attempt = (at, text) => ({ at, fields: [text], correct: false, score: 0, misconception: null });
const record = (attempts, extra = {}) => ({
  studentId: 's1',
  draft: { fields: ['draft'] },
  attempts,
  hintsShown: 0,
  solutionShown: false,
  ...extra,
});

describe('merging one exercise record made in two tabs', () => {
  it('keeps every attempt once, in time order, and this tab’s draft', () => {
    const stored = record([attempt(1, 'a'), attempt(3, 'c')], { draft: { fields: ['theirs'] } });
    const ours = record([attempt(1, 'a'), attempt(2, 'b')]);
    const merged = mergeExerciseRecords(stored, ours);
    expect(merged.attempts.map((a) => a.at)).toEqual([1, 2, 3]);
    expect(merged.draft).toEqual({ fields: ['draft'] });
  });

  it('is idempotent (the store replays its queue on states that may already hold the change)', () => {
    const stored = record([attempt(1, 'a')], { hintsShown: 2 });
    const ours = record([attempt(2, 'b')], { solutionShown: true });
    const once = mergeExerciseRecords(stored, ours);
    expect(mergeExerciseRecords(once, ours)).toEqual(once);
    expect(once).toMatchObject({ hintsShown: 2, solutionShown: true });
  });

  it('tells apart two attempts of the same millisecond with other text', () => {
    const merged = mergeExerciseRecords(record([attempt(5, 'x')]), record([attempt(5, 'y')]));
    expect(merged.attempts.map((a) => a.fields[0])).toEqual(['x', 'y']);
  });

  it('replaces a record made for another student id (another variant) instead of mixing them', () => {
    const stored = record([attempt(1, 'a')], { studentId: 'anonymous-1' });
    const ours = record([attempt(2, 'b')]);
    expect(mergeExerciseRecords(stored, ours)).toEqual(ours);
    expect(mergeExerciseRecords(undefined, ours)).toEqual(ours);
  });
});

describe('the time the solution was first shown', () => {
  it('is the earlier of the two tabs’, and absent when neither has one', () => {
    const shownAt = (t) => ({ ...record([]), solutionShown: true, solutionShownAt: t });
    expect(mergeExerciseRecords(shownAt(500), shownAt(300)).solutionShownAt).toBe(300);
    expect(mergeExerciseRecords(record([]), shownAt(300)).solutionShownAt).toBe(300);
    expect(mergeExerciseRecords(shownAt(200), record([]))).toMatchObject({
      solutionShown: true,
      solutionShownAt: 200,
    });
    expect('solutionShownAt' in mergeExerciseRecords(record([]), record([]))).toBe(false);
  });
});
