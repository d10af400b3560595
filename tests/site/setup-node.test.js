// scripts/check-node.sh, which scripts/setup.sh runs first: run with a fake `node` first on PATH, it passes a Node
// as new as package.json's "engines" asks and refuses an older or missing one in one line that says what to do.
import { describe, expect, it } from 'vitest';
import { spawnSync } from 'node:child_process';
import { chmodSync, mkdtempSync, readFileSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

const script = fileURLToPath(new URL('../../scripts/check-node.sh', import.meta.url));
const engines = JSON.parse(readFileSync(new URL('../../package.json', import.meta.url), 'utf8')).engines.node;

/** Runs the check with a PATH of one folder: a `node` that prints `version` (none for null) and the tools the script uses. */
function checkWith(version) {
  const bin = mkdtempSync(join(tmpdir(), 'm3d-node-'));
  try {
    if (version !== null) {
      writeFileSync(join(bin, 'node'), `#!/bin/sh\necho ${version}\n`);
      chmodSync(join(bin, 'node'), 0o755);
    }
    for (const tool of ['dirname', 'sed', 'head']) symlinkSync(`/usr/bin/${tool}`, join(bin, tool));
    const r = spawnSync('/bin/bash', [script], { env: { PATH: bin }, encoding: 'utf8' });
    return { status: r.status, out: (r.stdout + r.stderr).trim() };
  } finally {
    rmSync(bin, { recursive: true, force: true });
  }
}

describe('the Node version check of setup', () => {
  it('reads its minimum from package.json’s engines', () => {
    expect(engines).toBe('>=20.19');
  });

  it('passes a Node at or above the minimum, silently', () => {
    for (const v of ['v20.19.0', 'v20.20.2', 'v22.12.0', 'v24.1.0'])
      expect(checkWith(v), v).toEqual({ status: 0, out: '' });
  });

  it('refuses an older Node in one line naming the version found and how to get a suitable one', () => {
    for (const v of ['v18.19.0', 'v20.18.3', 'v16.0.0', 'garbage']) {
      const { status, out } = checkWith(v);
      expect(status, v).toBe(1);
      expect(out.split('\n'), v).toHaveLength(1);
      expect(out).toContain('20.19 or newer');
      expect(out).toMatch(/nvm|nodejs\.org/);
      if (v !== 'garbage') expect(out).toContain(v);
    }
  });

  it('says so in one line when there is no Node at all', () => {
    const { status, out } = checkWith(null);
    expect(status).toBe(1);
    expect(out.split('\n')).toHaveLength(1);
    expect(out).toMatch(/Node\.js is missing/);
  });
});
