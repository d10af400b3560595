/**
 * Grades a class: every handed-in file is graded or rejected with its reason (nothing is dropped silently), the
 * student it claims is found on the roster by the course's identifier, its uploader (the LMS folder it came in,
 * uploader.js) must be that same student unless the instructor allows a mismatch, one submission per student is
 * kept by the course's rule with a stated tie rule, and what the records say is listed per student.
 * The outputs for the LMS are in lms-exports.js; the detailed CSV and JSON here.
 */
import { toCsv } from './csv.js';
import { gradeSubmission } from './grade.js';
import { reason, say } from './messages.js';
import { identifierKey } from './roster.js';
import { parseSafeJson } from './safe-json.js';
import { validateSubmission } from './submission.js';
import { sameStudent, uploaderIndex, uploaderOf } from './uploader.js';

/**
 * Which of two graded files of one student is kept. `latest`: the later `exportedAt` (an unreadable date is older
 * than any); `best`: the higher total. Ties: the other criterion (the higher total for latest, the later date for
 * best), then the file whose name sorts last, so the outcome never depends on the order the files came in.
 */
export function preferred(a, b, rule) {
  const time = (g) => g.exportedAtTime ?? -Infinity;
  const byTime = time(a) === time(b) ? 0 : time(a) > time(b) ? 1 : -1;
  const byTotal = a.total === b.total ? 0 : a.total > b.total ? 1 : -1;
  const byName = a.file === b.file ? 0 : a.file > b.file ? 1 : -1;
  const order = rule === 'best' ? [byTotal, byTime, byName] : [byTime, byTotal, byName];
  return (order.find((x) => x !== 0) ?? 0) >= 0 ? a : b;
}

/** What a graded file's records say, as reasons (listed under "To look at"). */
function notesOf(g) {
  const notes = [];
  if (g.resets?.length)
    notes.push(reason('note.resets', { count: g.resets.length, dates: g.resets.join(', ') }));
  if (g.attemptsMissing) notes.push(reason('note.attempts-missing', { count: g.attemptsMissing }));
  const list = (pick) =>
    g.results
      .filter(pick)
      .map((r) => r.key)
      .join(', ');
  const after = g.results.filter((r) => r.attemptsAfterSolution);
  if (after.length)
    notes.push(
      reason('note.after-solution', {
        list: after.map((r) => `${r.key} (${r.attemptsAfterSolution})`).join(', '),
      }),
    );
  if (g.results.some((r) => r.copies > 1))
    notes.push(reason('note.merged', { list: list((r) => r.copies > 1) }));
  if (g.results.some((r) => r.undatedAttempts))
    notes.push(reason('note.bad-dates', { list: list((r) => r.undatedAttempts) }));
  const future = [
    ...(g.futureExport ? ['exportedAt'] : []),
    ...g.results.filter((r) => r.futureAttempts).map((r) => r.key),
  ];
  if (future.length)
    notes.push(
      reason('note.future-dates', { now: new Date(g.gradedAt).toISOString(), list: future.join(', ') }),
    );
  return notes;
}

/**
 * The grading of a class, one file at a time (so a page can show its progress between files): `add` grades or
 * rejects a file, `finish` keeps one submission per student and lists the missing.
 * @param {import('../core/exercise-engine').ExerciseEngine} engine
 * @param {ReturnType<import('./course.js').courseDefinition>} course
 * @param {{ idnumber: string, email: string, username: string, participant: string, name: string }[] | null}
 *   roster
 * @param {{ allowMismatch?: boolean, now?: number }} [options] allowMismatch: grade a file for the student it claims
 *   even when another student uploaded it (flagged)
 */
