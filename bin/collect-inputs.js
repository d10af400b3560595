/**
 * Turns the grader's command-line inputs (submission files, folders, and the .zip an LMS's "download all
 * submissions" gives, folders and zips inside it included) into a flat list of named files in memory, and a line
 * for everything that is not one. Nothing is extracted to disk, so a zip entry named "../x" cannot write anywhere.
 * Zips are read by web/grader/zip-entries.js (sizes checked before inflating, a running cap). On disk, a symbolic
 * link is followed only to a place inside the inputs given and never twice (so a loop ends), hidden files get a
 * line, and a file is sized before it is read.
 */
import { lstatSync, readdirSync, readFileSync, realpathSync, statSync } from 'node:fs';
import { basename, dirname, isAbsolute, join, relative, sep } from 'node:path';
import { inflateRawSync } from 'node:zlib';
import { collector } from '../web/grader/collect-bytes.js';
import { isHidden, LIMITS } from '../web/grader/zip-entries.js';

/**
 * Node's zlib as the zip reader's capped inflater: it stops as soon as the output passes the cap
 * (maxOutputLength), natively, so a bomb costs milliseconds.
 * @param {Uint8Array} data @param {number} cap
 */
export function zlibInflateCapped(data, cap) {
  try {
    const out = inflateRawSync(data, { maxOutputLength: Math.max(1, cap + 1) });
    return out.length > cap
      ? { over: true, spent: out.length }
      : { content: new Uint8Array(out.buffer, out.byteOffset, out.length) };
  } catch (error) {
    if (error.code === 'ERR_BUFFER_TOO_LARGE') return { over: true, spent: cap };
    throw error;
  }
}

/**
 * @param {string[]} paths
 * @param {{ limits?: typeof LIMITS }} [options]
 * @returns {{ files: { name: string, content: Uint8Array }[], rejected: { file: string, code: string,
 *   params: object }[] }}
 */
export function collectInputs(paths, { limits = LIMITS } = {}) {
  const {
    files,
    rejected,
    refuse,
    tooLarge,
    addFile: addBytes,
  } = collector({ limits, inflateRaw: zlibInflateCapped });

  const roots = [];
  const visited = new Set();
  const inside = (real) =>
    roots.some((root) => {
      const rel = relative(root, real);
      return rel === '' || !(rel === '..' || rel.startsWith(`..${sep}`) || isAbsolute(rel));
    });

  function addFile(path, stat) {
    if (tooLarge(path, stat.size)) return;
    let bytes;
    try {
      bytes = readFileSync(path);
    } catch (error) {
      refuse(path, 'input.unreadable', { detail: error.code ?? error.message });
      return;
    }
    addBytes(path, bytes);
  }

  function addPath(path, given) {
    let link;
    try {
      link = lstatSync(path);
    } catch {
      return refuse(path, 'input.missing');
    }
    let real;
    try {
      real = realpathSync(path);
    } catch (error) {
      return refuse(path, 'input.unreadable', { detail: error.code ?? error.message });
    }
    if (link.isSymbolicLink() && !given) {
      if (!inside(real)) return refuse(path, 'input.symlink-outside', { target: real });
      if (visited.has(real)) return refuse(path, 'input.symlink-seen', { target: real });
    }
    if (visited.has(real)) return undefined; // the same file named twice on the command line: read once
    visited.add(real);
    if (!given && isHidden(basename(path))) return refuse(path, 'input.hidden');
    const stat = statSync(real);
    if (stat.isDirectory()) {
      let names;
      try {
        names = readdirSync(path).sort();
      } catch (error) {
        return refuse(path, 'input.unreadable', { detail: error.code ?? error.message });
      }
      const before = files.length + rejected.length;
      // The real files first, then the links: a link to a file of the inputs is then the one not read twice.
      const isLink = (entry) => {
        try {
          return lstatSync(join(path, entry)).isSymbolicLink();
        } catch {
          return false;
        }
      };
      for (const entry of [...names.filter((n) => !isLink(n)), ...names.filter(isLink)])
        addPath(join(path, entry), false);
      if (files.length + rejected.length === before) refuse(path, 'input.empty-folder');
      return undefined;
    }
    if (!stat.isFile()) return refuse(path, 'input.special');
    return addFile(path, stat);
  }

  for (const p of paths) {
    try {
      const real = realpathSync(p);
      roots.push(statSync(real).isDirectory() ? real : dirname(real));
    } catch {
      // reported by addPath
    }
  }
  for (const p of paths) addPath(p.endsWith(sep) && p.length > 1 ? p.slice(0, -1) : p, true);
  return { files, rejected };
}
