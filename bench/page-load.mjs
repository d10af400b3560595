#!/usr/bin/env node
/**
 * npm run bench:pages — the page-load benchmark: the built site (dist/, `vite build`) served by a plain gzipping
 * static server (bench/static-server.mjs), each page opened in headless Chromium with an empty profile: the home page
 * and every ready lesson of lessons/manifest.json. Per page: bytes transferred, requests, time to the first 3-D scene
 * drawn, layout shift (bench/page-load-measure.mjs). Each figure is the median of RUNS loads; bytes and requests do
 * not vary between loads. `--resources` lists what each page loaded, largest first.
 */
import { existsSync, readFileSync } from 'node:fs';
import { mkdtemp, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { serveStatic } from './static-server.mjs';
import { measurePageLoad } from './page-load-measure.mjs';
// The flags that work headless on this machine, as the end-to-end tests use them.
import { CHROMIUM_ARGS } from '../tests/e2e/browser.js';

const root = fileURLToPath(new URL('../', import.meta.url));
const dist = process.env.PAGE_LOAD_DIST ?? join(root, 'dist');
const RUNS = Number(process.env.PAGE_LOAD_RUNS ?? 5);
const BUDGET_KB = 350; // issue 11: a lesson page, first loaded, transfers at most this (gzipped)
const showResources = process.argv.includes('--resources');

if (!existsSync(join(dist, 'lesson.html'))) {
  console.error(`No built site in ${dist}: run \`npx vite build\` first (npm run bench does).`);
  process.exit(1);
}
const manifest = JSON.parse(readFileSync(join(root, 'lessons/manifest.json'), 'utf8'));
const pages = [
  { name: 'home', path: 'index.html', scene: false },
  ...manifest.lessons
    .filter((l) => l.status === 'ready')
    .map((l) => ({ name: `lesson ${l.id}`, path: `lesson.html?id=${l.id}`, scene: true })),
];

const median = (values) => {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.floor(sorted.length / 2)];
};

const server = await serveStatic(dist);
const rows = [];
try {
  for (const { name, path, scene } of pages) {
    const runs = [];
    for (let i = 0; i < RUNS; i++) {
      const profile = await mkdtemp(join(tmpdir(), 'm3d-bench-'));
      const context = await chromium.launchPersistentContext(profile, {
        executablePath: '/usr/bin/chromium',
        headless: true,
        args: CHROMIUM_ARGS,
        viewport: { width: 1280, height: 720 },
        locale: 'fr-FR',
      });
      try {
        runs.push(await measurePageLoad(context, server.url + path, { scene }));
      } finally {
        await context.close();
        await rm(profile, { recursive: true, force: true });
      }
    }
    const first = runs[0];
    rows.push({
      name,
      kb: first.bytes / 1024,
      requests: first.requests,
      sceneMs: scene ? median(runs.map((r) => r.firstSceneMs)) : null,
      sceneRange: scene
        ? [Math.min(...runs.map((r) => r.firstSceneMs)), Math.max(...runs.map((r) => r.firstSceneMs))]
        : null,
      cls: median(runs.map((r) => r.cls)),
      budget: scene ? first.bytes <= BUDGET_KB * 1024 : null,
    });
    if (showResources) {
      console.log(`\n${name}:`);
      for (const r of [...first.resources].sort((a, b) => b.bytes - a.bytes)) {
        console.log(
          `  ${(r.bytes / 1024).toFixed(1).padStart(7)} KB  ${r.type.padEnd(10)} ${r.url.replace(server.url, '')}`,
        );
      }
    }
  }
} finally {
  await server.close();
}

console.log(`\nPage load (${RUNS} loads per page, empty cache, 1280×720, gzip; time: median [min–max])`);
console.log('| page | transferred (KB) | requests | first scene drawn (ms) | CLS | ≤ 350 KB |');
console.log('| --- | ---: | ---: | ---: | ---: | :---: |');
for (const r of rows) {
  const scene =
    r.sceneMs === null ? '–' : `${r.sceneMs.toFixed(0)} [${r.sceneRange.map((v) => v.toFixed(0)).join('–')}]`;
  const budget = r.budget === null ? '–' : r.budget ? 'yes' : '**no**';
  console.log(
    `| ${r.name} | ${r.kb.toFixed(1)} | ${r.requests} | ${scene} | ${r.cls.toFixed(3)} | ${budget} |`,
  );
}
