/**
 * What counts in a course: the course configuration (course.json) over the lessons' own exercise
 * settings. Pure data in, pure data out, so the site, the grader and the tests read it alike.
 */
import { IDENTIFIERS } from './identifiers.js';

/**
 * @param {object} config course.json
 * @param {Record<string, object>} lessons lesson id → lesson.json
 * @returns {{ id: string, title: object, studentIdentifier: 'idnumber' | 'email' | 'username', showSolutions: boolean, multipleSubmissions: 'latest' | 'best',
 *   missingSubmission: 'zero' | 'blank', exercises: { key: string, lessonId: string, exerciseId: string,
 *   kind: string, params: object, partialCredit: object, points: number, attempts: number }[] }}
 */
export function courseDefinition(config, lessons) {
  if (!config || typeof config.id !== 'string' || config.id === '')
    throw new Error('course.json: "id" is required');
  if (!Array.isArray(config.lessons)) throw new Error('course.json: "lessons" must list lesson ids');
  const overrides = config.exercises ?? {};
  const known = new Set();
  const exercises = [];
  for (const lessonId of config.lessons) {
    const lesson = lessons[lessonId];
    if (!lesson) throw new Error(`course.json: lesson "${lessonId}" does not exist`);
    for (const ex of lesson.exercises ?? []) {
      const key = `${lessonId}/${ex.id}`;
      known.add(key);
      const o = overrides[key] ?? {};
      if (o.counts === false) continue;
      exercises.push({
        key,
        lessonId,
        exerciseId: ex.id,
        kind: ex.kind,
        params: ex.params ?? {},
        partialCredit: ex.partialCredit ?? {},
        points: o.points ?? ex.points ?? 1,
        attempts: o.attempts ?? ex.attempts ?? 3,
      });
    }
  }
  for (const key of Object.keys(overrides))
    if (!known.has(key)) throw new Error(`course.json: exercise "${key}" is not in the course's lessons`);
  const multiple = config.multipleSubmissions ?? 'latest';
  if (!['latest', 'best'].includes(multiple))
    throw new Error('course.json: multipleSubmissions is "latest" or "best"');
  const missing = config.missingSubmission ?? 'zero';
  if (!['zero', 'blank'].includes(missing))
    throw new Error('course.json: missingSubmission is "zero" or "blank"');
  const identifier = config.studentIdentifier ?? 'idnumber';
  if (!IDENTIFIERS.includes(identifier))
    throw new Error(
      `course.json: studentIdentifier is one of ${IDENTIFIERS.map((i) => `"${i}"`).join(', ')}`,
    );
  return {
    id: config.id,
    studentIdentifier: identifier,
    title: config.title ?? { fr: config.id, en: config.id },
    showSolutions: config.showSolutions ?? true,
    multipleSubmissions: multiple,
    missingSubmission: missing,
    exercises,
  };
}
