import config from '@course-config';

/**
 * The course configuration the site was built with (course.json, or the file COURSE_CONFIG named at
 * build time): the course id every student's variants derive from, and the exercise settings that
 * override the lessons' own. The grader reads the same file (bin/grade-submissions.js).
 */
export const courseConfig = config;

/** The course id: part of every exercise seed, and checked by the grader. */
export const courseId = config.id;

/** Whether a worked solution may be shown (after the attempts run out, or on request). */
export const showSolutions = config.showSolutions !== false;

/**
 * An exercise's points and attempts as the course counts them: course.json's override for
 * "<lesson>/<exercise>" over lesson.json's own values.
 * @returns {{ counts: boolean, points: number, attempts: number }}
 */
export function exerciseSettings(lessonId, exercise) {
  const o = config.exercises?.[`${lessonId}/${exercise.id}`] ?? {};
  return {
    counts: (config.lessons ?? []).includes(lessonId) && o.counts !== false,
    points: o.points ?? exercise.points ?? 1,
    attempts: o.attempts ?? exercise.attempts ?? 3,
  };
}
