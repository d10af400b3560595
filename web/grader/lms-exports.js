/**
 * The files an LMS imports, written to the rules of its own importer (docs/submissions.md, "What the LMS
 * accepts"):
 * - gradebook.csv, Moodle's gradebook CSV import (grade/import/csv): one identifier column, a name, the total.
 *   Moodle aborts the whole import on an identifier it does not know, gives a row with a blank identifier the grade
 *   to the student of the row before, and refuses grades above the item's maximum: so only roster-matched rows with
 *   an identifier are written, and `scaleTo` brings totals onto the grade item's scale;
 * - unmatched.csv: everyone left out of it, with the reason;
 * - grading-worksheet.csv, the assignment's "Upload grading worksheet" (assignfeedback_offline): the worksheet the
 *   instructor downloaded, every column and header kept as Moodle wrote them (it finds its columns by their names in
 *   the interface's language), the Grade filled in (scaled to the row's Maximum Grade unless `scaleTo` says
 *   otherwise) and the feedback column listing the exercises missed;
 * - canvas-gradebook.csv, Canvas's gradebook import: Student, ID, SIS User ID, SIS Login ID, Section, then the
 *   assignment column, with a "Points Possible" row.
 */
import { toCsv } from './csv.js';
import { MOODLE_COLUMN } from './identifiers.js';
import { reason, say } from './messages.js';
import { identifierKey } from './roster.js';

/** A total on the grade item's scale, to 2 decimals (what Moodle shows). */
export function scaled(total, max, scaleTo) {
  if (!scaleTo || !max) return Math.round(total * 100) / 100;
  return Math.round(((total * scaleTo) / max) * 100) / 100;
}

const courseMax = (course) => course.exercises.reduce((s, e) => s + e.points, 0);
const title = (course) => course.title.en ?? course.id;
/** A roster student without a graded submission: 0 or blank as the course says, blank when they uploaded files that
 * could not be graded (a spoofed, damaged or foreign file: the instructor decides, unmatched.csv says why). */
const missingGrade = (course, m) => (course.missingSubmission === 'zero' && !m?.uploadedRejected ? 0 : '');

/** The students who can go into an import: on the roster with the identifier, or (no roster) with the file's id. */
function importable(result, roster, identifier) {
  const rows = [];
  for (const s of result.students) {
    const value = s.rosterEntry ? s.rosterEntry[identifier] : s.studentId;
    if (identifierKey(value))
      rows.push({ value, name: s.rosterEntry?.name || s.name, graded: s, entry: s.rosterEntry });
  }
  for (const m of result.missing)
    if (identifierKey(m[identifier]))
      rows.push({ value: m[identifier], name: m.name, graded: null, entry: m });
  return rows;
}

/** Moodle's gradebook CSV import. */
export function gradebookCsv(course, result, roster, { scaleTo } = {}) {
  const identifier = course.studentIdentifier ?? 'idnumber';
  const max = courseMax(course);
  const rows = [[MOODLE_COLUMN[identifier], 'Full name', `${title(course)} total`]];
  for (const r of importable(result, roster, identifier))
    rows.push([
      r.value,
      r.name,
      r.graded ? scaled(r.graded.total, max, scaleTo) : missingGrade(course, r.entry),
    ]);
  return toCsv(rows);
}

/**
 * Everyone left out of the imports, with the reason's code and words: roster rows without the identifier, and
 * files refused for a student the roster or the uploader does not vouch for.
 */
export function unmatchedCsv(course, result, { lang = 'en' } = {}) {
  const identifier = course.studentIdentifier ?? 'idnumber';
  const rows = [['Identifier', 'Name', 'File', 'Code', 'Reason']];
  const add = (value, name, file, r) => rows.push([value, name, file, r.code, say(r, lang)]);
  for (const m of result.missing)
    if (!identifierKey(m[identifier]))
      add(
        '',
        m.name,
        '',
        reason('unmatched.no-identifier', { identifier: reason(`identifier.${identifier}`) }),
      );
  for (const m of result.missing)
    if (m.uploadedRejected && identifierKey(m[identifier]))
      add(m[identifier], m.name, '', reason('unmatched.rejected-only'));
  for (const r of result.rejected)
    if (['grade.not-on-roster', 'grade.spoofed', 'grade.anonymous'].includes(r.code))
      add(r.params.id ?? r.params.claimed ?? '', r.params.claimedName ?? '', r.file, r);
  return toCsv(rows);
}

