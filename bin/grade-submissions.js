#!/usr/bin/env node
/**
 * The instructor's grader, `npm run grade -- …` (README "Grading a class"; --help). This first file uses nothing but
 * node itself, so that on a fresh clone it can say in one line what to run, instead of a stack trace: the npm
 * packages (npm ci) and the WebAssembly exercise engine (npm run build:wasm) must be there. Then the grader itself
 * (grade-main.js) runs.
 */
import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

const root = new URL('../', import.meta.url);
const french = /^fr/i.test(process.env.LC_ALL || process.env.LC_MESSAGES || process.env.LANG || '');
const langFlag =
  process.argv.find((a, i) => process.argv[i - 1] === '--lang') ??
  process.argv.find((a) => a.startsWith('--lang='))?.slice(7);
const fr = langFlag ? langFlag === 'fr' : french;
const helpOnly = process.argv.slice(2).some((a) => ['-h', '--help', '--version', '-v'].includes(a));

function stop(fix, missing) {
  process.stderr.write(
    fr
      ? `grade-submissions : ${missing} manque : lancez « ${fix} » dans ${fileURLToPath(root)}, puis relancez.\n`
      : `grade-submissions: ${missing} is missing: run "${fix}" in ${fileURLToPath(root)}, then run this again.\n`,
  );
  process.exit(1);
}

if (
  !existsSync(new URL('node_modules/fflate/package.json', root)) ||
  !existsSync(new URL('node_modules/papaparse/package.json', root))
)
  stop('npm ci', fr ? 'node_modules (les paquets npm)' : 'node_modules (the npm packages)');
if (
  !helpOnly &&
  !['exercise-engine.mjs', 'exercise-engine.wasm'].every((f) =>
    existsSync(new URL(`web/core/gen/${f}`, root)),
  )
)
  stop(
    'npm run build:wasm',
    fr
      ? 'web/core/gen/exercise-engine.wasm (le moteur d’exercices)'
      : 'web/core/gen/exercise-engine.wasm (the exercise engine)',
  );

const { main } = await import('./grade-main.js');
process.exitCode = await main(process.argv.slice(2), process.env);
