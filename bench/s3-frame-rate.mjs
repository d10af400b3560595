#!/usr/bin/env node
/**
 * The S³ view while a student drags the body (issue 15: thousands of points through the core's batch functions, at
 * the frame rate of the screen). The built widget page (dist/widget.html) mounts `hypersphere-projection` with N
 * points, N = 1000, 5000 and 20000 (its largest), in headless Chromium; the mouse drags the body, one move per
 * animation frame, and the page records the time between frames. Chromium's CPU profiler (DevTools protocol) splits
 * the main thread's busy time of the same drag into the core (the WebAssembly code and its JS glue), three.js, the
 * site's other scripts (the widget, the page) and the browser's own work on that thread (style, layout, the WebGL
 * command stream, garbage collection: the profiler's "(program)" and "(garbage collector)"). Headless Chromium draws with SwiftShader,
 * WebGL on the CPU: the frame times include the drawing a GPU would do, so they are an upper bound of a student's.
 * A benchmark, never a test: `npm run bench` prints it; docs/benchmarks.md keeps the figures with the machine.
 */
import { existsSync } from 'node:fs';
import { mkdtemp, rm } from 'node:fs/promises';
import { cpus, tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { serveStatic } from './static-server.mjs';
import { CHROMIUM_ARGS } from '../tests/e2e/browser.js';

const root = fileURLToPath(new URL('../', import.meta.url));
const dist = process.env.PAGE_LOAD_DIST ?? join(root, 'dist');
const COUNTS = [1000, 5000, 20000];
const MOVES = Number(process.env.S3_BENCH_MOVES ?? 120);

if (!existsSync(join(dist, 'widget.html'))) {
  console.error(`No built site in ${dist}: run \`npx vite build\` first (npm run bench does).`);
  process.exit(1);
}

/** @param {number[]} values @param {number} p in [0, 1] */
const quantile = (values, p) => {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.min(sorted.length - 1, Math.floor(p * sorted.length))];
};

/** Which part of the page a profiled function belongs to, by the script it comes from. */
function partOf(url) {
  if (url.startsWith('wasm://') || /\/rotcore-[^/]*\.js$|\/core-[^/]*\.js$/.test(url)) return 'core';
  if (/\/three-[^/]*\.js$/.test(url)) return 'three';
  return 'site';
}

/** Self time by part, in ms, from a CDP CPU profile (samples × their time deltas). */
function timeByPart(profile) {
  const partOfNode = new Map(profile.nodes.map((node) => [node.id, node]));
  const totals = { core: 0, three: 0, site: 0, browser: 0, idle: 0 };
  profile.samples.forEach((id, i) => {
    const node = partOfNode.get(id);
    const ms = (profile.timeDeltas[i] ?? 0) / 1000;
    const name = node.callFrame.functionName;
    if (name === '(idle)' || name === '(program)' || name === '(garbage collector)') {
      totals[name === '(idle)' ? 'idle' : 'browser'] += ms;
      return;
    }
    totals[partOf(node.callFrame.url)] += ms;
  });
  return totals;
}

async function measure(context, baseUrl, count) {
  const page = await context.newPage();
  const props = encodeURIComponent(JSON.stringify({ count }));
  await page.goto(`${baseUrl}widget.html?name=hypersphere-projection&lang=en&props=${props}`);
  await page.waitForSelector('main[data-ready="true"]', { timeout: 30_000 });
  const canvas = page.locator('canvas.scene-canvas').first();
  await canvas.scrollIntoViewIfNeeded();
  const box = await canvas.boundingBox();
  const cx = box.x + box.width / 2;
  const cy = box.y + box.height / 2;

  const cdp = await context.newCDPSession(page);
  await cdp.send('Profiler.enable');
  await cdp.send('Profiler.setSamplingInterval', { interval: 200 });
  await page.evaluate(() => {
    window.__frames = [];
    const tick = (now) => {
      window.__frames.push(now);
      if (window.__frames.length < 100000) requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  });
  await page.mouse.move(cx, cy);
  await page.mouse.down();
  await cdp.send('Profiler.start');
  const started = await page.evaluate(() => performance.now());
  for (let i = 0; i < MOVES; i++) {
    // a slow circle: every move changes the body's Euler angles, so every frame recomputes the slice and the
    // neighbourhoods of q and −q through the batch functions, and redraws both scenes
    const a = (2 * Math.PI * i) / MOVES;
    await page.mouse.move(cx + 60 * Math.cos(a), cy + 40 * Math.sin(a));
    await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => resolve())));
  }
  const ended = await page.evaluate(() => performance.now());
  const { profile } = await cdp.send('Profiler.stop');
  await page.mouse.up();
  const frames = await page.evaluate(
    ([from, to]) => window.__frames.filter((t) => t >= from && t <= to),
    [started, ended],
  );
  await page.close();
  const gaps = frames.slice(1).map((t, i) => t - frames[i]);
  const parts = timeByPart(profile);
  const busy = parts.core + parts.three + parts.site + parts.browser;
  return {
    count,
    frames: gaps.length,
    medianMs: quantile(gaps, 0.5),
    p95Ms: quantile(gaps, 0.95),
    fps: (1000 * gaps.length) / (frames.at(-1) - frames[0]),
    share: {
      core: parts.core / busy,
      three: parts.three / busy,
      site: parts.site / busy,
      browser: parts.browser / busy,
    },
    busyPerMoveMs: busy / MOVES,
  };
}

const server = await serveStatic(dist);
const profileDir = await mkdtemp(join(tmpdir(), 'm3d-s3-bench-'));
const context = await chromium.launchPersistentContext(profileDir, {
  executablePath: '/usr/bin/chromium',
  headless: true,
  args: CHROMIUM_ARGS,
  viewport: { width: 1280, height: 720 },
});
const rows = [];
try {
  for (const count of COUNTS) rows.push(await measure(context, server.url, count));
} finally {
  await context.close();
  await rm(profileDir, { recursive: true, force: true });
  await server.close();
}

const percent = (x) => `${(100 * x).toFixed(0)} %`;
console.log(
  `\nS³ view dragged (hypersphere-projection, ${MOVES} mouse moves, one per frame; headless Chromium, SwiftShader; ` +
    `${cpus().length} × ${cpus()[0]?.model.trim()})`,
);
console.log(
  '| points | frames | frame time median (ms) | p95 (ms) | fps | main thread busy per move (ms) | core | three.js | site | browser |',
);
console.log('| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |');
for (const r of rows)
  console.log(
    `| ${r.count} | ${r.frames} | ${r.medianMs.toFixed(1)} | ${r.p95Ms.toFixed(1)} | ${r.fps.toFixed(1)} | ` +
      `${r.busyPerMoveMs.toFixed(2)} | ${percent(r.share.core)} | ${percent(r.share.three)} | ` +
      `${percent(r.share.site)} | ${percent(r.share.browser)} |`,
  );
