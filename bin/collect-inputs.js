/**
 * Turns the grader's command-line inputs (submission files, folders, and the .zip an LMS's "download
 * all submissions" gives, folders inside it included) into a flat list of named files in memory.
 * Nothing is extracted to disk, so a zip entry named "../x" cannot write anywhere; it is listed as
 * rejected like every other file that cannot be a submission.
 */
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { basename, join } from 'node:path';
import { unzipSync } from 'fflate';
import { MAX_BYTES } from '../web/grader/safe-json.js';

const MAX_ZIP_DEPTH = 3;
const isUnsafe = (name) =>
  name.startsWith('/') || /^[a-zA-Z]:/.test(name) || name.split(/[\\/]/).includes('..');

/**
 * @param {string[]} paths
 * @returns {{ files: { name: string, content: Uint8Array }[], rejected: { file: string, reason: string }[] }}
 */
export function collectInputs(paths) {
  const files = [];
  const rejected = [];

  function addZip(name, bytes, depth) {
    if (depth > MAX_ZIP_DEPTH) return rejected.push({ file: name, reason: 'zip nested too deeply' });
    let entries;
    try {
      entries = unzipSync(bytes);
    } catch (error) {
      return rejected.push({ file: name, reason: `not a readable zip (${error.message})` });
    }
    const names = Object.keys(entries).filter((n) => !n.endsWith('/'));
    if (names.length === 0) rejected.push({ file: name, reason: 'the zip holds no files' });
    for (const entry of names) {
      const full = `${name}!${entry}`;
      if (isUnsafe(entry))
        rejected.push({ file: full, reason: 'unsafe path in the zip (absolute or with "..")' });
      else addBytes(full, entries[entry], depth + 1);
    }
  }

  function addBytes(name, bytes, depth) {
    const lower = name.toLowerCase();
    if (lower.endsWith('.zip')) return addZip(name, bytes, depth);
    if (basename(lower).startsWith('.') || lower.includes('__macosx/')) return; // OS metadata, not handed in
    if (!lower.endsWith('.json')) return rejected.push({ file: name, reason: 'not a .json or .zip file' });
    if (bytes.length > MAX_BYTES)
      return rejected.push({ file: name, reason: `file too large (${bytes.length} bytes)` });
    files.push({ name, content: bytes });
  }

  function addPath(path) {
    let stat;
    try {
      stat = statSync(path);
    } catch {
      return rejected.push({ file: path, reason: 'no such file or folder' });
    }
    if (stat.isDirectory()) {
      const before = files.length + rejected.length;
      for (const entry of readdirSync(path).sort()) addPath(join(path, entry));
      if (files.length + rejected.length === before)
        rejected.push({ file: path, reason: 'empty folder: no submission files' });
    } else if (stat.size > 200 * MAX_BYTES) {
      rejected.push({ file: path, reason: `file too large (${stat.size} bytes)` });
    } else {
      addBytes(path, readFileSync(path), 0);
    }
  }

  for (const p of paths) addPath(p);
  return { files, rejected };
}
