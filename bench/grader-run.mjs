// One timed grading run for bench/grader-bench.mjs, in a process of its own: `cli` (bin/grade-main.js, as
// `npm run grade` runs it), `page` (web/grader/grade-run.js, the grading page's code) or `bomb` (the command line on
// bomb.zip alone). Prints one JSON line:
// seconds, students graded, peak resident memory (MB).
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { main } from '../bin/grade-main.js';
import { loadExerciseEngine } from '../web/core/exercise-engine.js';
import { gradeRun } from '../web/grader/grade-run.js';

const [mode, dir] = process.argv.slice(2);
const sink = { isTTY: false, write: () => true };
const t0 = process.hrtime.bigint();
let graded;
if (mode === 'bomb') {
  // a zip bomb alone: nothing to grade (exit 1), the time and memory it costs to refuse it
  const status = await main(
    [
      '--course',
      join(dir, 'course.json'),
      '--lessons',
      join(dir, 'lessons'),
      '--out',
      join(dir, 'out-bomb'),
      join(dir, 'bomb.zip'),
    ],
    { LANG: 'C' },
    { stdout: sink, stderr: sink },
  );
  if (status !== 1) throw new Error(`exit ${status}`);
  graded = 0;
} else if (mode === 'cli') {
  const out = join(dir, 'out');
  const status = await main(
    [
      '--course',
      join(dir, 'course.json'),
      '--lessons',
      join(dir, 'lessons'),
      '--roster',
      join(dir, 'worksheet.csv'),
    ].concat(['--scale-to', '20', '--out', out, join(dir, 'submissions.zip')]),
    { LANG: 'C' },
    { stdout: sink, stderr: sink },
  );
  if (status !== 0) throw new Error(`exit ${status}`);
  graded = JSON.parse(readFileSync(join(out, 'details.json'), 'utf8')).students.length;
} else {
  const engine = await loadExerciseEngine();
  const config = JSON.parse(readFileSync(join(dir, 'course.json'), 'utf8'));
  const lessons = { l: JSON.parse(readFileSync(join(dir, 'lessons', 'l', 'lesson.json'), 'utf8')) };
  const run = await gradeRun({
    engine,
    config,
    lessons,
    files: [{ name: 'submissions.zip', bytes: readFileSync(join(dir, 'submissions.zip')) }],
    rosterText: readFileSync(join(dir, 'worksheet.csv'), 'utf8'),
    scaleTo: 20,
    lang: 'en',
    pause: () => new Promise((resolve) => setImmediate(resolve)),
  });
  graded = run.result.students.length;
}
const seconds = Number(process.hrtime.bigint() - t0) / 1e9;
console.log(JSON.stringify({ seconds, graded, maxRssMB: Math.round(process.resourceUsage().maxRSS / 1024) }));
