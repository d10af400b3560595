/**
 * What a grading run writes and says, the same for the command line and the grading page: the files (the LMS
 * imports, the unmatched, the details) and the summary's lines in the reader's language, every value from a file
 * printed with its control characters escaped (printable.js).
 */
import { detailsCsv, detailsJson } from './gradebook.js';
import { canvasCsv, gradebookCsv, unmatchedCsv, worksheetCsv } from './lms-exports.js';
import { reason, say } from './messages.js';
import { printable as p } from './printable.js';

/**
 * @param {ReturnType<import('./course.js').courseDefinition>} course
 * @param {ReturnType<import('./gradebook.js').gradeClass>} result
 * @param {{ roster: object[] | null, worksheet: object | null, scaleTo?: number, lang: 'fr'|'en', coreVersion: string,
 *   now?: Date }} options
 * @returns {Record<string, string>} file name → text, in the order they are listed
 */
export function outputFiles(
  course,
  result,
  { roster, worksheet, scaleTo, lang, coreVersion, now = new Date() },
) {
  return {
    'gradebook.csv': gradebookCsv(course, result, roster, { scaleTo }),
    'unmatched.csv': unmatchedCsv(course, result, { lang }),
    'canvas-gradebook.csv': canvasCsv(course, result, roster, { scaleTo }),
    ...(worksheet
      ? { 'grading-worksheet.csv': worksheetCsv(course, result, worksheet, { scaleTo, lang }) }
      : {}),
    'details.csv': detailsCsv(result),
    'details.json': `${JSON.stringify(detailsJson(course, result, coreVersion, { lang, now }), null, 2)}\n`,
  };
}

/**
 * The summary: the course, the grades, the superseded, the missing, the uploader mismatches, the records to look
 * at, every rejected file with its reason.
 * @returns {string[]}
 */
export function summaryLines(course, result, { lang, scaleTo }) {
  const lines = [];
  const line = (code, params) => lines.push(say(reason(code, params), lang));
  const max = course.exercises.reduce((s, e) => s + e.points, 0);
  const mean = result.students.length
    ? result.students.reduce((s, x) => s + x.total, 0) / result.students.length
    : 0;
  const id = course.studentIdentifier ?? 'idnumber';
  line('cli.course', { course: p(course.id), exercises: course.exercises.length, max });
  line('cli.graded', { count: result.students.length, mean: mean.toFixed(2), max });
  if (scaleTo) line('cli.scaled', { scale: scaleTo });
  for (const s of result.superseded)
    line('cli.superseded', { rule: s.rule, kept: p(s.keptFile), file: p(s.file) });
  if (result.missing.length) {
    line(course.missingSubmission === 'zero' ? 'cli.missing-zero' : 'cli.missing-blank', {
      count: result.missing.length,
    });
    for (const m of result.missing)
      lines.push(`  ${p(m[id] || m.email || m.idnumber || `#${m.row}`)} ${p(m.name)}`);
  }
  if (result.spoofed.length) {
    line('cli.spoofed', { count: result.spoofed.length });
    for (const s of result.spoofed)
      lines.push(`  ${p(s.file)}: ${p(s.uploader.name)} → ${p(s.claimed[id])} ${p(s.claimed.name)}`);
  }
  // Honest records (docs/submissions.md): what the files themselves say happened.
  const flagged = result.students.filter((st) => st.notes.length);
  if (flagged.length) {
    line('cli.look-at', { count: flagged.length });
    for (const st of flagged)
      lines.push(
        `  ${p(st.studentId)} (${p(st.file)}): ${st.notes.map((n) => p(say(n, lang), 400)).join('; ')}`,
      );
  }
  if (result.rejected.length) {
    line('cli.rejected', { count: result.rejected.length });
    for (const r of result.rejected) lines.push(`  ${p(r.file, 400)}: ${p(say(r, lang), 400)}`);
  }
  if (result.students.length === 0) line('cli.nothing');
  return lines;
}
