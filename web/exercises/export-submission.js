import { makeSubmission } from '../grader/submission.js';
import { courseId } from '../app/course-config.js';
import { submittedExercises } from './submission-data.js';
import packageInfo from '../../package.json';

/**
 * The file a student hands in through the LMS (docs/submissions.md): their graded attempts' raw answers, for the
 * course the site was built with. Null when the student has not given their id yet (an anonymous browser id is not
 * something an instructor can grade).
 * @param {import('../state/store.js').Store} store
 * @param {{ version: string }} core
 * @returns {{ fileName: string, text: string, count: number } | null}
 */
export function exportSubmission(store, core, now = new Date()) {
  const student = store.student();
  if (!student.id) return null;
  const exercises = submittedExercises(store.state, student.id);
  const submission = makeSubmission({
    courseId,
    student: { id: student.id, ...(student.name ? { name: student.name } : {}) },
    appVersion: packageInfo.version,
    coreVersion: core.version,
    exercises,
    now,
  });
  // A file name any LMS and file system accepts.
  const safe = (s) => s.replace(/[^\p{L}\p{N}._-]+/gu, '_').slice(0, 60);
  return {
    fileName: `${safe(courseId)}-${safe(student.id)}.json`,
    text: `${JSON.stringify(submission, null, 2)}\n`,
    count: exercises.length,
  };
}
