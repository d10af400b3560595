/**
 * What one page costs as a reader first opens it (empty cache): the bytes that came over the network and in how many
 * requests, when its first 3-D scene was drawn, and how much its layout shifted. Shared by the page-load benchmark
 * (bench/page-load.mjs) and the byte-budget test (tests/e2e/page-weight.test.js).
 */

/**
 * Runs in the page before any of its scripts. The first scene drawn is the first canvas whose `data-frames`
 * (web/scene/scene-view.js counts the frames it draws) reaches 1. Layout shift is scored as Chromium's CLS is:
 * shifts not caused by input, grouped in session windows (gaps under 1 s, windows at most 5 s), the largest window.
 */
function instrumentPage() {
  const record = { firstSceneMs: null, shifts: [] };
  window.__pageLoad = record;
  new MutationObserver(() => {
    if (record.firstSceneMs !== null) return;
    for (const canvas of document.querySelectorAll('canvas[data-frames]')) {
      if (Number(canvas.dataset.frames) >= 1) {
        record.firstSceneMs = performance.now();
        return;
      }
    }
  }).observe(document, { subtree: true, attributes: true, attributeFilter: ['data-frames'] });
  new PerformanceObserver((list) => {
    for (const entry of list.getEntries()) {
      if (!entry.hadRecentInput) record.shifts.push({ at: entry.startTime, value: entry.value });
    }
  }).observe({ type: 'layout-shift', buffered: true });
}

/** @param {{ at: number, value: number }[]} shifts in time order @returns {number} the cumulative layout shift */
export function cumulativeLayoutShift(shifts) {
  let best = 0;
  let sum = 0;
  let start = -Infinity;
  let last = -Infinity;
  for (const { at, value } of shifts) {
    if (at - last > 1000 || at - start > 5000) {
      sum = 0;
      start = at;
    }
    sum += value;
    last = at;
    best = Math.max(best, sum);
  }
  return best;
}

/**
 * @param {import('playwright-core').BrowserContext} context a fresh profile (empty cache)
 * @param {string} url
 * @param {{ scene?: boolean, quietMs?: number, timeoutMs?: number, inspect?: (page: import('playwright-core').Page)
 *   => Promise<any> }} [options] scene: wait for a scene to be drawn (lesson pages); quietMs: how long the network
 *   must stay idle before the load counts as over; inspect: run on the loaded page before it closes
 * @returns {Promise<{
 *   url: string, bytes: number, requests: number, firstSceneMs: number|null, cls: number,
 *   resources: { url: string, type: string, bytes: number }[], inspected: any
 * }>} bytes as transferred (headers and gzipped bodies, as DevTools counts them)
 */
export async function measurePageLoad(
  context,
  url,
  { scene = false, quietMs = 700, timeoutMs = 15_000, inspect = null } = {},
) {
  const page = await context.newPage();
  const cdp = await context.newCDPSession(page);
  await cdp.send('Network.enable');
  await cdp.send('Network.setCacheDisabled', { cacheDisabled: true });
  const pending = new Map(); // requestId → { url, type }
  const resources = [];
  let lastActivity = Date.now();
  cdp.on('Network.requestWillBeSent', ({ requestId, request, type }) => {
    if (request.url.startsWith('data:')) return;
    pending.set(requestId, { url: request.url, type: type ?? 'Other' });
    lastActivity = Date.now();
  });
  const settle = (requestId, bytes) => {
    const request = pending.get(requestId);
    if (!request) return;
    pending.delete(requestId);
    resources.push({ ...request, bytes });
    lastActivity = Date.now();
  };
  cdp.on('Network.loadingFinished', ({ requestId, encodedDataLength }) =>
    settle(requestId, encodedDataLength),
  );
  cdp.on('Network.loadingFailed', ({ requestId }) => settle(requestId, 0));
  const errors = [];
  page.on('pageerror', (error) => errors.push(error.message));
  await page.addInitScript(instrumentPage);

  await page.goto(url, { waitUntil: 'load', timeout: timeoutMs });
  const deadline = Date.now() + timeoutMs;
  if (scene) {
    await page.waitForFunction(() => window.__pageLoad.firstSceneMs !== null, null, { timeout: timeoutMs });
  }
  while (pending.size > 0 || Date.now() - lastActivity < quietMs) {
    if (Date.now() > deadline) throw new Error(`${url}: still loading after ${timeoutMs} ms`);
    await new Promise((r) => setTimeout(r, 50));
  }
  const record = await page.evaluate(() => window.__pageLoad);
  const inspected = inspect ? await inspect(page) : undefined;
  await page.close();
  if (errors.length) throw new Error(`${url}: ${errors.join('; ')}`);
  return {
    url,
    bytes: resources.reduce((sum, r) => sum + r.bytes, 0),
    requests: resources.length,
    firstSceneMs: record.firstSceneMs,
    cls: cumulativeLayoutShift(record.shifts),
    resources,
    inspected,
  };
}
