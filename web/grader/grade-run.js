/**
 * One grading run over files given as bytes (the grading page's dropped files; the tests' fixtures), by the very
 * pieces the command line uses: collect-bytes.js (zips and their rules), classGrader (gradebook.js), outputs.js.
 * Between files it yields to the caller's `pause`, so a page can draw its progress on a class of thousands.
 */
import { collector } from './collect-bytes.js';
import { courseDefinition } from './course.js';
import { classGrader } from './gradebook.js';
import { outputFiles, summaryLines } from './outputs.js';
import { parseRoster } from './roster.js';

/**
 * @param {{ engine: import('../core/exercise-engine').ExerciseEngine, config: object, lessons: Record<string, object>,
 *   files: { name: string, bytes: Uint8Array }[], rosterText?: string | null, scaleTo?: number,
 *   allowMismatch?: boolean, lang: 'fr'|'en', now?: Date, inflateRaw?: Function,
 *   onProgress?: (done: number, total: number) => void, pause?: () => Promise<void>, every?: number }} run
 * @returns {Promise<{ ok: true, result: object, files: Record<string, string>, lines: string[] } |
 *   { ok: false, reason: { code: string, params: object } | string }>} reason: the roster's (a code) or the course's
 */
export async function gradeRun({
  engine,
  config,
  lessons,
  files,
  rosterText = null,
  scaleTo,
  allowMismatch = false,
  lang,
  now = new Date(),
  inflateRaw,
  onProgress,
  pause,
  every = 25,
}) {
  let course;
  try {
    course = courseDefinition(config, lessons);
  } catch (error) {
    return { ok: false, reason: error.message };
  }
  let roster = null;
  let worksheet = null;
  if (rosterText !== null && rosterText !== undefined) {
    const parsed = parseRoster(rosterText, { identifier: course.studentIdentifier });
    if (!parsed.ok) return { ok: false, reason: parsed.reason };
    roster = parsed.students;
    worksheet = parsed.worksheet;
  }
  const inputs = collector(inflateRaw ? { inflateRaw } : {});
  for (const f of files) inputs.addFile(f.name, f.bytes);
  const grader = classGrader(engine, course, roster, { allowMismatch, now: now.getTime() });
  const total = inputs.files.length;
  for (let i = 0; i < total; i++) {
    grader.add(inputs.files[i]);
    if ((i + 1) % every === 0 || i + 1 === total) {
      onProgress?.(i + 1, total);
      await pause?.();
    }
  }
  const result = grader.finish();
  result.rejected = [...inputs.rejected, ...result.rejected];
  return {
    ok: true,
    course,
    result,
    files: outputFiles(course, result, {
      roster,
      worksheet,
      scaleTo,
      lang,
      coreVersion: engine.version,
      now,
    }),
    lines: summaryLines(course, result, { lang, scaleTo }),
  };
}
