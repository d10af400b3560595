/**
 * Grades a class: every handed-in file is graded or rejected with its reason (nothing is dropped
 * silently), one submission per student is kept by the course's rule, the roster is joined, and the
 * outputs are built: Moodle's gradebook CSV, a detailed CSV and the JSON the class report reads.
 */
import { toCsv } from './csv.js';
import { gradeSubmission } from './grade.js';
import { parseSafeJson } from './safe-json.js';
import { validateSubmission } from './submission.js';

/**
 * @param {import('../core/exercise-engine').ExerciseEngine} engine
 * @param {ReturnType<import('./course.js').courseDefinition>} course
 * @param {{ name: string, content: string | Uint8Array }[]} files
 * @param {{ id: string, email: string, name: string }[] | null} roster
 * @param {{ onProgress?: (done: number, total: number) => void }} [options]
 */
export function gradeClass(engine, course, files, roster, { onProgress } = {}) {
  const rejected = [];
  const graded = [];
  const rosterKey = (s) => [s.id, s.email].filter(Boolean).map((k) => k.toLowerCase());
  const onRoster = new Map();
  for (const s of roster ?? []) for (const k of rosterKey(s)) onRoster.set(k, s);

  files.forEach((file, i) => {
    onProgress?.(i, files.length);
    const parsed = parseSafeJson(file.content);
    if (!parsed.ok) return rejected.push({ file: file.name, reason: parsed.reason });
    const valid = validateSubmission(parsed.value);
    if (!valid.ok) return rejected.push({ file: file.name, reason: valid.reason });
    const sub = valid.submission;
    if (sub.courseId !== course.id)
      return rejected.push({ file: file.name, reason: `for course "${sub.courseId}", not "${course.id}"` });
    // A file exported before the student gave their id: its variants are those of an anonymous browser id, which
    // no roster names. It is refused, saying so, never credited to anyone.
    if (sub.student.anonymous)
      return rejected.push({
        file: file.name,
        reason: `anonymous (exported before the student entered their id; browser id "${sub.student.id}"): not graded, ask the student to enter their id in a lesson and export again`,
      });
    let student = null;
    if (roster) {
      student =
        onRoster.get(sub.student.id.toLowerCase()) ?? onRoster.get((sub.student.email ?? '').toLowerCase());
      if (!student)
        return rejected.push({ file: file.name, reason: `student "${sub.student.id}" is not on the roster` });
    }
    try {
      const result = gradeSubmission(engine, course, sub);
      graded.push({ file: file.name, exportedAt: sub.exportedAt, rosterEntry: student, ...result });
    } catch (error) {
      rejected.push({ file: file.name, reason: `could not be graded (${error.message})` });
    }
  });
  onProgress?.(files.length, files.length);

  // One submission per student: the latest, or the best, as the course says.
  const kept = new Map();
  const superseded = [];
  const identity = (g) => (g.rosterEntry ? rosterKey(g.rosterEntry)[0] : g.studentId.toLowerCase());
  for (const g of graded) {
    const k = identity(g);
    const other = kept.get(k);
    if (!other) {
      kept.set(k, g);
      continue;
    }
    const better =
      course.multipleSubmissions === 'best'
        ? g.total > other.total || (g.total === other.total && g.exportedAt > other.exportedAt)
        : g.exportedAt > other.exportedAt;
    const [win, lose] = better ? [g, other] : [other, g];
    kept.set(k, win);
    superseded.push({
      file: lose.file,
      student: lose.studentId,
      keptFile: win.file,
      rule: course.multipleSubmissions,
    });
  }
  const students = [...kept.values()].sort((a, b) => a.studentId.localeCompare(b.studentId));
  const missing = (roster ?? []).filter((s) => !rosterKey(s).some((k) => kept.has(k)));
  return { students, rejected, superseded, missing };
}

/** The identifier Moodle matches on: the ID number when the class has them, else the email. */
function identifierColumn(result, roster) {
  const hasIds = roster ? roster.some((s) => s.id) : result.students.some((s) => s.studentId);
  return hasIds ? 'ID number' : 'Email address';
}

/**
 * Moodle's grade import CSV: one identifier column (ID number or Email address), the full name and the
 * course total. Students on the roster without a submission get 0 or a blank, as the course says.
 */
export function gradebookCsv(course, result, roster) {
  const idCol = identifierColumn(result, roster);
  const pick = (s) => (idCol === 'ID number' ? s.id : s.email);
  const rows = [[idCol, 'Full name', `${course.title.en ?? course.id} total`]];
  for (const s of result.students) {
    const who = s.rosterEntry ?? { id: s.studentId, email: s.email, name: s.name };
    rows.push([pick(who) || s.studentId, who.name || s.name, s.total]);
  }
  for (const m of result.missing) rows.push([pick(m), m.name, course.missingSubmission === 'zero' ? 0 : '']);
  return toCsv(rows);
}

/** One row per student and exercise, with the misconception codes of the graded attempts. */
export function detailsCsv(result) {
  const rows = [
    [
      'Student ID',
      'Name',
      'Exercise',
      'Points',
      'Earned',
      'Graded attempts',
      'Correct',
      'Misconceptions',
      'Solution shown at',
      'Attempts after solution (not counted)',
      'Progress erased at',
      'Graded attempts missing from the file',
      'File',
    ],
  ];
  for (const s of result.students)
    for (const r of s.results)
      rows.push([
        s.studentId,
        s.name,
        r.key,
        r.points,
        r.earned,
        r.attemptsGraded,
        r.correct ? 'yes' : 'no',
        r.misconceptions.join(' '),
        r.solutionShownAt ?? '',
        r.attemptsAfterSolution,
        s.resets === null ? 'unknown' : s.resets.join(' '),
        s.attemptsMissing === null ? 'unknown' : s.attemptsMissing,
        s.file,
      ]);
  return toCsv(rows);
}

/** The detailed JSON the class report page opens. */
export function detailsJson(course, result, coreVersion, now = new Date()) {
  return {
    format: 'mouvements-3d/grades',
    version: 1,
    generatedAt: now.toISOString(),
    coreVersion,
    course: {
      id: course.id,
      title: course.title,
      exercises: course.exercises.map(({ key, kind, points }) => ({ key, kind, points })),
    },
    students: result.students.map(({ rosterEntry: _r, ...s }) => s),
    missing: result.missing,
    rejected: result.rejected,
    superseded: result.superseded,
  };
}