const FEEDBACK_HEADERS = ['feedback comments', 'commentaires de feedback', 'commentaires', 'feedback'];
const findHeader = (fields, names) => fields.find((f) => names.includes(f.trim().toLowerCase()));

/** The feedback of one student: the exercises that did not earn all their points. */
function feedbackOf(graded, lang) {
  const missed = graded.results.filter((r) => r.earned < r.points);
  if (missed.length === 0) return say(reason('feedback.all-correct'), lang);
  return say(
    reason('feedback.missed', {
      list: missed.map((r) => `${r.key} (${Math.round(r.earned * 100) / 100}/${r.points})`).join(', '),
    }),
    lang,
  );
}

/**
 * The grading worksheet, filled in.
 * @param {{ fields: string[], rows: Record<string, string>[] }} worksheet as downloaded (roster.js)
 */
export function worksheetCsv(course, result, worksheet, { scaleTo, lang = 'en' } = {}) {
  const fields = [...worksheet.fields];
  const gradeCol = findHeader(fields, ['grade', 'note']) ?? 'Grade';
  const maxCol = findHeader(fields, ['maximum grade', 'note maximale']);
  const idCol = findHeader(fields, ['identifier', 'identifiant']);
  let feedbackCol = findHeader(fields, FEEDBACK_HEADERS);
  if (!fields.includes(gradeCol)) fields.push(gradeCol);
  if (!feedbackCol) fields.push((feedbackCol = 'Feedback comments'));
  const byParticipant = new Map();
  for (const s of result.students)
    if (s.rosterEntry?.participant) byParticipant.set(s.rosterEntry.participant, s);
  // Zero for a roster student without a submission only when the roster names them by the course's identifier: one
  // without it may well have handed in a file no one could match (unmatched.csv), so their row is left to the
  // instructor.
  const identifier = course.studentIdentifier ?? 'idnumber';
  const missingRows = new Set(
    result.missing
      .filter((m) => m.participant && identifierKey(m[identifier]) && !m.uploadedRejected)
      .map((m) => m.participant),
  );
  const max = courseMax(course);
  const rows = [fields];
  for (const row of worksheet.rows) {
    const participant = /(\d+)\s*$/.exec(row[idCol] ?? '')?.[1] ?? '';
    const out = { ...row };
    const graded = byParticipant.get(participant);
    const rowMax = Number.parseFloat(String(row[maxCol] ?? '').replace(',', '.'));
    const scale = scaleTo ?? (Number.isFinite(rowMax) && rowMax > 0 ? rowMax : undefined);
    if (graded) {
      out[gradeCol] = scaled(graded.total, max, scale);
      out[feedbackCol] = feedbackOf(graded, lang);
    } else if (missingRows.has(participant) && course.missingSubmission === 'zero') {
      out[gradeCol] = 0;
      out[feedbackCol] = say(reason('feedback.none'), lang);
    } else if (!/^\s*\d+([.,]\d+)?\s*$/.test(String(row[gradeCol] ?? ''))) {
      // Moodle reads any text as a number (so "-" would be 0): a row left ungraded has an empty grade, which it skips
      out[gradeCol] = '';
    }
    rows.push(fields.map((f) => out[f] ?? ''));
  }
  return toCsv(rows);
}

/** Canvas's gradebook import. */
export function canvasCsv(course, result, roster, { scaleTo } = {}) {
  const identifier = course.studentIdentifier ?? 'idnumber';
  const max = courseMax(course);
  const rows = [
    ['Student', 'ID', 'SIS User ID', 'SIS Login ID', 'Section', `${title(course)} total`],
    ['Points Possible', '', '', '', '', scaleTo ?? max],
  ];
  for (const r of importable(result, roster, identifier)) {
    const e = r.entry ?? {};
    const sisUser = e.idnumber ?? (identifier === 'idnumber' ? r.value : '');
    const login = e.username || e.email || (identifier !== 'idnumber' ? r.value : '');
    rows.push([
      r.name,
      '',
      sisUser,
      login,
      '',
      r.graded ? scaled(r.graded.total, max, scaleTo) : missingGrade(course),
    ]);
  }
  return toCsv(rows);
}