export function classGrader(engine, course, roster, { allowMismatch = false, now = Date.now() } = {}) {
  const identifier = course.studentIdentifier ?? 'idnumber';
  const rejected = [];
  const spoofed = [];
  const graded = [];
  const onRoster = new Map();
  for (const s of roster ?? [])
    if (identifierKey(s[identifier])) onRoster.set(identifierKey(s[identifier]), s);
  const uploaders = uploaderIndex(roster ?? []);
  const refuse = (file, r) => rejected.push({ file, ...r });
  // roster rows that uploaded a file not graded: without a graded one, their grade is left to the instructor
  const uploadedRejected = new Set();

  /** @param {{ name: string, content: string | Uint8Array }} file */
  function add(file) {
    const before = rejected.length;
    addFile(file);
    if (rejected.length > before && roster) {
      const row = uploaders.find(uploaderOf(file.name));
      if (row) uploadedRejected.add(row);
    }
  }

  /** @param {{ name: string, content: string | Uint8Array }} file */
  function addFile(file) {
    const parsed = parseSafeJson(file.content);
    if (!parsed.ok) return refuse(file.name, parsed.reason);
    const valid = validateSubmission(parsed.value);
    if (!valid.ok) return refuse(file.name, valid.reason);
    const sub = valid.submission;
    if (sub.courseId !== course.id)
      return refuse(file.name, reason('grade.other-course', { found: sub.courseId, expected: course.id }));
    // A file exported before the student gave their id: its variants are those of an anonymous browser id, which
    // no roster names. It is refused, saying so, never credited to anyone.
    if (sub.student.anonymous) return refuse(file.name, reason('grade.anonymous', { id: sub.student.id }));
    let student = null;
    const notes = [];
    if (roster) {
      student = onRoster.get(identifierKey(sub.student.id)) ?? null;
      if (!student)
        return refuse(
          file.name,
          reason('grade.not-on-roster', {
            id: sub.student.id,
            identifier: reason(`identifier.${identifier}`),
          }),
        );
      const uploader = uploaderOf(file.name);
      if (uploader) {
        const row = uploaders.find(uploader);
        if (!row) notes.push(reason('note.uploader-unknown', { folder: uploader.folder }));
        else if (!sameStudent(row, student, identifier)) {
          const params = {
            uploader: `${row.name || uploader.name} (${row[identifier] || uploader.participant})`,
            claimed: sub.student.id,
            claimedName: student.name || sub.student.name || '?',
          };
          spoofed.push({ file: file.name, uploader: row, claimed: student, allowed: allowMismatch });
          if (!allowMismatch) return refuse(file.name, reason('grade.spoofed', params));
          notes.push(reason('note.mismatch-allowed', params));
        }
      }
    }
    try {
      const result = gradeSubmission(engine, course, sub, { now });
      const g = {
        file: file.name,
        exportedAt: sub.exportedAt,
        rosterEntry: student,
        gradedAt: now,
        ...result,
      };
      g.notes = [...notesOf(g), ...notes];
      graded.push(g);
    } catch (error) {
      refuse(file.name, reason('grade.failed', { detail: error.message }));
    }
    return undefined;
  }

  function finish() {
    // One submission per student: the latest, or the best, as the course says (preferred above).
    const kept = new Map();
    const superseded = [];
    const key = (g) => (g.rosterEntry ? `roster ${g.rosterEntry.row}` : `id ${identifierKey(g.studentId)}`);
    for (const g of graded) {
      const k = key(g);
      const other = kept.get(k);
      if (!other) {
        kept.set(k, g);
        continue;
      }
      const win = preferred(g, other, course.multipleSubmissions);
      const lose = win === g ? other : g;
      kept.set(k, win);
      superseded.push({
        file: lose.file,
        student: lose.studentId,
        keptFile: win.file,
        rule: course.multipleSubmissions,
      });
    }
    const students = [...kept.values()].sort((a, b) =>
      a.studentId < b.studentId ? -1 : a.studentId > b.studentId ? 1 : 0,
    );
    const keptRows = new Set(students.map((s) => s.rosterEntry).filter(Boolean));
    const missing = (roster ?? [])
      .filter((s) => !keptRows.has(s))
      .map((s) => (uploadedRejected.has(s) ? { ...s, uploadedRejected: true } : s));
    return { students, rejected, superseded, missing, spoofed, identifier };
  }

  return { add, finish };
}

/**
 * Grades a class at once (the command line): every file through classGrader.
 * @param {import('../core/exercise-engine').ExerciseEngine} engine
 * @param {ReturnType<import('./course.js').courseDefinition>} course
 * @param {{ name: string, content: string | Uint8Array }[]} files
 * @param {Parameters<typeof classGrader>[2]} roster
 * @param {{ onProgress?: (done: number, total: number) => void, allowMismatch?: boolean, now?: number }} [options]
 */
export function gradeClass(engine, course, files, roster, { onProgress, ...options } = {}) {
  const grader = classGrader(engine, course, roster, options);
  files.forEach((file, i) => {
    onProgress?.(i, files.length);
    grader.add(file);
  });
  onProgress?.(files.length, files.length);
  return grader.finish();
}

/** The reasons of a result in words, for outputs that carry both (details.json keeps the code and the words). */
const withWords = (r, lang) => ({ ...r, reason: say(r, lang) });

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

/** The detailed JSON the class report page opens: every reason with its code and its words in `lang`. */
export function detailsJson(course, result, coreVersion, { now = new Date(), lang = 'en' } = {}) {
  return {
    format: 'mouvements-3d/grades',
    version: 1,
    generatedAt: now.toISOString(),
    coreVersion,
    course: {
      id: course.id,
      title: course.title,
      studentIdentifier: course.studentIdentifier,
      exercises: course.exercises.map(({ key, kind, points }) => ({ key, kind, points })),
    },
    students: result.students.map(({ rosterEntry: _r, notes, gradedAt: _g, ...s }) => ({
      ...s,
      notes: notes.map((n) => withWords(n, lang)),
    })),
    missing: result.missing,
    rejected: result.rejected.map((r) => withWords(r, lang)),
    superseded: result.superseded,
  };
}
