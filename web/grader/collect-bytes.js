/**
 * The files handed in, as bytes with their names, turned into submissions to grade and a line for everything else:
 * a .json is a submission (sized first), a .zip is read by zip-entries.js (zips inside it too, sharing one budget),
 * anything else is refused. The command line feeds it from the disk (bin/collect-inputs.js), the grading page from
 * the files the instructor drops: the same rules, the same reasons.
 */
import { reason } from './messages.js';
import { MAX_BYTES } from './safe-json.js';
import { inflateRawCapped, LIMITS, readZip } from './zip-entries.js';

/** A zip larger than this is not read at all (a class's download is a few hundred megabytes at most). */
export const MAX_ZIP_FILE_BYTES = 1024 * 1024 * 1024;

/**
 * @param {{ limits?: typeof LIMITS, inflateRaw?: typeof inflateRawCapped }} [options]
 * @returns {{ files: { name: string, content: Uint8Array }[], rejected: { file: string, code: string,
 *   params: object }[], refuse: (file: string, code: string, params?: object) => void,
 *   tooLarge: (name: string, size: number) => boolean, addFile: (name: string, bytes: Uint8Array) => void }}
 */
export function collector({ limits = LIMITS, inflateRaw = inflateRawCapped } = {}) {
  const files = [];
  const rejected = [];
  const refuse = (file, code, params) => rejected.push({ file, ...reason(code, params) });

  function addZip(name, bytes, depth, budget) {
    if (depth > limits.depth) return refuse(name, 'zip.too-deep', { limit: limits.depth });
    const zip = readZip(bytes, { budget, limits, inflateRaw });
    if (!zip.ok) return rejected.push({ file: name, ...zip.reason });
    if (zip.entries.length === 0) return refuse(name, 'zip.empty');
    for (const entry of zip.entries) {
      const full = `${name}!${entry.name}`;
      if (entry.reason) rejected.push({ file: full, ...entry.reason });
      else if (entry.name.toLowerCase().endsWith('.zip')) addZip(full, entry.content, depth + 1, budget);
      else files.push({ name: full, content: entry.content });
    }
    return undefined;
  }

  /** Refuses, by its size alone (before reading it), a file that cannot be read; true when refused. */
  function tooLarge(name, size) {
    const lower = name.toLowerCase();
    if (!lower.endsWith('.zip') && !lower.endsWith('.json')) return (refuse(name, 'input.not-json'), true);
    const limit = lower.endsWith('.zip') ? MAX_ZIP_FILE_BYTES : MAX_BYTES;
    if (size > limit) return (refuse(name, 'input.too-large', { size, limit }), true);
    return false;
  }

  /** A file as handed in: a submission, a zip of them, or a line saying why not. */
  function addFile(name, bytes) {
    if (tooLarge(name, bytes.length)) return;
    if (name.toLowerCase().endsWith('.zip')) addZip(name, bytes, 1, { left: limits.totalBytes });
    else files.push({ name, content: bytes });
  }

  return { files, rejected, refuse, tooLarge, addFile };
}
