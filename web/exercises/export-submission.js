import { makeSubmission } from '../grader/submission.js';
import { courseId } from '../app/course-config.js';
import { historyOf, practiceExercises, submittedExercises } from './submission-data.js';
import packageInfo from '../../package.json';

/**
 * The file a student hands in through the LMS (docs/submissions.md): their graded attempts' raw answers, for the
 * course the site was built with, at any time. It says whose it is: the student id they gave, or, before they gave
 * one, this browser's anonymous id marked `"anonymous": true` (the grader then refuses to credit it to anyone, and
 * says so). The work kept as practice and the ledger's history of attempts and resets come with it.
 * @param {import('../state/store.js').Store} store
 * @param {{ version: string }} core
 * @returns {{ fileName: string, text: string, count: number, anonymous: boolean }}
 */
export function exportSubmission(store, core, now = new Date()) {
  store.flush();
  const student = store.student();
  const anonymous = !student.id;
  const id = student.id ?? student.localId ?? 'anonymous';
  const exercises = submittedExercises(store.state, id);
  const submission = makeSubmission({
    courseId,
    student: {
      id,
      ...(student.name && !anonymous ? { name: student.name } : {}),
      ...(anonymous ? { anonymous } : {}),
    },
    appVersion: packageInfo.version,
    coreVersion: core.version,
    exercises,
    practice: practiceExercises(store.state),
    history: historyOf(store.state, id),
    now,
  });
  // A file name any LMS and file system accepts.
  const safe = (s) => s.replace(/[^\p{L}\p{N}._-]+/gu, '_').slice(0, 60);
  return {
    fileName: `${safe(courseId)}-${safe(id)}.json`,
    text: `${JSON.stringify(submission, null, 2)}\n`,
    count: exercises.length,
    anonymous,
  };
}
