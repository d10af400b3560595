import { spawn, execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { createServer } from 'node:net';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('../../', import.meta.url));
const vite = fileURLToPath(new URL('../../node_modules/vite/bin/vite.js', import.meta.url));

/** @returns {Promise<number>} a TCP port free right now on 127.0.0.1 */
function freePort() {
  return new Promise((resolve, reject) => {
    const server = createServer();
    server.once('error', reject);
    server.listen(0, '127.0.0.1', () => {
      const { port } = server.address();
      server.close(() => resolve(port));
    });
  });
}

async function waitUntilServing(url, child, timeoutMs) {
  const deadline = Date.now() + timeoutMs;
  while (Date.now() < deadline) {
    if (child.exitCode !== null) throw new Error(`vite preview exited with code ${child.exitCode}`);
    try {
      const response = await fetch(url);
      if (response.ok) return;
    } catch {
      /* not listening yet */
    }
    await new Promise((r) => setTimeout(r, 100));
  }
  throw new Error(`vite preview did not answer at ${url} within ${timeoutMs} ms`);
}

/**
 * Serves the built site with `vite preview` for the whole e2e run, and stops it afterwards. `npm test` builds
 * before; run alone (`npm run test:e2e`) without a build, this builds once first.
 */
export default async function setup(project) {
  // E2E_DIST=<folder>: build into that folder first and serve it (for working on a change while dist/ is in use).
  const outDir = process.env.E2E_DIST ?? `${root}dist`;
  if (process.env.E2E_DIST || !existsSync(`${outDir}/index.html`) || !existsSync(`${outDir}/lesson.html`)) {
    execFileSync(
      process.execPath,
      [vite, 'build', '--logLevel', 'warn', '--outDir', outDir, '--emptyOutDir'],
      {
        cwd: root,
        stdio: 'inherit',
      },
    );
  }
  const port = await freePort();
  const child = spawn(
    process.execPath,
    // --bypass-lock: several e2e runs (each its own build and port) may share the project.
    [
      vite,
      'preview',
      '--bypass-lock',
      '--outDir',
      outDir,
      '--port',
      String(port),
      '--strictPort',
      '--host',
      '127.0.0.1',
    ],
    {
      cwd: root,
      stdio: ['ignore', 'ignore', 'inherit'],
    },
  );
  const baseUrl = `http://127.0.0.1:${port}/`;
  try {
    await waitUntilServing(baseUrl, child, 15_000);
  } catch (error) {
    child.kill();
    throw error;
  }
  project.provide('baseUrl', baseUrl);
  return async () => {
    child.kill('SIGTERM');
    await new Promise((resolve) => (child.exitCode !== null ? resolve() : child.once('exit', resolve)));
  };
}
