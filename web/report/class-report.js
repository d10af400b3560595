/**
 * The class report's numbers, from the grader's details.json: the score distribution, each
 * exercise's success rate, the most frequent misconceptions per exercise, and the records to look at
 * (erased progress, graded attempts missing from a file, attempts after the solution). Pure: the page
 * draws what this returns, and the tests check it in node.
 */

const isObject = (v) => v !== null && typeof v === 'object' && !Array.isArray(v);

/**
 * Checks that a parsed file is the grader's output.
 * @returns {{ ok: true, grades: object } | { ok: false, reason: string }}
 */
export function validateGrades(value) {
  // a student's file opened here instead of the grader's output: say what it is and what to do
  if (isObject(value) && value.format === 'mouvements-3d/submission')
    return { ok: false, reason: 'submission' };
  if (!isObject(value) || value.format !== 'mouvements-3d/grades') return { ok: false, reason: 'not-grades' };
  if (value.version !== 1) return { ok: false, reason: 'version' };
  if (!isObject(value.course) || !Array.isArray(value.course.exercises) || !Array.isArray(value.students))
    return { ok: false, reason: 'incomplete' };
  for (const s of value.students) {
    if (!isObject(s) || typeof s.total !== 'number' || !Array.isArray(s.results))
      return { ok: false, reason: 'incomplete' };
  }
  return { ok: true, grades: value };
}

/**
 * @param {object} grades a validated details.json
 * @param {number} [bins] how many bars in the distribution
 */
export function classReport(grades, bins = 10) {
  const exercises = grades.course.exercises;
  const max = exercises.reduce((s, e) => s + e.points, 0);
  const students = grades.students;
  const histogram = Array.from({ length: bins }, (_, i) => ({
    from: (i * max) / bins,
    to: ((i + 1) * max) / bins,
    count: 0,
  }));
  for (const s of students) {
    const i = max === 0 ? 0 : Math.min(bins - 1, Math.floor((s.total / max) * bins));
    histogram[Math.max(0, i)].count += 1;
  }
  const perExercise = exercises.map((ex) => {
    const results = students.map((s) => s.results.find((r) => r.key === ex.key)).filter(Boolean);
    const attempted = results.filter((r) => r.attemptsGraded > 0);
    const counts = new Map();
    for (const r of results)
      for (const code of r.misconceptions ?? []) counts.set(code, (counts.get(code) ?? 0) + 1);
    const misconceptions = [...counts.entries()]
      .map(([code, count]) => ({ code, count }))
      .sort((a, b) => b.count - a.count || a.code.localeCompare(b.code));
    return {
      key: ex.key,
      kind: ex.kind,
      points: ex.points,
      attempted: attempted.length,
      correct: results.filter((r) => r.correct).length,
      successRate: students.length ? results.filter((r) => r.correct).length / students.length : 0,
      misconceptions,
    };
  });
  const totals = students.map((s) => s.total).sort((a, b) => a - b);
  const mean = totals.length ? totals.reduce((a, b) => a + b, 0) / totals.length : 0;
  const median = totals.length
    ? totals.length % 2
      ? totals[(totals.length - 1) / 2]
      : (totals[totals.length / 2 - 1] + totals[totals.length / 2]) / 2
    : 0;
  // What the students' own files say happened (docs/submissions.md, "Honest records").
  const records = students
    .map((s) => ({
      studentId: s.studentId,
      name: s.name ?? '',
      resets: s.resets?.length ?? 0,
      attemptsMissing: s.attemptsMissing ?? 0,
      afterSolution: (s.results ?? [])
        .filter((r) => r.attemptsAfterSolution > 0)
        .map((r) => ({ key: r.key, count: r.attemptsAfterSolution })),
    }))
    .filter((r) => r.resets || r.attemptsMissing || r.afterSolution.length);
  // Files not graded, with their reason's code (said in the page's language) or, from an older grader, its words.
  const rejectedFiles = (grades.rejected ?? [])
    .filter((r) => isObject(r) && typeof r.file === 'string')
    .map((r) => ({
      file: r.file,
      ...(typeof r.code === 'string' ? { code: r.code, params: isObject(r.params) ? r.params : {} } : {}),
      words: typeof r.reason === 'string' ? r.reason : '',
    }));
  return {
    students: students.length,
    records,
    rejectedFiles,
    missing: (grades.missing ?? []).length,
    rejected: (grades.rejected ?? []).length,
    max,
    mean,
    median,
    histogram,
    perExercise,
  };
}
